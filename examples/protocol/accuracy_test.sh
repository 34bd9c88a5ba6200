#!/bin/sh
# gelmech-consolidate states the accuracy of its results: the preset a run's knobs amount to and its measured bounds,
# on the console, in summary.json and above the header of every CSV table; a knob changed by --set makes the run
# custom and names that knob; a preset name it does not know is a usage error.
# Usage: accuracy_test.sh <gelmech-consolidate> <scratch dir>
set -u
exe=$1; dir=$2
# (no probe_every here: the presets set it)
tiny="--set n=200 --set phi_targets=[0.2] --set max_test_strain=0.004 --F0 0.025 --no-figures"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
json() {  # json <file> <python expression over d>
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}

# 1. --accuracy fast: console, summary.json and every table say so, with the bounds.
"$exe" $tiny --accuracy fast --out fast > out.log 2> err.log || { cat out.log err.log; fail "fast run: exit $?"; }
grep -q "^accuracy fast: rms difference from accurate z " out.log || fail "console: $(tail -3 out.log)"
grep -q "gelmech-consolidate: accuracy fast" err.log || fail "no accuracy in the run's header"
[ "$(json fast/summary.json 'd["accuracy"]["preset"]')" = fast ] || fail "summary.json preset"
[ "$(json fast/summary.json 'd["runs"][0]["accuracy"]["preset"]')" = fast ] || fail "summary.json run preset"
# The bound in the summary is the compiled one (a number, with the standard error of its shift).
json fast/summary.json 'd["accuracy"]["bounds"]["E"]["rms"] > 0 and d["accuracy"]["bounds"]["E"]["bias_se"] > 0' \
  | grep -q True || fail "summary.json E bound"
for t in properties stress_strain contact_numbers fits aggregate costs theory_curve; do
  head -1 "fast/$t.csv" | grep -q "^# accuracy fast: rms difference from accurate z " || fail "$t.csv: $(head -1 fast/$t.csv)"
done
# The run used the preset's knobs.
[ "$(json fast/summary.json 'd["runs"][0]["scene"]["hold_method"]')" = fire ] || fail "fast did not use FIRE holds"
[ "$(json fast/summary.json 'd["runs"][0]["scene"]["dt_fraction"]')" = 0.3 ] || fail "fast dt_fraction"

# 2. The default is balanced; a changed knob makes the run custom, naming the knob, with no bound.
"$exe" $tiny --set equilibrium_window=150 --out custom > out.log 2> err.log || fail "custom run: exit $?"
grep -q "^accuracy custom (no measured bound: differs from balanced in equilibrium_window)" out.log \
  || fail "custom console: $(tail -2 out.log)"
[ "$(json custom/summary.json 'd["accuracy"]["bounds"]')" = None ] || fail "custom has a bound"
head -1 custom/properties.csv | grep -q "^# accuracy custom" || fail "custom properties.csv"
"$exe" $tiny --print-scene > scene.json 2> err.log || fail "--print-scene"
[ "$(json scene.json 'd["hold_method"]')" = damped ] || fail "default is not balanced (damped holds)"

# 3. An unknown preset is a usage error naming the value.
"$exe" $tiny --accuracy slow --out bad > out.log 2> err.log
rc=$?
[ $rc -eq 2 ] || fail "--accuracy slow: exit $rc, expected 2"
grep -q "slow" err.log || fail "--accuracy slow: $(cat err.log)"
[ ! -e bad ] || fail "--accuracy slow made a folder"
echo "all accuracy checks passed"
