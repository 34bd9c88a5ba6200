#!/usr/bin/env python3
"""Figures of a gelmech consolidation results folder (the seed paper's Figs. 2-9).

Usage:  python3 scripts/plot_results.py <results_dir>

Reads <results_dir>/{properties,stress_strain,contact_numbers,fits,theory_curve}.csv (and the offset strain from
summary.json when it is there) and writes PNGs plus index.txt into <results_dir>/figures/, each file atomically
(written under a temporary name in that folder, then renamed). Needs python3's standard library and matplotlib
(Debian: python3-matplotlib); when the python3 that runs it cannot import matplotlib it re-runs itself once with
/usr/bin/python3, where Debian's package lives.

Empty cells and "nan" are missing values: a point that is missing is not drawn, a panel with nothing to draw says
"no data", and what is left out is written under the panel. Units are reduced: stresses and moduli in k_n/D,
lengths in D, strain dimensionless.

Exit codes: 0 figures written; 1 a CSV (or summary.json) is missing or corrupt; 2 bad command line;
3 matplotlib cannot be imported.
"""

import argparse
import csv
import json
import math
import os
import sys
import tempfile

PROG = "plot_results"
EXIT_DATA, EXIT_USAGE, EXIT_ENV = 1, 2, 3
DEBIAN_PYTHON = "/usr/bin/python3"

# The seed paper's numbers that the figures compare with.
SEED_SLOPE_PY = 3.95                            # Fig. 9: P_Y ~ phi^3.95
SEED_YIELD_STRAIN = ((0.145, 0.0183), (0.34, 0.023))   # 0.1 % offset, Fig. 6/7a
SEED_Z = ((0.145, 3.76), (0.34, 4.11))          # Fig. 2/4
SEED_Q_SLOPE = -1.55                            # Fig. 5: q ~ phi^-1.55, d_f = 2.3
SEED_ALPHA = (3.3, 4.0 / 3.0)                   # alpha = 3.3 phi^(4/3) (theory section)
DEFAULT_OFFSET = 0.001                          # 0.1 % offset method
DPI = 150

MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">")
LINESTYLES = ("-", "--", "-.", ":")


def _load_matplotlib():
    try:
        import matplotlib
    except ImportError:
        here = os.path.realpath(sys.executable or "")
        if (os.environ.get("GELMECH_PLOT_REEXEC") != "1" and os.path.exists(DEBIAN_PYTHON)
                and os.path.realpath(DEBIAN_PYTHON) != here):
            os.environ["GELMECH_PLOT_REEXEC"] = "1"
            sys.stdout.flush()
            sys.stderr.flush()
            os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
        sys.stderr.write("%s: error: matplotlib cannot be imported by %s; install Debian's python3-matplotlib "
                         "(apt-get install python3-matplotlib) and run the script with %s\n"
                         % (PROG, sys.executable, DEBIAN_PYTHON))
        sys.exit(EXIT_ENV)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker
    return plt, ticker


# ---------------------------------------------------------------------------------------------------------------
# Reading and checking the CSVs

class DataError(Exception):
    """A results file that is missing or cannot be read as the consolidation program writes it."""


MISSING = ("", "nan", "-nan", "+nan", "null", "none", "na")


def parse_number(text, where):
    t = text.strip()
    if t.lower() in MISSING:
        return None
    try:
        v = float(t)
    except ValueError:
        raise DataError("%s: %r is not a number" % (where, text))
    return v if math.isfinite(v) else None


# file -> (numeric columns needed, text columns needed, numeric columns used when present)
TABLES = {
    "properties.csv": (
        ("F0", "seed", "phi_target", "phi", "gelled", "z_mean", "z_se", "q", "q_se", "E", "E_se",
         "linear_points", "yield_strain_offset", "yield_stress_offset", "yield_strain_decompression",
         "decompression_yielded", "alpha_particles"),
        ("run",),
        ("alpha_contacts", "yield_stress_decompression", "holds_unconverged", "relaxed",
         "phi_stratification")),
    "stress_strain.csv": (("F0", "seed", "phi_target", "strain", "sigma"), ("run", "branch"), ("converged",)),
    "contact_numbers.csv": (("F0", "seed", "phi_target", "z", "fraction"), ("run",), ("phi",)),
    "fits.csv": (("F0", "seed", "ok", "exponent", "exponent_se", "prefactor", "points"), ("run", "quantity"),
                 ("prefactor_se", "r2")),
    "theory_curve.csv": (("phi", "P_Y_model", "yield_strain_model"), ("run",), ("F0", "seed")),
    # optional tables: profiles.csv (results folders from 2026-12-25 on), flocculation.csv (a flocculation stage)
    "profiles.csv": (("F0", "seed", "phi_target", "phi", "z_lo", "z_hi", "phi_local"), ("run",), ()),
    "flocculation.csv": (("F0", "seed", "time", "z_mean", "largest_cluster", "spans"), ("run",), ("extent_z",)),
}
OPTIONAL_TABLES = ("profiles.csv", "flocculation.csv")
TEXT_OPTIONAL = {"properties.csv": ("rolling", "q_status"), "fits.csv": ("why",)}


