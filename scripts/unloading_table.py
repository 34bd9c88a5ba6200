#!/usr/bin/env python3
"""Where the unloading branches of the decompression probes reach zero stress, against the loading curve's own
zero-stress strain (issue 15, item 5: "unloading branches of elastic states end 1e-4 to 6e-3 below the loading
origin"). For every gelled state of every results folder given (gelmech-consolidate output: properties.csv and
stress_strain.csv), each probe's branch unloading_k is followed from its loaded point down in strain to the first
sign change of sigma (linear interpolation between the two holds around it) and compared with strain_zero, where the
loading line sigma = sigma(0) + E strain reaches zero (properties.csv). Prints markdown: per state the loading
origin, per probe the amplitude, the zero-stress strain, its offset from the origin (negative: below it) and the
branch's stiffness over its first unloading step relative to the loading modulus E, and per folder the median
offset of the first probe over its states.

Usage: unloading_table.py <results folder>...
"""
import csv
import os
import statistics
import sys

from preparation_table import num  # this folder's: a finite float or None


def rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def zero_crossing(branch):
    """Strain where sigma first changes sign along the branch (ordered from the loaded point), or None."""
    for a, b in zip(branch, branch[1:]):
        if a[1] > 0 >= b[1]:
            return a[0] + (b[0] - a[0]) * a[1] / (a[1] - b[1])
    return None


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| folder | run | φ | E | loading origin | probe amplitude | zero-stress strain | offset | first unloading step: stiffness / E |")
    print("|---|---|---|---|---|---|---|---|---|")
    summary = []
    for folder in sys.argv[1:]:
        props = {(r["run"], r["phi_target"]): r for r in rows(os.path.join(folder, "properties.csv"))}
        branches = {}
        for r in rows(os.path.join(folder, "stress_strain.csv")):
            if r["branch"].startswith("unloading_"):
                branches.setdefault((r["run"], r["phi_target"], r["branch"]), []).append(
                    (float(r["strain"]), float(r["sigma"])))
        first = []
        for (run, phi_t), p in sorted(props.items()):
            if p["gelled"] != "1" or num(p["strain_zero"]) is None:
                continue
            origin = num(p["strain_zero"])
            k = 0
            while (run, phi_t, f"unloading_{k}") in branches:
                br = branches[(run, phi_t, f"unloading_{k}")]
                z = zero_crossing(br)
                off = None if z is None else z - origin
                E = float(p["E"])
                stiff = (br[0][1] - br[1][1]) / (br[0][0] - br[1][0]) / E if len(br) > 1 else None
                if k == 0 and off is not None:
                    first.append(off)
                print(f"| {folder} | {run} | {float(p['phi']):.3f} | {float(p['E']):.3g} | {origin:+.5f} | "
                      f"{br[0][0]:.3f} | {'–' if z is None else format(z, '+.5f')} | "
                      f"{'not reached' if off is None else format(off, '+.5f')} | "
                      f"{'–' if stiff is None else format(stiff, '.3f')} |")
                k += 1
        if first:
            summary.append(f"{folder}: first probe's offset from the loading origin, median {statistics.median(first):+.5f} "
                           f"over {len(first)} states (min {min(first):+.5f}, max {max(first):+.5f})")
        else:
            summary.append(f"{folder}: no gelled state with a probe that reached zero stress")
    print()
    for s in summary:
        print("- " + s)


if __name__ == "__main__":
    main()
