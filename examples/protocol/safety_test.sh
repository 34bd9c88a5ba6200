#!/bin/sh
# gelmech-consolidate against careless and hostile input: it never replaces a folder it did not make, passes paths to
# the figure script without a shell, labels runs exactly, refuses conflicting or coerced values, cleans the staging
# folders of dead processes, and reports each outcome in its exit code (0 done, 1 bad input, 2 bad command line,
# 4 results written but the figure script failed).
# Usage: safety_test.sh <gelmech-consolidate> <scratch dir>
set -u
exe=$1; dir=$2
base="--set n=200 --set phi_targets=[0.2] --set max_test_strain=0.004 --set probe_every=2"
tiny="$base --F0 0.025"
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc <code> <what> <command...>
  want=$1; what=$2; shift 2
  "$@" > "$dir/out.log" 2> "$dir/err.log"
  rc=$?
  [ $rc -eq "$want" ] || { cat "$dir/out.log" "$dir/err.log"; fail "$what: exit $rc, expected $want"; }
}
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
cat > fakeplot.py <<'PY'
import os, sys
with open(os.environ["ARGV_LOG"], "w") as f:
    f.write("\n".join(sys.argv[1:]) + "\n")
sys.exit(int(os.environ.get("PLOT_RC", "0")))
PY

# 1. A folder gelmech did not make is refused before any simulation, and keeps its files.
mkdir -p thesis && echo data > thesis/thesis.tex
expect_rc 1 "--out at a user's folder" "$exe" $tiny --no-figures --out thesis
grep -q "is an existing folder that gelmech did not make" err.log || fail "no clear message: $(cat err.log)"
[ "$(cat thesis/thesis.tex)" = data ] || fail "thesis.tex was touched"
[ ! -e thesis.work ] || fail "a work folder was made before --out was checked"
echo text > afile
expect_rc 1 "--out at a file" "$exe" $tiny --no-figures --out afile
grep -q "exists and is not a folder" err.log || fail "file: $(cat err.log)"
ln -s thesis alink
expect_rc 1 "--out at a symbolic link" "$exe" $tiny --no-figures --out alink
grep -q "is a symbolic link" err.log || fail "symlink: $(cat err.log)"
expect_rc 1 "--out ." "$exe" $tiny --no-figures --out .
mkdir -p w.work && echo mine > w.work/notes.txt
expect_rc 1 "a work folder gelmech did not make" "$exe" $tiny --no-figures --out w
grep -q "work folder" err.log || fail "work folder: $(cat err.log)"
[ -f w.work/notes.txt ] || fail "w.work/notes.txt was removed"

# 2. --resume with nothing to resume is an error, not a silent fresh start.
expect_rc 1 "--resume without a work folder" "$exe" $tiny --no-figures --resume --out nothing
grep -q "holds nothing to resume" err.log || fail "resume: $(cat err.log)"

# 3. Paths reach the figure script as they are (no shell): quotes and $(...) are characters of a name.
weird="a'\$(touch PWNED)'b"
ARGV_LOG="$dir/argv.log" expect_rc 0 "a run into a folder named $weird" "$exe" $tiny --plot-script fakeplot.py --out "$weird"
[ ! -e PWNED ] && [ ! -e "$dir/PWNED" ] || fail "the folder name was run as a command"
case "$(head -n 1 argv.log)" in
  "$weird.partial-"*) ;;
  *) fail "the figure script got '$(cat argv.log)'" ;;
esac
[ -f "$weird/.gelmech-owned" ] && [ -f "$weird/properties.csv" ] || fail "no marked results folder"
grep -q '"figures": "written"' "$weird/summary.json" || fail "summary.json does not say the figures were written"

# 4. A folder gelmech made is replaced; a failing figure script is exit 4 with the tables still written.
ARGV_LOG="$dir/argv.log" PLOT_RC=3 expect_rc 4 "a failing figure script" "$exe" $tiny --plot-script fakeplot.py \
  --out "$weird"
grep -q "the plot script exited with status 3" "$weird/summary.json" || fail "summary.json: figure failure not said"
expect_rc 4 "a missing figure script" "$exe" $tiny --plot-script "$dir/missing.py" --out "$weird"
# A results folder of gelmech 0.1 (no marker) is recognised by its entries ...
mkdir -p legacy/snapshots && echo '{"gelmech_version": "0.1.0"}' > legacy/summary.json && echo x > legacy/properties.csv
expect_rc 0 "replacing an unmarked gelmech results folder" "$exe" $tiny --no-figures --out legacy
[ -f legacy/.gelmech-owned ] || fail "legacy folder not replaced"
# ... but not once it holds anything else.
mkdir -p legacy2 && echo '{"gelmech_version": "0.1.0"}' > legacy2/summary.json && echo mine > legacy2/notes.txt
expect_rc 1 "an unmarked results folder with a user's file" "$exe" $tiny --no-figures --out legacy2
[ -f legacy2/notes.txt ] || fail "legacy2/notes.txt was removed"