def read_table(folder, name):
    """Rows of folder/name as dicts: numeric columns as float or None (missing), text columns as str."""
    numeric, text, numeric_opt = TABLES[name]
    text_opt = TEXT_OPTIONAL.get(name, ())
    path = os.path.join(folder, name)
    if not os.path.isfile(path):
        raise DataError("%s: no such file" % path)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            raw = f.read().splitlines(keepends=True)
        # '#' lines above the header carry provenance (the accuracy preset and its bounds): not data.
        skipped = 0
        while skipped < len(raw) and raw[skipped].startswith("#"):
            skipped += 1
        lines = list(csv.reader(raw[skipped:]))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise DataError("%s: cannot be read as CSV: %s" % (path, e))
    if not lines or not any(c.strip() for c in lines[0]):
        raise DataError("%s: empty file (no header line)" % path)
    header = [c.strip() for c in lines[0]]
    missing = [c for c in numeric + text if c not in header]
    if missing:
        raise DataError("%s: header lacks column(s) %s (header: %s)" % (path, ", ".join(missing), ",".join(header)))
    index = {c: i for i, c in enumerate(header)}
    rows = []
    for lineno, cells in enumerate(lines[1:], start=2 + skipped):
        if not any(c.strip() for c in cells):
            continue  # blank line
        if len(cells) != len(header):
            raise DataError("%s:%d: %d fields, the header has %d" % (path, lineno, len(cells), len(header)))
        row = {}
        for c in numeric + tuple(x for x in numeric_opt if x in index):
            row[c] = parse_number(cells[index[c]], "%s:%d: column %s" % (path, lineno, c))
        for c in text + tuple(x for x in text_opt if x in index):
            row[c] = cells[index[c]].strip()
        if "run" in row and not row["run"]:
            raise DataError("%s:%d: empty run label" % (path, lineno))
        rows.append(row)
    return rows


