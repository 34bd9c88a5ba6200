#!/usr/bin/env python3
"""The theory's yield-stress law, Eq. (21), for the seed's two Table I attractions: P_Y(phi) on log-log axes with
the seed's measured slope 3.95 (Fig. 9) for comparison, and the critical strain e_c (Eq. 15) of each attraction.

    PYTHONPATH=<build>/python /usr/bin/python3 python/examples/yield_stress_law.py --out yield_stress_law.png

Prints the local exponent d ln P_Y / d ln phi and a power-law fit over the seed's range 0.12 <= phi <= 0.34, and
exits with 1 if the fit leaves the window 3.9 ... 4.3 in which docs/theory.md places it (4.05 at phi = 0.1,
4.21 at 0.34), so that a run of this script is also a check of the numbers it draws."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gelmech import theory  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="yield_stress_law.png", help="PNG to write")
    args = ap.parse_args()

    phi = np.geomspace(0.08, 0.4, 60)
    seed_range = (phi >= 0.12) & (phi <= 0.34)
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    ok = True
    for F0, colour in ((0.005, "tab:blue"), (0.025, "tab:red")):
        y = theory.YieldParams(F0=F0)                    # Table I, m = 2, d_f = 2.3, d_1 = 1.6, alpha = 3.3 phi^(4/3)
        P = theory.yield_stress(y, phi)                  # Eq. (21), vectorised over phi
        e_y = theory.yield_strain(y, 0.2)["strain"]      # particle level: the same at every phi
        fit = theory.fit_power_law(phi[seed_range], P[seed_range])
        slope = theory.yield_stress_exponent(y, np.array([0.1, 0.34]))
        print(f"F0 = {F0}: e_y = {e_y:.6f}, P_Y ~ phi^{fit['exponent']:.3f} over 0.12-0.34 "
              f"(local exponent {slope[0]:.3f} at 0.1, {slope[1]:.3f} at 0.34)")
        ok = ok and 3.9 <= fit["exponent"] <= 4.3
        ax.loglog(phi, P, color=colour, label=rf"$F_0/k_nD = {F0}$: $e_y = {e_y:.4f}$, slope {fit['exponent']:.2f}")
    # the seed's measured slope 3.95 through the middle of the upper curve
    mid = np.sqrt(0.12 * 0.34)
    P_mid = theory.yield_stress(theory.YieldParams(F0=0.025), mid)
    ax.loglog(phi, P_mid * (phi / mid) ** 3.95, ":", color="grey", label="slope 3.95 (seed, Fig. 9)")
    ax.axvspan(0.12, 0.34, color="0.93", zorder=0)
    ax.set_xlabel(r"volume fraction $\phi$")
    ax.set_ylabel(r"$P_Y\,D/k_n$ (Eq. 21)")
    ax.set_title("Compressive yield stress of the theory")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    out = os.path.abspath(args.out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    tmp = out + ".partial.png"
    fig.savefig(tmp, dpi=150)
    os.replace(tmp, out)
    print(f"wrote {out}")
    if not ok:
        print("error: a fitted exponent left 3.9 ... 4.3", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
