#!/usr/bin/env python3
"""Compares the variants of an accuracy study (study.py) with its reference: for each variant, quantity and
(attraction, target phi) the mean over seeds of the paired relative difference (variant - reference) / reference,
its standard error from the spread of the paired differences, and the reference's seed-to-seed scatter; for the
fitted exponents (P_Y, E) the paired absolute difference; and each variant's cost (steps and wall seconds per run).
Writes machine-readable results and Pareto plots (error against cost, one per quantity) into <out dir>, and the
markdown tables of docs/accuracy.md to <out dir>/tables.md.

Usage: report.py <study dir> <out dir> [--reference accurate] [--spec variants.json] [--no-plots]

Quantities: z (mean coordination), E (modulus), eps_y (0.1 % offset yield strain), eps_y_dec (decompression yield
strain), P_Y (offset yield stress), q (correlation length), alpha (load-bearing particle fraction), and the
exponents b(P_Y), b(E) of the power laws in phi. A state counts for a quantity only where both runs have a finite
value; a change of the gelled classification is counted separately."""
import argparse
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
QUANTITIES = [("z", "z_mean"), ("E", "E"), ("eps_y", "yield_strain_offset"),
              ("eps_y_dec", "yield_strain_decompression"), ("P_Y", "yield_stress_offset"), ("q", "q"),
              ("alpha", "alpha_particles")]
EXPONENTS = [("b_PY", "P_Y"), ("b_E", "E")]


def num(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def key_f0(s):
    return round(float(s), 12)


def load(folder):
    """Per run (F0, seed): per phi target the properties, the fitted exponents, and the costs."""
    props = {}
    for r in read_csv(os.path.join(folder, "properties.csv")):
        props.setdefault((key_f0(r["F0"]), int(float(r["seed"]))), {})[round(float(r["phi_target"]), 6)] = r
    fits = {}
    for r in read_csv(os.path.join(folder, "fits.csv")):
        if r["ok"] in ("1", "1.0"):
            fits.setdefault((key_f0(r["F0"]), int(float(r["seed"]))), {})[r["quantity"]] = num(r["exponent"])
    steps, seconds = {}, {}
    for r in read_csv(os.path.join(folder, "costs.csv")):
        k = (key_f0(r["F0"]), int(float(r["seed"])))
        steps[k] = steps.get(k, 0) + float(r["total_steps"])
        seconds[k] = seconds.get(k, 0) + float(r["total_s"])
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    particles = {}
    for run in summary["runs"]:
        sc = run["scene"]
        particles[(key_f0(sc["F0"]), int(sc["seed"]))] = run["derived"]["particles_total"]
    return {"props": props, "fits": fits, "steps": steps, "seconds": seconds, "wall": summary.get("wall_seconds"),
            "particles": particles, "variant": summary.get("study_variant", {})}


def mean_se(xs):
    n = len(xs)
    if n == 0:
        return None, None
    m = sum(xs) / n
    if n < 2:
        return m, None
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, sd / math.sqrt(n)


def sd_rel(xs):
    xs = [x for x in xs if x is not None]
    if len(xs) < 2:
        return None
    m = sum(xs) / len(xs)
    if m == 0:
        return None
    return math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) / abs(m)