def read_offsets(folder):
    """Per run label, the offset strain of the yield test (summary.json scene.offset); empty when no summary."""
    path = os.path.join(folder, "summary.json")
    if not os.path.isfile(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise DataError("%s: not valid JSON: %s" % (path, e))
    offsets = {}
    runs = summary.get("runs") if isinstance(summary, dict) else None
    for r in runs if isinstance(runs, list) else []:
        if not isinstance(r, dict):
            continue
        scene = r.get("scene") if isinstance(r.get("scene"), dict) else {}
        off = scene.get("offset")
        if isinstance(r.get("label"), str) and isinstance(off, (int, float)) and math.isfinite(off) and off > 0:
            offsets[r["label"]] = float(off)
    return offsets


def pkey(phi_target):
    return None if phi_target is None else round(phi_target, 9)


class Results:
    """The results folder, grouped by run."""

    def __init__(self, folder):
        self.folder = folder
        props = read_table(folder, "properties.csv")
        curves = read_table(folder, "stress_strain.csv")
        contacts = read_table(folder, "contact_numbers.csv")
        fits = read_table(folder, "fits.csv")
        theory = read_table(folder, "theory_curve.csv")
        optional = {name: read_table(folder, name) if os.path.isfile(os.path.join(folder, name)) else None
                    for name in OPTIONAL_TABLES}
        self.offsets = read_offsets(folder)

        self.run_info = {}      # run -> dict(F0, seed, rolling)
        for rows in (props, curves, contacts, fits):
            for r in rows:
                if r["run"] and r["run"] not in self.run_info:
                    self.run_info[r["run"]] = {"F0": r["F0"], "seed": r["seed"], "rolling": r.get("rolling", "")}
        for r in props:  # properties.csv is the one that knows the rolling model
            if r.get("rolling"):
                self.run_info[r["run"]]["rolling"] = r["rolling"]

        def order(run):
            i = self.run_info[run]
            return (i["F0"] if i["F0"] is not None else math.inf, i["rolling"],
                    i["seed"] if i["seed"] is not None else math.inf, run)
        self.runs = sorted(self.run_info, key=order)

        self.props = {run: [] for run in self.runs}
        for r in props:
            self.props[r["run"]].append(r)
        for rows in self.props.values():
            rows.sort(key=lambda r: (r["phi"] if r["phi"] is not None else math.inf))

        self.curves = {}        # (run, phi_target) -> branch -> [(strain, sigma)]
        for r in curves:
            if r["strain"] is None or r["sigma"] is None:
                continue
            self.curves.setdefault((r["run"], pkey(r["phi_target"])), {}).setdefault(r["branch"], []).append(
                (r["strain"], r["sigma"]))

        self.contacts = {}      # (run, phi_target) -> [(z, fraction)]
        for r in contacts:
            if r["z"] is None or r["fraction"] is None:
                continue
            self.contacts.setdefault((r["run"], pkey(r["phi_target"])), []).append((r["z"], r["fraction"]))

        self.fits = {(r["run"], r["quantity"]): r for r in fits}

        self.theory = {}        # run -> [(phi, P_Y_model, yield_strain_model)] sorted by phi
        for r in theory:
            if r["phi"] is not None and r["run"] in self.run_info:
                self.theory.setdefault(r["run"], []).append((r["phi"], r["P_Y_model"], r["yield_strain_model"]))
        for v in self.theory.values():
            v.sort()

        self.profiles = None    # (run, phi_target) -> [(z_lo, z_hi, phi_local)] sorted; None: no profiles.csv
        if optional["profiles.csv"] is not None:
            self.profiles = {}
            for r in optional["profiles.csv"]:
                if None in (r["z_lo"], r["z_hi"], r["phi_local"]) or r["run"] not in self.run_info:
                    continue
                self.profiles.setdefault((r["run"], pkey(r["phi_target"])), []).append(
                    (r["z_lo"], r["z_hi"], r["phi_local"]))
            for v in self.profiles.values():
                v.sort()
        self.flocculation = None  # run -> [(time, z_mean, largest_cluster, spans)]; None: no flocculation.csv
        if optional["flocculation.csv"] is not None:
            self.flocculation = {}
            for r in optional["flocculation.csv"]:
                if r["time"] is None:
                    continue
                self.flocculation.setdefault(r["run"], []).append(
                    (r["time"], r["z_mean"], r["largest_cluster"], r["spans"]))
            for v in self.flocculation.values():
                v.sort()

        f0s = sorted({self.run_info[r]["F0"] for r in self.runs if self.run_info[r]["F0"] is not None})
        self.f0_index = {f: i for i, f in enumerate(f0s)}
        self.many_seeds = len({self.run_info[r]["seed"] for r in self.runs}) > 1
        self.many_rolling = len({self.run_info[r]["rolling"] for r in self.runs}) > 1
        self.variant = {}       # run -> index among the runs of its F0
        for run in self.runs:
            f = self.run_info[run]["F0"]
            self.variant[run] = sum(1 for r in self.runs[:self.runs.index(run)] if self.run_info[r]["F0"] == f)

    # -- presentation
    def color(self, run):
        i = self.f0_index.get(self.run_info[run]["F0"], len(self.f0_index))
        return "C%d" % (i % 10)

    def marker(self, run):
        i = self.f0_index.get(self.run_info[run]["F0"], len(self.f0_index))
        return MARKERS[i % len(MARKERS)]

    def linestyle(self, run):
        return LINESTYLES[self.variant[run] % len(LINESTYLES)]

    def label(self, run):
        i = self.run_info[run]
        s = r"$F_0/k_nD$ = %s" % fmt(i["F0"])
        if self.many_rolling and i["rolling"]:
            s += ", rolling %s" % i["rolling"]
        if self.many_seeds:
            s += ", seed %s" % fmt(i["seed"])
        return s

    def short(self, run):
        i = self.run_info[run]
        s = "F0 = %s" % fmt(i["F0"])
        if self.many_rolling and i["rolling"]:
            s += " (%s)" % i["rolling"]
        if self.many_seeds:
            s += " seed %s" % fmt(i["seed"])
        return s

    def first_seed_runs(self):
        """Per (F0, rolling), the run with the smallest seed."""
        out, seen = [], set()
        for run in self.runs:
            i = self.run_info[run]
            if (i["F0"], i["rolling"]) not in seen:
                seen.add((i["F0"], i["rolling"]))
                out.append(run)
        return out

    def series(self, run, column, positive=False):
        """(phi, value, row) of run where phi and the value are present (and > 0 when positive)."""
        out = []
        for r in self.props[run]:
            v, phi = r.get(column), r["phi"]
            if v is None or phi is None or (positive and (v <= 0 or phi <= 0)):
                continue
            out.append((phi, v, r))
        return out

    def fit(self, run, quantity):
        f = self.fits.get((run, quantity))
        if f and f["ok"] == 1 and f["exponent"] is not None and f["prefactor"] is not None and f["prefactor"] > 0:
            return f
        return None


def fmt(v, digits=3):
    if v is None:
        return "n/a"
    return ("%%.%dg" % digits) % v


def pm(value, se, digits=2):
    if se is None:
        return ("%%.%df" % digits) % value
    return ("%%.%df \\pm %%.%df" % (digits, digits)) % (value, se)


# ---------------------------------------------------------------------------------------------------------------
# Drawing helpers

class Canvas:
    def __init__(self, plt, ticker, outdir):
        self.plt, self.ticker, self.outdir = plt, ticker, outdir
        self.written = []

    def figure(self, ncols=1, width=6.2, height=4.6):
        fig, axes = self.plt.subplots(1, ncols, figsize=(width * ncols, height), squeeze=False)
        return fig, list(axes[0])

    def save(self, fig, name, description):
        fd, tmp = tempfile.mkstemp(prefix="." + name + ".", suffix=".tmp", dir=self.outdir)
        os.close(fd)
        try:
            fig.savefig(tmp, format="png", dpi=DPI, bbox_inches="tight")
            os.chmod(tmp, FILE_MODE)
            os.replace(tmp, os.path.join(self.outdir, name))
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
            self.plt.close(fig)
        self.written.append((name, description))
        print("%s: wrote %s" % (PROG, os.path.join(self.outdir, name)))

    def write_index(self):
        text = "".join("%s  %s\n" % (n, d) for n, d in self.written)
        fd, tmp = tempfile.mkstemp(prefix=".index.txt.", suffix=".tmp", dir=self.outdir)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(text)
            os.chmod(tmp, FILE_MODE)
            os.replace(tmp, os.path.join(self.outdir, "index.txt"))
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)

    # -- axes decoration
    @staticmethod
    def style(ax, xlabel, ylabel, title=None):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if title:
            ax.set_title(title, fontsize=10)
        ax.grid(True, which="major", alpha=0.35)
        ax.grid(True, which="minor", alpha=0.12)

    @staticmethod
    def no_data(ax, what="no data"):
        ax.text(0.5, 0.5, what, transform=ax.transAxes, ha="center", va="center", fontsize=14, color="0.45",
                bbox=dict(boxstyle="round,pad=0.3", fc="white", ec="0.8"), zorder=10)

    @staticmethod
    def notes(ax, lines):
        if lines:
            ax.annotate("\n".join(lines), xy=(0, 0), xycoords="axes fraction", xytext=(0, -42),
                        textcoords="offset points", ha="left", va="top", fontsize=7.5, color="0.3")

    def log_axes(self, ax, x=True, y=True):
        """Log scales with readable labels also when the data span less than a decade."""
        t = self.ticker
        for on, axis, setter in ((x, ax.xaxis, ax.set_xscale), (y, ax.yaxis, ax.set_yscale)):
            if not on:
                continue
            setter("log")
            lo, hi = (ax.get_xlim() if axis is ax.xaxis else ax.get_ylim())
            if lo > 0 and hi / lo < 30:
                if hi / lo < 2:
                    subs = (1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)
                elif hi / lo < 8:
                    subs = (1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)
                else:
                    subs = (1.0, 2.0, 3.0, 5.0)
                axis.set_major_locator(t.LogLocator(base=10, subs=subs))
                axis.set_major_formatter(t.FuncFormatter(lambda v, _: "%g" % float("%.3g" % v)))
                axis.set_minor_locator(t.LogLocator(base=10, subs=tuple(range(1, 10))))
                axis.set_minor_formatter(t.NullFormatter())

    @staticmethod
    def legend(ax, **kw):
        handles, labels = ax.get_legend_handles_labels()
        if handles:
            # data (error-bar containers) before the lines drawn through them
            order = sorted(range(len(handles)), key=lambda i: (not isinstance(handles[i], tuple), i))
            ax.legend([handles[i] for i in order], [labels[i] for i in order], fontsize=7.5, framealpha=0.85, **kw)


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


