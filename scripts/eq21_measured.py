#!/usr/bin/env python3
"""Eq. 21 against the simulations with the measured inputs (issue 15, item 6; docs/reproduction.md, "Eq. 21 with
the measured inputs"). For each run of each results folder of gelmech-consolidate, at every gelled phi with an
offset yield stress:

  P_model,i = Eq. 21 at phi_i with the run's contact parameters, d_f measured (summary.json's d_f, from the q(phi)
              exponent), z = z_mean at phi_i and alpha = alpha_particles at phi_i (alpha_exponent 0);
  r_i       = P_Y,i / P_model,i, the factor by which the theory misses each measured yield stress.

Eq. 21 is linear in alpha z (checked below), so exp(mean ln r) is the factor the theory's load-bearing fraction
would need, and alpha_0 (required) = A exp(mean ln r), where alpha = A phi^a is the fit of the measured alpha
(fits: 'alpha'), is the seed's alpha_0 that the measured yield stresses imply with the measured phi-dependence of
alpha. The spread of ln r over phi (its slope against ln phi) says whether the theory's phi-dependence holds.
Also: the theory's network yield strain (from e_c, Eq. 14-15) against the measured offset yield strain.

Usage: eq21_measured.py <gelmech build dir> <results folder>... (the build's Python module is imported from
<build>/python; NumPy is needed). Prints markdown.
"""
import json
import math
import os
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    sys.path.insert(0, os.path.join(sys.argv[1], "python"))
    import numpy as np
    from gelmech import theory as th

    print("| folder | run | d_f (measured) | φ | z | α | P_Y | P_model | r = P_Y/P_model | ε_y | ε_y theory |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    notes = []
    for folder in sys.argv[2:]:
        with open(os.path.join(folder, "summary.json")) as fh:
            summary = json.load(fh)
        for run in summary["runs"]:
            sc = run["scene"]
            d_f, d_f_se = run["d_f"]["value"], run["d_f"]["se"]
            fits = {f["quantity"]: f for f in run["fits"]}
            pts = [p for p in run["phis"]
                   if p["yield_stress_offset"] is not None and isinstance(p["yield_stress_offset"], float)
                   and math.isfinite(p["yield_stress_offset"]) and p["yield_stress_offset"] > 0]
            if len(pts) < 2 or d_f is None or not math.isfinite(d_f):
                notes.append(f"{folder} {run['label']}: fewer than two yield stresses or no d_f; skipped")
                continue

            def params(df, z, alpha):
                return th.YieldParams(F0=sc["F0"], k_t=sc["kt"], mu=sc["mu"], mu_r=sc["mu_r"],
                                      m=1 if sc["rolling"] == "none" else 2, d_f=df, z=z,
                                      alpha_prefactor=alpha, alpha_exponent=0.0)

            # the linearity the method rests on: P(2 alpha) = 2 P(alpha), P(2 z) = 2 P(z)
            y0 = params(d_f, 3.0, 0.5)
            p0 = th.yield_stress(y0, np.array([0.2]))[0]
            for twice in (params(d_f, 6.0, 0.5), params(d_f, 3.0, 1.0)):
                p2 = th.yield_stress(twice, np.array([0.2]))[0]
                if not abs(p2 / p0 - 2) <= 1e-12:
                    sys.exit(f"eq21_measured: Eq. 21 is not linear in alpha z ({p2 / p0}); the method does not apply")

            def miss(df):
                lr = []
                for p in pts:
                    y = params(df, p["z_mean"], p["alpha_particles"])
                    lr.append(math.log(p["yield_stress_offset"] / th.yield_stress(y, np.array([p["phi"]]))[0]))
                return lr

            lr = miss(d_f)
            for p, l in zip(pts, lr):
                y = params(d_f, p["z_mean"], p["alpha_particles"])
                ey = th.yield_strain(y, np.array([p["phi"]]))["strain"][0]
                print(f"| {folder} | {run['label']} | {d_f:.2f} ± {d_f_se:.2f} | {p['phi']:.3f} | {p['z_mean']:.2f} | "
                      f"{p['alpha_particles']:.3f} | {p['yield_stress_offset']:.3g} | "
                      f"{p['yield_stress_offset'] / math.exp(l):.3g} | {math.exp(l):.3g} | "
                      f"{p['yield_strain_offset']:.4f} | {ey:.4f} |")
            n = len(lr)  # >= 2
            mean = sum(lr) / n
            sd = math.sqrt(sum((l - mean) ** 2 for l in lr) / (n - 1))
            # the phi-dependence the theory misses: r ~ phi^slope (gelmech's OLS fit in log space)
            slope = th.fit_power_law(np.array([p["phi"] for p in pts]), np.exp(np.array(lr)))["exponent"]
            lo, hi = miss(d_f - d_f_se), miss(d_f + d_f_se)
            f_lo, f_hi = math.exp(sum(lo) / n), math.exp(sum(hi) / n)
            a_fit = fits.get("alpha", {})
            A = a_fit.get("prefactor") if a_fit.get("ok") else None
            req = f"{A * math.exp(mean):.2f}" if A else "–"
            notes.append(
                f"{folder} {run['label']}: factor exp(mean ln r) = {math.exp(mean):.3g} (× {math.exp(sd / math.sqrt(n)):.2f}^±1 "
                f"from the scatter of {n} points; {f_hi:.3g} … {f_lo:.3g} for d_f ± its se), slope of ln r against ln φ "
                f"{slope:+.2f}; measured α ≈ {A if A else float('nan'):.3g} φ^{a_fit.get('exponent', float('nan')):.2f}, "
                f"so α_0 required = {req} (with the measured φ-dependence); the seed's α_0 fit with seed inputs "
                f"(summary theory_fit): {run['theory_fit'].get('alpha_0')}")
    print()
    for n in notes:
        print("- " + n)


if __name__ == "__main__":
    main()