def compare(ref, var):
    """Rows: (F0, phi, quantity, n, ref mean, var mean, mean rel diff, se, ref scatter) and classification changes."""
    rows, flips = [], []
    runs = sorted(set(ref["props"]) & set(var["props"]))
    f0s = sorted({k[0] for k in runs})
    for f0 in f0s:
        seeds = [k[1] for k in runs if k[0] == f0]
        phis = sorted(set.intersection(*[set(ref["props"][(f0, s)]) & set(var["props"][(f0, s)]) for s in seeds]))
        for phi in phis:
            for s in seeds:
                a, b = ref["props"][(f0, s)][phi]["gelled"], var["props"][(f0, s)][phi]["gelled"]
                if num(a) != num(b):
                    flips.append((f0, phi, s, a, b))
            for name, col in QUANTITIES:
                pairs = []
                for s in seeds:
                    a = num(ref["props"][(f0, s)][phi][col])
                    b = num(var["props"][(f0, s)][phi][col])
                    if a is not None and b is not None and a != 0:
                        pairs.append((a, b))
                if not pairs:
                    continue
                m, se = mean_se([(b - a) / abs(a) for a, b in pairs])
                rows.append({"F0": f0, "phi_target": phi, "quantity": name, "n": len(pairs),
                             "reference": sum(a for a, _ in pairs) / len(pairs),
                             "variant_mean": sum(b for _, b in pairs) / len(pairs), "rel_diff": m, "rel_diff_se": se,
                             "scatter": sd_rel([num(ref["props"][(f0, s)][phi][col]) for s in seeds])})
        for name, q in EXPONENTS:
            pairs = [(ref["fits"].get((f0, s), {}).get(q), var["fits"].get((f0, s), {}).get(q)) for s in seeds]
            pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
            if not pairs:
                continue
            m, se = mean_se([b - a for a, b in pairs])
            refs = [ref["fits"].get((f0, s), {}).get(q) for s in seeds]
            refs = [x for x in refs if x is not None]
            sc = None
            if len(refs) >= 2:
                mm = sum(refs) / len(refs)
                sc = math.sqrt(sum((x - mm) ** 2 for x in refs) / (len(refs) - 1))
            rows.append({"F0": f0, "phi_target": "", "quantity": name, "n": len(pairs),
                         "reference": sum(a for a, _ in pairs) / len(pairs),
                         "variant_mean": sum(b for _, b in pairs) / len(pairs), "abs_diff": m, "abs_diff_se": se,
                         "scatter_abs": sc})
    return rows, flips


def cost(d):
    runs = sorted(d["steps"])
    steps = sum(d["steps"][k] for k in runs) / len(runs)
    secs = sum(d["seconds"][k] for k in runs) / len(runs)
    part = sum(d["particles"].get(k, 0) for k in runs) / len(runs)
    return {"runs": len(runs), "steps_per_run": steps, "seconds_per_run": secs, "particles": part,
            "us_per_particle_step": 1e6 * secs / (steps * part) if steps and part else None,
            "study_wall_seconds": d["wall"]}


def fmt_pct(x):
    return "–" if x is None else "%+.1f" % (100 * x)


# Two-sided 95 % quantiles of Student's t for n - 1 = 1 ... 10 degrees of freedom (paired differences of n seeds).
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228}