FILE_MODE = 0o666 & ~_umask()   # what open() would have given; mkstemp makes 0600


def geomean(vals):
    return math.exp(sum(math.log(v) for v in vals) / len(vals))


def logspace(lo, hi, n=60):
    if lo == hi:
        lo, hi = lo * 0.97, hi * 1.03
    a, b = math.log(lo), math.log(hi)
    return [math.exp(a + (b - a) * k / (n - 1)) for k in range(n)]


def span(values, pad=0.04):
    lo, hi = min(values), max(values)
    return lo * (1 - pad), hi * (1 + pad)


# ---------------------------------------------------------------------------------------------------------------
# Figures

def intercept(points, E):
    """Least-squares intercept of sigma = E*strain + b over points with the slope fixed at E."""
    return sum(s - E * e for e, s in points) / len(points)


def branch_order(name):
    tail = name.rsplit("_", 1)[-1]
    return (0, int(tail)) if tail.isdigit() else (1, name)


def draw_stress_strain(cv, ax, res, run, row):
    color = res.color(run)
    offset = res.offsets.get(run, DEFAULT_OFFSET)
    title = r"%s, $\phi$ = %s" % (res.label(run), fmt(row["phi"]))
    cv.style(ax, r"strain $\varepsilon$", r"stress $\sigma D/k_n$", title)
    notes = []
    branches = res.curves.get((run, pkey(row["phi_target"])), {})
    load = sorted(branches.get("loading", []))
    unload = sorted((b for b in branches if b != "loading"), key=branch_order)
    if not load and not unload:
        cv.no_data(ax, "no stress-strain data")
        return
    ys = [s for _, s in load] + [s for b in unload for _, s in branches[b]]
    xs = [e for e, _ in load] + [e for b in unload for e, _ in branches[b]]

    for k, b in enumerate(unload):
        pts = branches[b]  # in the order written (decreasing strain)
        ax.plot([e for e, _ in pts], [s for _, s in pts], "-", lw=0.9, color=color, alpha=0.55,
                label="unloading branches (%d)" % len(unload) if k == 0 else None)

    E, n = row["E"], row["linear_points"]
    n = int(n) if n is not None else 0
    n_fit = min(n, len(load))
    if load:
        if n_fit > 0:
            ax.plot([e for e, _ in load[:n_fit]], [s for _, s in load[:n_fit]], res.marker(run), ms=4.5,
                    color=color, ls="none", label="loading, linear region (%d points)" % n_fit)
        if len(load) > n_fit:
            ax.plot([e for e, _ in load[n_fit:]], [s for _, s in load[n_fit:]], res.marker(run), ms=4.5,
                    mfc="white", color=color, ls="none", label="loading" if n_fit == 0 else "loading, beyond")
    else:
        notes.append("no loading branch")

    lo_x, hi_x = min(xs + [0.0]), max(xs)
    if E is not None and n_fit > 0:
        b = intercept(load[:n_fit], E)
        line_x = [lo_x, hi_x]
        ax.plot(line_x, [E * e + b for e in line_x], "-", color="0.25", lw=1.1,
                label=r"elastic: $E\varepsilon + b$, $E$ = %s, $b$ = %s" % (fmt(E), fmt(b, 2)))
        off_x = [max(lo_x, offset), hi_x]
        ax.plot(off_x, [E * (e - offset) + b for e in off_x], "--", color="0.25", lw=1.1,
                label=r"%g %% offset: $E(\varepsilon - %g) + b$" % (100 * offset, offset))
    elif E is None:
        notes.append("no modulus E: elastic and offset lines not drawn")
    else:
        notes.append("linear_points missing or 0: elastic and offset lines not drawn")

    ey, sy = row["yield_strain_offset"], row["yield_stress_offset"]
    if ey is not None and sy is not None:
        ax.plot([ey], [sy], "*", ms=15, color="crimson", mec="black", mew=0.6, zorder=5,
                label=r"offset yield: $\varepsilon_y$ = %s, $\sigma_y$ = %s" % (fmt(ey), fmt(sy)))
        ys.append(sy)
    else:
        notes.append("no 0.1 % offset yield point (not reached within the tested strain, or missing)")

    ed, yielded = row["yield_strain_decompression"], row["decompression_yielded"]
    if ed is not None and yielded == 1:
        ax.axvline(ed, color="darkorange", ls=":", lw=1.4, label=r"decompression yield $\varepsilon$ = %s" % fmt(ed))
    elif ed is not None:
        notes.append("decompression: not yielded (decompression_yielded = %s) up to strain %s"
                     % (fmt(yielded), fmt(ed)))
    elif yielded == 1:
        notes.append("decompression: decompression_yielded = 1 but yield_strain_decompression is missing")

    ymax, ymin = max(ys), min(ys + [0.0])
    pad = 0.06 * (ymax - ymin if ymax > ymin else abs(ymax) or 1e-12)
    ax.set_ylim(ymin - pad, ymax + pad)
    xpad = 0.03 * (hi_x - lo_x if hi_x > lo_x else 1e-3)
    ax.set_xlim(lo_x - xpad, hi_x + xpad)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    ax.xaxis.set_major_locator(cv.ticker.MaxNLocator(nbins=6))
    cv.legend(ax, loc="lower right")
    cv.notes(ax, notes)