# 5. Staging folders of dead processes are removed; those of live ones are not.
sh -c 'exit 0' & dead=$!; wait $dead
mkdir -p "res.partial-$dead" "res.old-$dead" "res.partial-$$" "res.partial-12x"
expect_rc 0 "a run beside stale staging folders" "$exe" $tiny --no-figures --out res
[ ! -e "res.partial-$dead" ] && [ ! -e "res.old-$dead" ] || fail "stale staging folders of pid $dead kept"
[ -d "res.partial-$$" ] && [ -d "res.partial-12x" ] || fail "a live process's (or a foreign) folder was removed"
grep -q "removed .*res.partial-$dead" err.log || fail "the removal was not reported"

# 6. Labels are exact: two attractions that %g prints alike get two folders.
expect_rc 3 "two close attractions" "$exe" $base --set "phi_targets=[0.2,0.22]" --F0 0.025,0.0250000001 --stop-after 1 --no-figures --out close
[ -d close.work/F0_0.025_seed_1 ] && [ -d close.work/F0_0.0250000001_seed_1 ] || fail "labels: $(ls close.work)"
expect_rc 1 "an attraction named twice" "$exe" $base --F0 0.025,0.025 --out twice
grep -q "names 0.025 twice" err.log || fail "duplicate F0: $(cat err.log)"

# 7. One source of truth for F0; numbers are not coerced; command-line values are not wrapped.
expect_rc 1 "--set F0 against --F0" "$exe" --set F0=0.01 --F0 0.005 --print-scene
grep -q "conflicts with F0 = 0.01" err.log || fail "F0 conflict: $(cat err.log)"
expect_rc 0 "--set F0 alone" "$exe" --set F0=0.01 --print-scene
grep -q '"F0": 0.01,' out.log || fail "--set F0=0.01 was replaced: $(grep F0 out.log)"
echo '{"F0": 0.02}' > f0.json
expect_rc 0 "a scene file's F0" "$exe" --scene f0.json --F0 0.02 --print-scene
grep -q '"F0": 0.02,' out.log || fail "the scene file's F0 was replaced"
expect_rc 1 "a non-integral n" "$exe" --set n=100.7 --print-scene
grep -q "n = 100.7 must be an integer" err.log || fail "n=100.7: $(cat err.log)"
expect_rc 2 "a negative --stop-after" "$exe" --stop-after -1 --print-scene
grep -q "must be an integer >= 0, got -1" err.log || fail "--stop-after -1: $(cat err.log)"
expect_rc 2 "an unknown option" "$exe" --no-such-option
expect_rc 2 "--stop-after 1.5" "$exe" --stop-after 1.5 --print-scene

# 8. Unreasonable derived counts and sizes are refused before the run, naming the inputs they follow from.
expect_rc 1 "V0 = 1e-12" "$exe" --set V0=1e-12 --F0 0.005 --no-figures --out slow
grep -q "steps exceed max_run_steps = 1e+10: they follow from the wall speed V0 = 1e-12 D/t" err.log ||
  fail "V0=1e-12: $(cat err.log)"
expect_rc 1 "dt_fraction = 1e-300" "$exe" --set dt_fraction=1e-300 --F0 0.005 --no-figures --out slow
grep -q "dt_fraction = 1e-300" err.log || fail "dt_fraction: $(cat err.log)"
[ ! -e slow ] || fail "a refused run wrote its results folder"
expect_rc 1 "n = 1e9" "$exe" --set n=1000000000 --F0 0.005 --no-figures --out huge
grep -q "n = 1000000000 needs about .* GiB" err.log || fail "n=1e9: $(cat err.log)"
expect_rc 0 "--version" "$exe" --version
grep -q "^gelmech-consolidate [0-9]*\.[0-9]*\.[0-9]*" out.log || fail "--version: $(cat out.log)"
expect_rc 0 "--help" "$exe" --help
grep -q "Exit codes:" out.log || fail "--help does not list the exit codes"
echo "all safety checks passed"
