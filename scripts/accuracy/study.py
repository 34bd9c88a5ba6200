#!/usr/bin/env python3
"""Runs the accuracy study of docs/accuracy.md: the consolidation experiment (gelmech-consolidate) once per
variant of variants.json (a reference and one or more knobs changed from a base), for the same attractions and
seeds, each into <out>/<variant>/ (a results folder with costs.csv). A variant whose folder is complete and was made
by the same command is skipped, and one that was interrupted (its <out>/<variant>.work/ is there) is continued from
its checkpoints (gelmech-consolidate --resume; its costs.csv then counts the wall time of the last part only, its
steps are whole), so an interrupted study continues where it stopped; report.py then compares the variants with the
reference.

Usage: study.py <gelmech-consolidate> <out dir> [--variants a,b,...] [--group NAME] [--jobs 2] [--dry-run]

Exit codes: 0 every variant done; 1 a variant failed (the others are still run); 2 bad command line."""
import argparse
import json
import os
import shlex
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def load_variants(path):
    with open(path, encoding="utf-8") as f:
        spec = json.load(f)
    base = spec["base"]
    out = []
    for v in spec["variants"]:
        sets = dict(base.get("set", {}))
        for k, val in v.get("set", {}).items():
            sets[k] = val
        out.append({"name": v["name"], "group": v.get("group", ""), "knob": v.get("knob", ""),
                    "value": v.get("value", ""), "physics": bool(v.get("physics", False)), "set": sets,
                    "F0": v.get("F0", base["F0"]), "seeds": v.get("seeds", base["seeds"])})
    return spec, out


def command(exe, v, out_dir, jobs):
    cmd = [exe, "--F0", ",".join(repr(float(x)) for x in v["F0"]), "--seeds", str(v["seeds"]),
           "--jobs", str(jobs), "--no-figures", "--out", out_dir]
    for k, val in sorted(v["set"].items()):
        cmd += ["--set", "%s=%s" % (k, json.dumps(val))]
    return cmd


def done(out_dir, cmd):
    path = os.path.join(out_dir, "summary.json")
    if not os.path.isfile(path) or not os.path.isfile(os.path.join(out_dir, "costs.csv")):
        return False
    try:
        with open(path, encoding="utf-8") as f:
            s = json.load(f)
    except (OSError, ValueError):
        return False
    return s.get("study_command") == " ".join(shlex.quote(c) for c in cmd[1:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("exe")
    ap.add_argument("out")
    ap.add_argument("--spec", default=os.path.join(HERE, "variants.json"))
    ap.add_argument("--variants", default="", help="comma-separated names (default: all)")
    ap.add_argument("--group", default="", help="only the variants of this group")
    ap.add_argument("--jobs", type=int, default=2, help="runs in parallel within a variant")
    ap.add_argument("--dry-run", action="store_true")
    a = ap.parse_args()
    if a.jobs < 1:
        ap.error("--jobs must be >= 1")
    _, variants = load_variants(a.spec)
    wanted = [n for n in a.variants.split(",") if n]
    unknown = [n for n in wanted if n not in {v["name"] for v in variants}]
    if unknown:
        ap.error("unknown variant(s): " + ", ".join(unknown))
    by_name = {v["name"]: v for v in variants}
    todo = [by_name[n] for n in wanted] if wanted else variants  # in the order asked for
    todo = [v for v in todo if not a.group or v["group"] == a.group]
    os.makedirs(a.out, exist_ok=True)
    failed = []
    for v in todo:
        out_dir = os.path.join(a.out, v["name"])
        cmd = command(a.exe, v, out_dir, a.jobs)
        if done(out_dir, cmd):
            print("study: %-22s done before" % v["name"], flush=True)
            continue
        print("study: %-22s %s" % (v["name"], " ".join(shlex.quote(c) for c in cmd)), flush=True)
        if a.dry_run:
            continue
        run = cmd
        if os.path.isfile(os.path.join(out_dir + ".work", ".gelmech-owned")):
            run = cmd + ["--resume"]
            print("study: %-22s continues from %s.work/" % (v["name"], out_dir), flush=True)
        t0 = time.time()
        with open(out_dir + ".log", "a" if run is not cmd else "w", encoding="utf-8") as log:
            rc = subprocess.call(run, stdout=log, stderr=subprocess.STDOUT)
        if rc != 0:
            print("study: %-22s FAILED (exit %d, see %s.log)" % (v["name"], rc, out_dir), flush=True)
            failed.append(v["name"])
            continue
        # Remember the command in the summary (so a rerun knows the folder is this variant's).
        path = os.path.join(out_dir, "summary.json")
        with open(path, encoding="utf-8") as f:
            s = json.load(f)
        s["study_command"] = " ".join(shlex.quote(c) for c in cmd[1:])
        s["study_variant"] = v
        tmp = path + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(s, f, indent=1)
        os.replace(tmp, path)
        print("study: %-22s %.0f s" % (v["name"], time.time() - t0), flush=True)
    if failed:
        print("study: failed: " + ", ".join(failed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