def fig_stress_strain(cv, res, which):
    runs = res.first_seed_runs()
    fig, axes = cv.figure(max(1, len(runs)), width=6.0, height=4.8)
    if not runs:
        cv.style(axes[0], r"strain $\varepsilon$", r"stress $\sigma D/k_n$")
        cv.no_data(axes[0])
    for ax, run in zip(axes, runs):
        gelled = [r for r in res.props[run] if r["gelled"] == 1 and r["phi"] is not None]
        if not gelled:
            cv.style(ax, r"strain $\varepsilon$", r"stress $\sigma D/k_n$", res.label(run))
            cv.no_data(ax, "no gelled volume fraction")
            continue
        draw_stress_strain(cv, ax, res, run, gelled[0] if which == "low" else gelled[-1])
    name = "stress_strain_%s_phi.png" % which
    desc = ("loading/unloading stress-strain curves at the %s gelled phi of each F0 (first seed), with the elastic "
            "line, the 0.1 %% offset line and the offset yield point (seed Fig. 6%s)"
            % ("lowest" if which == "low" else "highest", "a" if which == "low" else "b"))
    cv.save(fig, name, desc)


def plot_power_law_fit(ax, res, run, quantity, xs, symbol, extra=""):
    f = res.fit(run, quantity)
    if not f or not xs:
        return False
    grid = logspace(min(xs), max(xs))
    ax.plot(grid, [f["prefactor"] * x ** f["exponent"] for x in grid], res.linestyle(run), color=res.color(run),
            lw=1.2, label=r"fit %s: $%s \propto \phi^{%s}$%s" % (res.short(run), symbol,
                                                               pm(f["exponent"], f["exponent_se"]), extra))
    return True


def fit_note(res, run, quantity):
    f = res.fits.get((run, quantity))
    if f is None:
        return "%s: no %s fit in fits.csv" % (res.short(run), quantity)
    if res.fit(run, quantity) is None:
        return "%s: %s fit not available (%s)" % (res.short(run), quantity, f.get("why") or "ok = 0 or empty")
    return None


def scatter_series(ax, res, run, pts, err=None, label=None, open_marker=False, ms=6):
    """pts: [(phi, value, row)]; gelled == 0 rows drawn open."""
    color, marker = res.color(run), res.marker(run)
    for gel, suffix in ((True, ""), (False, " (not gelled)")):
        sel = [p for p in pts if (p[2]["gelled"] != 0) == gel]
        if not sel:
            continue
        yerr = None
        if err:
            yerr = [p[2].get(err) or 0.0 for p in sel]
        face = "white" if (open_marker or not gel) else color
        ax.errorbar([p[0] for p in sel], [p[1] for p in sel], yerr=yerr, fmt=marker, color=color, mfc=face, ms=ms,
                    capsize=2.5, elinewidth=0.9, ls="none", label=(label or res.label(run)) + suffix)


def reference_slope(ax, xs, ys, slope, label):
    """A line of the given log-log slope through the geometric centre of the plotted points."""
    if not xs:
        return
    x0, y0 = geomean(xs), geomean(ys)
    grid = logspace(min(xs), max(xs))
    ax.plot(grid, [y0 * (x / x0) ** slope for x in grid], ":", color="black", lw=1.3, label=label)


