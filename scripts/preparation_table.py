#!/usr/bin/env python3
"""Tabulates results folders of gelmech-consolidate (e.g. the variants of scripts/preparation_study.sh) as
markdown: per variant and phi the measured phi, z, E, the offset and decompression yield strains, P_Y, q, alpha and
phi_stratification (– in folders written before it), and per variant the power-law exponents. Usage: preparation_table.py <dir with results folders> [names...]"""
import csv
import math
import os
import sys


def num(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def f(v, fmt):
    return "–" if v is None else format(v, fmt)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    names = sys.argv[2:] or sorted(d for d in os.listdir(root) if os.path.isfile(os.path.join(root, d, "properties.csv")))
    print("| variant | φ target | φ | z | E | ε_y (offset) | ε_y (decompr.) | P_Y | q | α | strat. |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    fits = {}
    for n in names:
        path = os.path.join(root, n, "properties.csv")
        if not os.path.isfile(path):
            print(f"| {n} | (missing) | | | | | | | | | |")
            continue
        with open(path, newline="") as fh:
            rows = [r for r in csv.DictReader(line for line in fh if not line.startswith("#"))]
        for r in rows:
            print(f"| {n} | {f(num(r['phi_target']), '.3g')} | {f(num(r['phi']), '.4f')} | {f(num(r['z_mean']), '.3f')} | "
                  f"{f(num(r['E']), '.4g')} | {f(num(r['yield_strain_offset']), '.4f')} | "
                  f"{f(num(r['yield_strain_decompression']), '.4f')} | {f(num(r['yield_stress_offset']), '.3g')} | "
                  f"{f(num(r['q']), '.3f')} | {f(num(r['alpha_particles']), '.3f')} | "
                  f"{f(num(r.get('phi_stratification')), '+.2f')} |")
        fp = os.path.join(root, n, "fits.csv")
        if os.path.isfile(fp):
            with open(fp, newline="") as fh:
                for r in csv.DictReader(line for line in fh if not line.startswith("#")):
                    fits.setdefault(n, {})[r["quantity"]] = (num(r["exponent"]), num(r["exponent_se"]))
    print()
    qs = ["P_Y", "E", "q", "alpha", "yield_strain"]
    print("| variant | " + " | ".join(f"{q} exponent" for q in qs) + " |")
    print("|---|" + "---|" * len(qs))
    for n in names:
        cells = []
        for q in qs:
            e, se = fits.get(n, {}).get(q, (None, None))
            cells.append("–" if e is None else f"{e:.2f} ± {se:.2f}")
        print(f"| {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
