#!/bin/sh
# The installed programs work from an unrelated prefix: `cmake --install <build> --prefix P` puts them into P/bin and
# the figure script into P/share/gelmech; gelmech-consolidate finds that script relative to itself (not in the
# source tree) and draws the figures with it; every installed program answers --version.
# Usage: installed_test.sh <cmake> <build dir> <scratch dir> <bindir> <datadir>
set -u
cmake=$1; build=$2; dir=$3; bindir=$4; datadir=$5
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$cmake" --install "$build" --prefix "$dir/prefix" --component programs > "$dir/install.log" 2>&1 \
  || { cat "$dir/install.log"; fail "cmake --install --component programs"; }
P="$dir/prefix"
for prog in gelmech-consolidate gelmech-theory gelmech-collision gelmech-brownian-gel gelmech-test-knobs; do
  [ -x "$P/$bindir/$prog" ] || fail "$prog is not installed in $P/$bindir"
  "$P/$bindir/$prog" --version | grep -q "^$prog [0-9]" || fail "$prog --version"
done
[ -f "$P/$datadir/gelmech/plot_results.py" ] || fail "the figure script is not installed"
# --help shows the default figure script: the installed one.
"$P/$bindir/gelmech-consolidate" --help > "$dir/help.txt" 2>&1
grep -q "$datadir/gelmech/plot_results.py" "$dir/help.txt" || fail "default --plot-script: $(grep plot "$dir/help.txt")"
# A tiny study with figures, drawn by the installed script (summary.json names the script that ran).
cd "$dir" || exit 1
"$P/$bindir/gelmech-consolidate" --set n=200 --set "phi_targets=[0.2]" --set max_test_strain=0.004 --set probe_every=2 \
  --F0 0.025 --out res > run.log 2>&1 || { tail -5 run.log; fail "installed gelmech-consolidate: exit $?"; }
ls res/figures/*.png > /dev/null 2>&1 || fail "no figures from the installed script: $(grep -i figure run.log)"
used=$(python3 -c "import json; print(json.load(open('res/summary.json'))['plot_script'])")
[ "$(realpath "$used")" = "$(realpath "$P/$datadir/gelmech/plot_results.py")" ] || fail "the figures came from $used"
echo "installed programs work"