def fig_scalar_loglog(cv, res, name, desc, column, quantity, symbol, ylabel, err=None, reference=None,
                      theory_index=None, extra_fit_label=None, extra=None, extra_notes=()):
    fig, axes = cv.figure()
    ax = axes[0]
    cv.style(ax, r"volume fraction $\phi$", ylabel)
    notes, all_x, all_y = list(extra_notes), [], []
    for run in res.runs:
        pts = res.series(run, column, positive=True)
        dropped = len(res.series(run, column)) - len(pts)
        if dropped:
            notes.append("%s: %d non-positive %s value(s) not shown on log axes" % (res.short(run), dropped, column))
        if not pts:
            notes.append("%s: no %s values" % (res.short(run), column))
        else:
            scatter_series(ax, res, run, pts, err=err)
            all_x += [p[0] for p in pts]
            all_y += [p[1] for p in pts]
        xs = [p[0] for p in pts]
        if theory_index is not None:
            th = [(t[0], t[theory_index]) for t in res.theory.get(run, [])
                  if t[theory_index] is not None and t[theory_index] > 0 and t[0] > 0]
            if th:
                ax.plot([t[0] for t in th], [t[1] for t in th], "--", color=res.color(run), lw=1.2, alpha=0.8,
                        label="Eq. 21 fit %s" % res.short(run))
                all_x += [t[0] for t in th]
                all_y += [t[1] for t in th]
            else:
                notes.append("%s: no theory curve" % res.short(run))
        plot_power_law_fit(ax, res, run, quantity, xs, symbol,
                           extra_fit_label(res.fits.get((run, quantity))) if extra_fit_label else "")
        n = fit_note(res, run, quantity)
        if n and pts:
            notes.append(n)
    if extra:
        ex_x, ex_y = extra(ax, all_x)
        all_x += ex_x
        all_y += ex_y
    data = [(p[0], p[1]) for run in res.runs for p in res.series(run, column, positive=True)]
    if all_x:
        if reference and data:
            reference_slope(ax, [d[0] for d in data], [d[1] for d in data], reference[0], reference[1])
        ax.set_xlim(*span(all_x))
        ax.set_ylim(*span(all_y, 0.15))
        cv.log_axes(ax)
        cv.legend(ax, loc="best")
    if not data:
        cv.no_data(ax)
    cv.notes(ax, notes)
    cv.save(fig, name, desc)


def fig_yield_stress(cv, res):
    fig_scalar_loglog(
        cv, res, "yield_stress.png",
        "compressive yield stress P_Y (0.1 %% offset) vs phi, log-log, per F0, with the power-law fits, the fitted "
        "Eq. 21 curves (dashed) and the seed's slope %g (seed Fig. 9)" % SEED_SLOPE_PY,
        "yield_stress_offset", "P_Y", "P_Y", r"yield stress $P_Y D/k_n$ (0.1 % offset)",
        reference=(SEED_SLOPE_PY, "seed: slope %g" % SEED_SLOPE_PY), theory_index=1)


def fig_modulus(cv, res):
    fig_scalar_loglog(
        cv, res, "modulus.png",
        "compressive elastic modulus E vs phi, log-log, per F0, error bars E_se, with power-law fits (seed Fig. 7b)",
        "E", "E", "E", r"elastic modulus $E D/k_n$", err="E_se")


def fig_correlation_length(cv, res):
    def df_label(f):
        if not f or f["exponent"] is None or f["exponent"] == 0:
            return ""
        d_f = 3 + 1 / f["exponent"]
        se = f["exponent_se"] / f["exponent"] ** 2 if f["exponent_se"] is not None else None
        return r", $d_f = %s$" % pm(d_f, se)
    status = ["%s: q_status = %s at phi = %s" % (res.short(run), r["q_status"], fmt(r["phi"]))
              for run in res.runs for r in res.props[run]
              if r.get("q_status") not in (None, "", "crossed") and r["q"] is not None]
    fig_scalar_loglog(
        cv, res, "correlation_length.png",
        "correlation length q vs phi, log-log, error bars q_se, with power-law fits (exponent and "
        "d_f = 3 + 1/exponent) and the seed's slope %g (seed Fig. 5)" % SEED_Q_SLOPE,
        "q", "q", "q", r"correlation length $q/D$", err="q_se",
        reference=(SEED_Q_SLOPE, r"seed: slope %g ($d_f$ = 2.3)" % SEED_Q_SLOPE), extra_fit_label=df_label,
        extra_notes=status)


def fig_load_bearing(cv, res):
    def seed_law(ax, xs):
        lo, hi = min(xs + [0.145]), max(xs + [0.34])
        grid = logspace(lo, hi)
        ys = [SEED_ALPHA[0] * x ** SEED_ALPHA[1] for x in grid]
        ax.plot(grid, ys, "--", color="black", lw=1.2, label=r"seed: $\alpha = 3.3\,\phi^{4/3}$")
        return [lo, hi], [ys[0], ys[-1]]

    fig_scalar_loglog(
        cv, res, "load_bearing.png",
        "fraction of load-bearing particles alpha_particles (95 % of the elastic energy rise) vs phi, log-log, per F0, "
        "with power-law fits and the seed's alpha = 3.3 phi^(4/3) (seed Fig. 8)",
        "alpha_particles", "alpha", r"\alpha", r"load-bearing particle fraction $\alpha$", extra=seed_law)


