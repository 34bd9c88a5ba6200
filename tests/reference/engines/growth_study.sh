#!/usr/bin/env bash
# How gelmech's deviation from the engines grows beyond the 400 stored steps: reruns the cluster scenes for
# NSTEPS (default 6000) in LIGGGHTS and LAMMPS into a scratch folder and compares step by step.
#   tests/reference/engines/growth_study.sh [build dir] [nsteps]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../../build}
nsteps=${2:-6000}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
/usr/bin/python3 - "$here" "$out" "$nsteps" <<'PY'
import json, sys
here, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
for name in ["cluster", "cluster_F0"]:
    d = json.load(open(f"{here}/{name}.json"))
    d["nsteps"] = n
    d["output"]["frames"] = n + 1
    json.dump(d, open(f"{out}/{name}.json", "w"), indent=1)
PY
for s in cluster cluster_F0; do
  for e in $(/usr/bin/python3 -c "import json; print(' '.join(json.load(open('$out/$s.json'))['engines']))"); do
    /usr/bin/python3 "$here/make_reference.py" --scene "$out/$s.json" --engine "$e" --out "$out" | tail -1
  done
done
GELMECH_ENGINE_SCENES=$out GELMECH_ENGINE_DATA=$out "$build/tests/engines/test_engines" -tc="*cluster*" 2>&1 |
  grep MESSAGE | sed 's/.*MESSAGE: //'