def summarize(rows):
    """Per quantity, over the states (F0, phi) where both runs have values:
    rms: root mean square of the mean paired differences d_s; noise: root mean square of their standard errors
    se_s (what chaos alone makes them); systematic: sqrt(max(0, rms^2 - noise^2)), the knob's own error;
    bias: the mean of d_s (a shift of one sign); significant: states with |d_s| > t_95(n - 1) se_s;
    max_abs: the largest |d_s|; median_scatter: the reference's seed-to-seed scatter (median over states)."""
    out = {}
    for r in rows:
        q = r["quantity"]
        o = out.setdefault(q, {"d": [], "se": [], "max_abs": 0.0, "worst": None, "significant": 0, "scatter": []})
        d = r.get("rel_diff", r.get("abs_diff"))
        se = r.get("rel_diff_se", r.get("abs_diff_se"))
        if d is None:
            continue
        o["d"].append(d)
        if se is not None:
            o["se"].append(se)
            if abs(d) > T95.get(r["n"] - 1, 2.0) * se:
                o["significant"] += 1
        if abs(d) > o["max_abs"]:
            o["max_abs"] = abs(d)
            o["worst"] = r
        sc = r.get("scatter", r.get("scatter_abs"))
        if sc is not None:
            o["scatter"].append(sc)
    for o in out.values():
        n = len(o["d"])
        o["states"] = n
        o["rms"] = math.sqrt(sum(x * x for x in o["d"]) / n) if n else None
        o["noise"] = math.sqrt(sum(x * x for x in o["se"]) / len(o["se"])) if o["se"] else None
        o["systematic"] = (math.sqrt(max(0.0, o["rms"] ** 2 - o["noise"] ** 2))
                           if o["rms"] is not None and o["noise"] is not None else o["rms"])
        o["bias"] = sum(o["d"]) / n if n else None
        # The pooled shift and its standard error (states are independent runs): the most sensitive test of a
        # systematic error of one sign; bias_z = bias / bias_se.
        o["bias_se"] = math.sqrt(sum(x * x for x in o["se"])) / n if n and len(o["se"]) == n else None
        o["bias_z"] = o["bias"] / o["bias_se"] if o["bias_se"] else None
        o["median_scatter"] = sorted(o["scatter"])[len(o["scatter"]) // 2] if o["scatter"] else None
        del o["scatter"], o["d"], o["se"]
    return out


def plots(out_dir, variants, summaries, costs, reference, floor=None):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("report: matplotlib not available: no plots", file=sys.stderr)
        return []
    written = []
    for name, _ in QUANTITIES + EXPONENTS:
        fig, ax = plt.subplots(figsize=(6.4, 4.6))
        scat = []
        for v in variants:
            s = summaries[v].get(name)
            if s is None or not costs[v]["steps_per_run"]:
                continue
            # Cost: particle-steps per run, deterministic (wall seconds on a shared machine are not; they are in
            # costs.csv and the table).
            x = costs[v]["steps_per_run"] * (costs[v]["particles"] or 1)
            err = (s["rms"] or 0.0) * (1 if name.startswith("b_") else 100)
            grp = variants[v].get("group", "")
            marker = {"reference": "*", "convergence": "s", "physics": "^", "scale": "D"}.get(grp, "o")
            ax.scatter(x, max(err, 1e-3), marker=marker, s=36, zorder=3)
            ax.annotate(v, (x, max(err, 1e-3)), fontsize=6, xytext=(3, 2),
                        textcoords="offset points")
            if s["median_scatter"] is not None:
                scat.append(s["median_scatter"] * (1 if name.startswith("b_") else 100))
        if scat:
            sc = sorted(scat)[len(scat) // 2]
            ax.axhline(sc, color="0.5", ls="--", lw=1)
            ax.text(ax.get_xlim()[0], sc, " seed scatter of one run (median)", va="bottom", fontsize=7, color="0.4")
            # Two decorrelated means of n seeds differ by sqrt(2/n) seed scatters: what chaos alone gives a variant
            # whose runs no longer follow the reference's.
            n = max(1, int(round(costs[reference]["runs"] / 2)))
            ax.axhline(sc * math.sqrt(2.0 / n), color="tab:blue", ls="-.", lw=0.8)
            ax.text(ax.get_xlim()[0], sc * math.sqrt(2.0 / n), " two decorrelated %d-seed means" % n, va="top",
                    fontsize=7, color="tab:blue")
        ref_x = costs[reference]["steps_per_run"] * (costs[reference]["particles"] or 1)
        ax.axvline(ref_x, color="k", lw=0.8)
        ax.text(ref_x, ax.get_ylim()[1], " %s" % reference, va="top", ha="right", fontsize=7, rotation=90)
        fl = floor.get(name) if floor else None
        if fl:
            fl *= 1 if name.startswith("b_") else 100
            ax.axhline(fl, color="tab:red", ls=":", lw=1)
            ax.text(ax.get_xlim()[0], fl, " round-off floor (skin variants against default)", va="top", fontsize=7,
                    color="tab:red")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("cost: particle-steps per run (wall time = this x ns per particle-step)")
        ax.set_ylabel(("difference of %s from the reference, rms over states [absolute]" if name.startswith("b_") else
                       "difference of %s from the reference, rms over states [%%]") % name)
        ax.set_title("%s: difference from %s against cost (N = 1000, both F0, paired seeds)" % (name, reference),
                     fontsize=9)
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        path = os.path.join(out_dir, "pareto_%s.png" % name)
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
        written.append(path)
    return written


def reexec_for_matplotlib():
    """Debian's python3-matplotlib lives with /usr/bin/python3; another python3 first in PATH may lack it."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
                os.path.exists("/usr/bin/python3") and not os.environ.get("GELMECH_REEXEC"):
            os.environ["GELMECH_REEXEC"] = "1"
            os.execv("/usr/bin/python3", ["/usr/bin/python3", os.path.abspath(__file__)] + sys.argv[1:])


def main():
    if "--no-plots" not in sys.argv:
        reexec_for_matplotlib()
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("study")
    ap.add_argument("out")
    ap.add_argument("--reference", default="accurate")
    ap.add_argument("--spec", default=os.path.join(HERE, "variants.json"))
    ap.add_argument("--noise", default="skin_0.15,skin_0.6",
                    help="variants whose only effect is round-off (the neighbour skin changes the summation order, not "
                         "the physics): their differences from --noise-base are chaos alone, the round-off floor")
    ap.add_argument("--noise-base", default="default", help="the variant the --noise variants differ from")
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args()
    with open(a.spec, encoding="utf-8") as f:
        spec = json.load(f)
    order = [v["name"] for v in spec["variants"]]
    groups = {v["name"]: v for v in spec["variants"]}
    present = [n for n in order if os.path.isfile(os.path.join(a.study, n, "costs.csv"))]
    if a.reference not in present:
        sys.exit("report: the reference %s is not in %s" % (a.reference, a.study))
    data = {n: load(os.path.join(a.study, n)) for n in present}
    os.makedirs(a.out, exist_ok=True)
    ref = data[a.reference]
    all_rows, summaries, costs, flips = [], {}, {}, {}
    for n in present:
        costs[n] = cost(data[n])
        if n == a.reference:
            continue
        rows, fl = compare(ref, data[n])
        for r in rows:
            r["variant"] = n
        all_rows += rows
        summaries[n] = summarize(rows)
        flips[n] = fl
    # The round-off floor: per quantity, the rms over states of the round-off-only variants' differences from the
    # run they differ from in round-off only (--noise-base, the shipped defaults): how far chaos carries a
    # perturbation of the last bit through a whole run. A knob's difference from the reference is compared with it
    # (above_floor) and with the statistical noise of its own paired differences (systematic).
    noise_names = [n for n in a.noise.split(",") if n in data and n != a.noise_base]
    floor = {}
    if a.noise_base in data and noise_names:
        noise_sm = {n: summarize(compare(data[a.noise_base], data[n])[0]) for n in noise_names}
        for q in [x for x, _ in QUANTITIES] + [x for x, _ in EXPONENTS]:
            vals = [noise_sm[n][q]["rms"] for n in noise_names if q in noise_sm[n] and noise_sm[n][q]["rms"] is not None]
            floor[q] = math.sqrt(sum(v * v for v in vals) / len(vals)) if vals else None
    for n, sm in summaries.items():
        for q, o in sm.items():
            fl = floor.get(q)
            o["noise_floor"] = fl
            o["above_floor"] = (o["rms"] / fl) if fl and o["rms"] is not None else None
            o["systematic_vs_floor"] = (math.sqrt(max(0.0, o["rms"] ** 2 - fl ** 2))
                                        if fl is not None and o["rms"] is not None else None)
    # Machine-readable results.
    cols = ["variant", "F0", "phi_target", "quantity", "n", "reference", "variant_mean", "rel_diff", "rel_diff_se",
            "scatter", "abs_diff", "abs_diff_se", "scatter_abs"]
    with open(os.path.join(a.out, "errors.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in all_rows:
            w.writerow(["" if r.get(c) is None else r.get(c) for c in cols])
    with open(os.path.join(a.out, "costs.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["variant", "group", "runs", "steps_per_run", "seconds_per_run", "particles",
                    "us_per_particle_step", "study_wall_seconds"])
        for n in present:
            c = costs[n]
            w.writerow([n, groups[n].get("group", ""), c["runs"], c["steps_per_run"], c["seconds_per_run"],
                        c["particles"], c["us_per_particle_step"], c["study_wall_seconds"]])
    with open(os.path.join(a.out, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({"reference": a.reference, "noise_variants": noise_names, "noise_floor": floor,
                   "variants": {n: groups[n] for n in present}, "costs": costs,
                   "summaries": summaries, "classification_changes": flips}, f, indent=1, default=str)
    figs = [] if a.no_plots else plots(a.out, {n: groups[n] for n in summaries}, summaries, costs, a.reference,
                                        floor)
    # Markdown.
    names = [q for q, _ in QUANTITIES] + [q for q, _ in EXPONENTS]
    bias_cells = {}
    lines = ["| variant | group | steps/run | s/run | steps vs ref | " + " | ".join(names) + " | gelled flips |",
             "|---" * (6 + len(names)) + "|"]
    rc = costs[a.reference]
    lines.append("| **%s** | reference | %.3g | %.0f | 1 | %s | |" % (
        a.reference, rc["steps_per_run"], rc["seconds_per_run"], " | ".join("0" for _ in names)))
    for n in present:
        if n == a.reference:
            continue
        s = summaries[n]
        cells = []
        for q in names:
            o = s.get(q)
            if o is None:
                cells.append("–")
                continue
            scale = 1 if q.startswith("b_") else 100
            f = "%.2f" if q.startswith("b_") else "%.1f"
            cell = f % (scale * o["rms"])
            if o["systematic"] is not None:
                cell += (" (" + f + ")") % (scale * o["systematic"])
            cells.append(cell)
            b = o.get("bias_z")
            bias_cells.setdefault(n, []).append(
                "–" if o["bias"] is None else (("%+.2f" if q.startswith("b_") else "%+.1f") % (scale * o["bias"]) +
                                               ("" if b is None else " (%+.1fσ)" % b)))
        c = costs[n]
        lines.append("| %s | %s | %.3g | %.0f | %.2f | %s | %d |" % (
            n, groups[n].get("group", ""), c["steps_per_run"], c["seconds_per_run"],
            c["steps_per_run"] / rc["steps_per_run"], " | ".join(cells), len(flips[n])))
    def row(label, values):
        return "| %s | | | | | %s | |" % (label, " | ".join(
            "–" if values.get(q) is None else (("%.2f" if q.startswith("b_") else "%.1f") %
                                               (values[q] * (1 if q.startswith("b_") else 100))) for q in names))
    ref_scatter = {}
    for q in names:
        vals = [summaries[n][q]["median_scatter"] for n in summaries if q in summaries[n] and
                summaries[n][q]["median_scatter"] is not None]
        ref_scatter[q] = vals[0] if vals else None
    scat = [row("round-off floor (rms of %s against %s)" % (", ".join(noise_names), a.noise_base), floor),
            row("seed scatter of one run (reference, median over states)", ref_scatter)]
    bias = ["", "| variant | " + " | ".join(names) + " |", "|---" * (1 + len(names)) + "|"]
    for n in present:
        if n in bias_cells:
            bias.append("| %s | %s |" % (n, " | ".join(bias_cells[n])))
    with open(os.path.join(a.out, "tables.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines + scat) + "\n")
    with open(os.path.join(a.out, "bias.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(bias[1:]) + "\n")
    print("report: %d variants against %s; wrote %s (%d figures)" % (len(present) - 1, a.reference, a.out, len(figs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