def fig_yield_strain(cv, res):
    fig, axes = cv.figure()
    ax = axes[0]
    cv.style(ax, r"volume fraction $\phi$", r"yield strain $\varepsilon_y$")
    notes, any_data = [], False
    for run in res.runs:
        color, marker = res.color(run), res.marker(run)
        off = res.series(run, "yield_strain_offset")
        if off:
            ax.plot([p[0] for p in off], [p[1] for p in off], marker, color=color, ms=7, ls="none",
                    label="0.1 %% offset, %s" % res.short(run))
            any_data = True
        else:
            notes.append("%s: no 0.1 %% offset yield strain" % res.short(run))
        dec = res.series(run, "yield_strain_decompression")
        yes = [p for p in dec if p[2]["decompression_yielded"] == 1]
        bound = [p for p in dec if p[2]["decompression_yielded"] != 1]
        if yes:
            ax.plot([p[0] for p in yes], [p[1] for p in yes], marker, color=color, mfc="white", mew=1.4, ms=7,
                    ls="none", label="decompression, %s" % res.short(run))
            any_data = True
        if bound:
            ax.plot([p[0] for p in bound], [p[1] for p in bound], "^", color=color, mfc="white", ms=7, ls="none",
                    label="decompression not yielded up to (lower bound), %s" % res.short(run))
            any_data = True
        if not dec:
            notes.append("%s: no decompression yield strain" % res.short(run))
        th = [(t[0], t[2]) for t in res.theory.get(run, []) if t[2] is not None]
        if th:
            ax.plot([t[0] for t in th], [t[1] for t in th], "--", color=color, lw=1.1, alpha=0.8,
                    label="Eq. 21 fit %s" % res.short(run))
        f = res.fit(run, "yield_strain")
        if f and off:
            xs = [p[0] for p in off]
            grid = logspace(min(xs), max(xs))
            ax.plot(grid, [f["prefactor"] * x ** f["exponent"] for x in grid], res.linestyle(run), color=color,
                    lw=0.9, alpha=0.7, label=r"fit %s: $\varepsilon_y \propto \phi^{%s}$"
                    % (res.short(run), pm(f["exponent"], f["exponent_se"])))
    ax.plot([p[0] for p in SEED_YIELD_STRAIN], [p[1] for p in SEED_YIELD_STRAIN], "*", color="black", ms=13,
            ls="none", label="seed (0.1 % offset)")
    if not any_data:
        cv.no_data(ax)
    ax.set_ylim(bottom=0)
    cv.legend(ax, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    cv.notes(ax, notes)
    cv.save(fig, "yield_strain.png",
            "yield strain vs phi, linear axes: 0.1 % offset (filled), decompression (open; triangles = not yielded, "
            "a lower bound), Eq. 21 model (dashed), seed's 0.0183 at 0.145 and 0.023 at 0.34 (stars) (seed Fig. 7a)")


def fig_coordination(cv, res):
    fig, axes = cv.figure()
    ax = axes[0]
    cv.style(ax, r"volume fraction $\phi$", r"mean coordination number $\langle z \rangle$")
    notes, any_data = [], False
    for run in res.runs:
        pts = res.series(run, "z_mean")
        if pts:
            scatter_series(ax, res, run, pts, err="z_se")
            ax.plot([p[0] for p in pts], [p[1] for p in pts], res.linestyle(run), color=res.color(run), lw=0.7,
                    alpha=0.5)
            any_data = True
        else:
            notes.append("%s: no z_mean values" % res.short(run))
    ax.plot([p[0] for p in SEED_Z], [p[1] for p in SEED_Z], "*", color="black", ms=13, ls="none",
            label="seed (Fig. 2/4)")
    if not any_data:
        cv.no_data(ax)
    cv.legend(ax, loc="best")
    cv.notes(ax, notes)
    cv.save(fig, "coordination.png",
            "mean coordination number z vs phi per F0 (error bars z_se), seed's 3.76 at 0.145 and 4.11 at 0.34 "
            "(stars) (seed Fig. 4)")


def fig_contact_distributions(cv, res):
    fig, axes = cv.figure(width=7.0)
    ax = axes[0]
    run = next((r for r in res.runs if any(k[0] == r for k in res.contacts)), None)
    cv.style(ax, r"contact number $z$", "fraction of particles",
             res.label(run) if run else None)
    if run is None:
        cv.no_data(ax)
    else:
        keys = sorted((k for k in res.contacts if k[0] == run), key=lambda k: k[1] if k[1] is not None else 0)
        phi_of = {pkey(r["phi_target"]): r for r in res.props[run]}
        width = 0.8 / len(keys)
        cmap = cv.plt.get_cmap("viridis")
        zs_all = set()
        for j, k in enumerate(keys):
            pts = sorted(res.contacts[k])
            zs_all.update(int(round(z)) for z, _ in pts)
            row = phi_of.get(k[1])
            phi = row["phi"] if row and row["phi"] is not None else k[1]
            label = r"$\phi$ = %s" % fmt(phi)
            if row and row["z_mean"] is not None:
                label += r", $\langle z\rangle$ = %.2f" % row["z_mean"]
            ax.bar([z - 0.4 + width * (j + 0.5) for z, _ in pts], [f for _, f in pts], width=width * 0.95,
                   color=cmap(j / max(1, len(keys) - 1) * 0.85), label=label)
        ax.set_xticks(sorted(zs_all))
        ax.set_ylim(bottom=0)
        ax.grid(False, axis="x")
        cv.legend(ax, loc="upper right")
    cv.save(fig, "contact_distributions.png",
            "distribution of the number of contacts per particle (fraction vs z) at each phi of the first F0 "
            "(seed Fig. 2)")


def fig_profiles(cv, res):
    """phi along z at every target phi, one panel per F0 (first seed), height over the sample's extent."""
    runs = [r for r in res.first_seed_runs() if any(k[0] == r for k in res.profiles)]
    if not runs:
        return
    fig, axes = cv.figure(ncols=len(runs), width=5.2)
    cmap = cv.plt.get_cmap("viridis")
    for ax, run in zip(axes, runs):
        cv.style(ax, r"height $(z - z_\mathrm{lo}) / h$ over the sample", r"local volume fraction $\phi(z)$",
                 res.label(run))
        keys = sorted((k for k in res.profiles if k[0] == run), key=lambda k: k[1] if k[1] is not None else 0)
        phi_of = {pkey(r["phi_target"]): r for r in res.props[run]}
        for j, k in enumerate(keys):
            bins = res.profiles[k]
            lo, hi = bins[0][0], bins[-1][1]
            xs, ys = [], []
            for a, b, v in bins:  # a step line: each bin's value across its width
                xs += [(a - lo) / (hi - lo), (b - lo) / (hi - lo)]
                ys += [v, v]
            row = phi_of.get(k[1])
            phi = row["phi"] if row and row["phi"] is not None else k[1]
            strat = row.get("phi_stratification") if row else None
            label = r"$\phi$ = %s" % fmt(phi) + ("" if strat is None else ", strat. %+.2f" % strat)
            color = cmap(j / max(1, len(keys) - 1) * 0.85)
            ax.plot(xs, ys, color=color, lw=1.2, label=label)
            if phi is not None:
                ax.axhline(phi, color=color, lw=0.6, ls=":")
        ax.set_xlim(0, 1)
        ax.set_ylim(bottom=0)
        cv.legend(ax, loc="best")
    cv.save(fig, "profiles.png",
            "volume fraction along z at each target phi (first seed of each F0; dotted: the sample's phi; "
            "strat.: phi_stratification); a homogeneous sample is flat (issue 15; the seed's homogeneity)")


def fig_flocculation(cv, res):
    """The flocculation stage: mean z and the largest cluster's share over time; where it first spans."""
    runs = [r for r in res.runs if res.flocculation.get(r)]
    if not runs:
        return
    fig, axes = cv.figure(ncols=2, width=5.2)
    cv.style(axes[0], r"time at fixed walls $t\,/\,\sqrt{mD/k_n}$", r"mean coordination $\langle z \rangle$ (free)")
    cv.style(axes[1], r"time at fixed walls $t\,/\,\sqrt{mD/k_n}$", "largest cluster / free particles")
    for run in runs:
        pts = res.flocculation[run]
        t = [p[0] for p in pts]
        for ax, col in ((axes[0], 1), (axes[1], 2)):
            ax.plot(t, [p[col] for p in pts], res.linestyle(run), color=res.color(run), lw=1.2, label=res.label(run))
        first = next((p for p in pts if p[3]), None)
        if first is not None:  # the first sample at which the largest cluster wraps around x and y
            axes[1].plot([first[0]], [first[2]], marker="*", color=res.color(run), ms=12, ls="none",
                         label="spans the box (%s)" % res.short(run))
    axes[1].set_ylim(0, 1.02)
    for ax in axes:
        cv.legend(ax, loc="best")
    cv.save(fig, "flocculation.png",
            "flocculation stage at fixed walls: mean coordination of the free particles and the largest cluster's "
            "share over time; star: the largest cluster first wraps around the periodic box")


def build_all(folder):
    res = Results(folder)          # all reading and checking happens before anything is drawn
    plt, ticker = _load_matplotlib()
    outdir = os.path.join(folder, "figures")
    os.makedirs(outdir, exist_ok=True)
    cv = Canvas(plt, ticker, outdir)
    fig_stress_strain(cv, res, "low")
    fig_stress_strain(cv, res, "high")
    fig_yield_stress(cv, res)
    fig_modulus(cv, res)
    fig_yield_strain(cv, res)
    fig_coordination(cv, res)
    fig_contact_distributions(cv, res)
    fig_correlation_length(cv, res)
    fig_load_bearing(cv, res)
    if res.profiles is not None:
        fig_profiles(cv, res)
    if res.flocculation is not None:
        fig_flocculation(cv, res)
    cv.write_index()
    print("%s: wrote %s (%d figures)" % (PROG, os.path.join(outdir, "index.txt"), len(cv.written)))


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    ap.add_argument("results_dir", help="folder written by the consolidation program")
    args = ap.parse_args(argv)
    if not os.path.isdir(args.results_dir):
        sys.stderr.write("%s: error: %s is not a directory\n" % (PROG, args.results_dir))
        return EXIT_DATA
    try:
        build_all(args.results_dir)
    except DataError as e:
        sys.stderr.write("%s: error: %s\n" % (PROG, e))
        return EXIT_DATA
    return 0


if __name__ == "__main__":
    sys.exit(main())
