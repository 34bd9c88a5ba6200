#!/usr/bin/env python3
"""How good gelmech-consolidate's ETA was: reads a run's stderr (the progress lines "[  t s] ... ETA x s | ...")
and the study's total wall time (its last progress line, or --total), and prints, for the progress lines after
the first --skip fraction of the run, the ratio of the ETA to the time that actually remained: its median, its
range, and the fraction of lines within +-25 %.
Usage: eta_accuracy.py <stderr log> [--skip 0.1] [--total SECONDS]"""
import argparse
import re
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("log")
    ap.add_argument("--skip", type=float, default=0.1)
    ap.add_argument("--total", type=float, default=None)
    a = ap.parse_args()
    pts = []
    last = None
    for line in open(a.log, encoding="utf-8", errors="replace"):
        m = re.match(r"\[\s*([0-9.]+) s\].*ETA ([0-9.]+|--)( s)? \|", line)
        if not m:
            continue
        t = float(m.group(1))
        last = t
        if m.group(2) != "--":
            pts.append((t, float(m.group(2))))
    total = a.total if a.total is not None else last
    if not pts or not total:
        sys.exit("eta_accuracy: no progress lines with an ETA in " + a.log)
    ratios = [eta / (total - t) for t, eta in pts if t >= a.skip * total and total - t > 5]
    if not ratios:
        sys.exit("eta_accuracy: no lines after %.0f %% of the run with more than 5 s left" % (100 * a.skip))
    ratios.sort()
    within = sum(1 for r in ratios if 0.75 <= r <= 1.25) / len(ratios)
    print("total %.0f s; %d ETA lines after %.0f %%: ETA / actual remaining: median %.2f, range %.2f-%.2f, "
          "%.0f %% within +-25 %%" % (total, len(ratios), 100 * a.skip, ratios[len(ratios) // 2], ratios[0],
                                      ratios[-1], 100 * within))


if __name__ == "__main__":
    main()
