#!/bin/sh
# A tiny study with a flocculation stage, figures drawn: flocculation.csv holds the stage's samples (the first at
# t = 0 with no contacts, the last at flocculate_time), profiles.csv a profile per target whose bins integrate to
# the free spheres' volume, and the figure script draws profiles.png and flocculation.png (index.txt lists them).
# Without the stage there is no flocculation.csv and no flocculation figure.
# Usage: flocculation_test.sh <gelmech-consolidate> <scratch dir>
set -u
exe=$1; dir=$2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
tiny="--set n=300 --set phi_targets=[0.2,0.26] --set max_test_strain=0.004 --set probe_every=2 --F0 0.025"
# shellcheck disable=SC2086
"$exe" $tiny --set flocculate_time=3000 --set flocculate_every=500 --out floc > floc.log 2>&1 \
  || { tail -5 floc.log; fail "the study with flocculation: exit $?"; }
for f in flocculation.csv profiles.csv figures/profiles.png figures/flocculation.png; do
  [ -s "floc/$f" ] || fail "floc/$f is missing"
done
grep -q "^profiles.png " floc/figures/index.txt || fail "index.txt does not list profiles.png"
grep -q "^flocculation.png " floc/figures/index.txt || fail "index.txt does not list flocculation.png"
python3 - floc <<'PY' || fail "the tables"
import csv, json, math, sys
d = sys.argv[1]
rows = [r for r in csv.DictReader(l for l in open(d + "/flocculation.csv") if not l.startswith("#"))]
assert len(rows) == 7, len(rows)                       # t = 0, 500, ..., 3000
assert float(rows[0]["time"]) == 0 and float(rows[0]["z_mean"]) == 0 and int(float(rows[0]["clusters"])) == 300
assert abs(float(rows[-1]["time"]) - 3000) < 0.2       # flocculate_time, rounded to steps of dt = 0.189
assert float(rows[-1]["z_mean"]) > 1                   # the spheres flocculated
s = json.load(open(d + "/summary.json"))["runs"][0]
assert s["flocculation"]["end"] == "time" and s["flocculation"]["steps"] == int(float(rows[-1]["step"]))
L = s["derived"]["L"]
prof = [r for r in csv.DictReader(l for l in open(d + "/profiles.csv") if not l.startswith("#"))]
for target in {r["phi_target"] for r in prof}:
    bins = [r for r in prof if r["phi_target"] == target]
    vol = sum(float(r["phi_local"]) * L * L * (float(r["z_hi"]) - float(r["z_lo"])) for r in bins)
    assert abs(vol - 300 * math.pi / 6) < 1e-9 * vol, (target, vol)
PY
# shellcheck disable=SC2086
"$exe" $tiny --out plain > plain.log 2>&1 || { tail -5 plain.log; fail "the study without flocculation: exit $?"; }
[ -e plain/flocculation.csv ] && fail "plain/flocculation.csv exists without the stage"
grep -q "^flocculation.png " plain/figures/index.txt && fail "a flocculation figure without the stage"
[ -s plain/profiles.csv ] || fail "plain/profiles.csv is missing"
echo "flocculation checks passed"
