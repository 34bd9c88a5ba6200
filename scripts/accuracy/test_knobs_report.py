#!/usr/bin/env python3
"""Tabulates gelmech-test-knobs' tests.csv: for each variant of the test stage, tested from the same relaxed states
as the reference variant, the error of each measured quantity (relative difference from the reference on the same
state; rms and largest over states) and the test's cost (steps and seconds, relative to the default variant).
Writes <out>/<name>.csv (per variant and quantity), <out>/<name>.md (the markdown table of docs/accuracy.md)
and <out>/<name>_pareto.png (the largest error of E, eps_y and P_Y against the test's cost); <name> is test_knobs
unless --name says otherwise (docs/accuracy.md: test_presets for the presets' run).

Usage: test_knobs_report.py <tests.csv> <out dir> [--reference reference] [--default default] [--name test_knobs]"""
import argparse
import csv
import math
import os
import sys

QUANTITIES = [("E", "E"), ("eps_y", "yield_strain_offset"), ("P_Y", "yield_stress_offset"),
              ("eps_y_dec", "yield_strain_decompression"), ("alpha", "alpha_particles")]


def num(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def reexec_for_matplotlib():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
                os.path.exists("/usr/bin/python3") and not os.environ.get("GELMECH_REEXEC"):
            os.environ["GELMECH_REEXEC"] = "1"
            os.execv("/usr/bin/python3", ["/usr/bin/python3", os.path.abspath(__file__)] + sys.argv[1:])


def main():
    reexec_for_matplotlib()
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tests")
    ap.add_argument("out")
    ap.add_argument("--reference", default="reference")
    ap.add_argument("--default", default="default")
    ap.add_argument("--name", default="test_knobs", help="the output files' stem")
    a = ap.parse_args()
    with open(a.tests, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    order = []
    by = {}
    for r in rows:
        v = r["variant"]
        if v not in order:
            order.append(v)
        by[(r["run"], round(float(r["phi_target"]), 6), v)] = r
    states = sorted({(k[0], k[1]) for k in by})
    if a.reference not in order:
        sys.exit("test_knobs_report: no variant %s in %s" % (a.reference, a.tests))
    cost = {}
    for v in order:
        st = [num(by[(s[0], s[1], v)]["test_steps"]) for s in states if (s[0], s[1], v) in by]
        se = [num(by[(s[0], s[1], v)]["test_seconds"]) for s in states if (s[0], s[1], v) in by]
        unconv = sum(num(by[(s[0], s[1], v)]["holds_unconverged"]) or 0 for s in states if (s[0], s[1], v) in by)
        cost[v] = {"steps": sum(x for x in st if x), "seconds": sum(x for x in se if x), "unconverged": unconv}
    base = cost.get(a.default, cost[a.reference])
    out_rows, table = [], {}
    for v in order:
        for name, col in QUANTITIES:
            d = []
            flips = 0
            for s in states:
                ref, var = by.get((s[0], s[1], a.reference)), by.get((s[0], s[1], v))
                if ref is None or var is None:
                    continue
                x, y = num(ref[col]), num(var[col])
                if (x is None) != (y is None):
                    flips += 1
                if x is None or y is None or x == 0:
                    continue
                d.append((y - x) / abs(x))
            rms = math.sqrt(sum(x * x for x in d) / len(d)) if d else None
            mx = max((abs(x) for x in d), default=None)
            bias = sum(d) / len(d) if d else None
            table[(v, name)] = (rms, mx, flips, len(d))
            out_rows.append({"variant": v, "quantity": name, "states": len(d), "rms_rel_error": rms,
                             "max_rel_error": mx, "mean_rel_error": bias, "found_in_one_only": flips,
                             "test_steps": cost[v]["steps"], "test_seconds": cost[v]["seconds"],
                             "steps_vs_default": cost[v]["steps"] / base["steps"] if base["steps"] else None,
                             "unconverged_holds": cost[v]["unconverged"]})
    os.makedirs(a.out, exist_ok=True)
    cols = list(out_rows[0].keys())
    with open(os.path.join(a.out, a.name + ".csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in out_rows:
            w.writerow({k: ("" if r[k] is None else r[k]) for k in cols})
    names = [n for n, _ in QUANTITIES]
    lines = ["| variant | test steps (vs %s) | unconverged holds | %s |" % (a.default, " | ".join(
        "%s rms / max [%%]" % n for n in names)), "|---|---|---|" + "---|" * len(names)]
    for v in order:
        cells = []
        for n in names:
            rms, mx, flips, cnt = table[(v, n)]
            c = "–" if rms is None else "%.3g / %.3g" % (100 * rms, 100 * mx)
            if flips:
                c += " (%d found by one only)" % flips
            cells.append(c)
        lines.append("| %s | %.3g (%.2f) | %d | %s |" % (v, cost[v]["steps"], cost[v]["steps"] / base["steps"],
                                                       cost[v]["unconverged"], " | ".join(cells)))
    with open(os.path.join(a.out, a.name + ".md"), "w", encoding="utf-8") as f:
        f.write("%d states (runs x targets) tested by every variant; errors relative to '%s' on the same state.\n\n"
                % (len(states), a.reference) + "\n".join(lines) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
        for ax, n in zip(axes, ["E", "eps_y", "P_Y"]):
            for v in order:
                if v == a.reference:
                    continue
                mx = table[(v, n)][1]
                if mx is None:
                    continue
                x = cost[v]["steps"] / base["steps"]
                ax.scatter(x, max(100 * mx, 1e-4), s=28, zorder=3)
                ax.annotate(v, (x, max(100 * mx, 1e-4)), fontsize=6, xytext=(3, 2), textcoords="offset points")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("test steps relative to '%s'" % a.default)
            ax.set_ylabel("largest |error| of %s over states [%%]" % n)
            ax.set_title("%s: test-stage settings on identical states" % n, fontsize=9)
            ax.grid(True, which="both", lw=0.3, alpha=0.5)
        fig.savefig(os.path.join(a.out, a.name + "_pareto.png"), dpi=110, bbox_inches="tight")
    except ImportError:
        print("test_knobs_report: matplotlib not available: no plot", file=sys.stderr)
    print("test_knobs_report: %d variants, %d states; wrote %s" % (len(order), len(states), a.out))


if __name__ == "__main__":
    main()
