#!/usr/bin/env bash
# The preparation study of docs/reproduction.md: the seed's stated parameters against variations of the
# preparation (Brownian strength, how long it acts, rolling convention, compression rate), each a full
# gelmech-consolidate run at F0 = 0.005 on the default scene. Usage:
#   scripts/preparation_study.sh <gelmech-consolidate> <output dir> [jobs] [extra --set ...]
# Each variant writes <output dir>/<variant>/ (results folder); scripts/preparation_table.py tabulates them.
# VARIANTS="name1 name2" runs only the variants named; F0=0.025 runs the other attraction (default 0.005).
# The last three variants change how the stress-strain test runs (or the friction), not the preparation: they are
# the experiments on where unloading branches reach zero stress (scripts/unloading_table.py).
set -euo pipefail
exe=$1; out=$2; jobs=${3:-1}; shift $(( $# >= 3 ? 3 : $# ))
mkdir -p "$out"
targets='phi_targets=[0.145,0.19,0.24,0.29,0.34]'
variants=(
  "stated|"
  "brownian_strong_slow|V_over_V0=3 gilabert_margin=30"
  "brownian_strong|V_over_V0=3"
  "brownian_off|brownian=false"
  "rolling_reff|rolling=reff"
  "rolling_none|rolling=none"
  "compression_fast|gilabert_margin=3"
  "compression_slow|gilabert_margin=30"
  "flocculate_2e4|flocculate_time=20000 flocculate_every=1000"
  "flocculate_1e5|flocculate_time=100000 flocculate_every=5000"
  "sliding_free|mu=0"
  "holds_tight|equilibrium_rtol=1e-5 max_hold_steps=60000"
  "test_drag_strong|test_damp=1"
)
source "$(dirname "$0")/study_variants.sh"
select_variants
run_variant() {
  local name=${1%%|*} sets=${1#*|} args=()
  for s in $sets; do args+=(--set "$s"); done
  "$exe" --F0 "${F0:-0.005}" --jobs 1 --no-figures --keep-work --set "$targets" "${args[@]}" "${@:2}" --out "$out/$name" \
    > "$out/$name.log" 2> "$out/$name.err" && echo "done: $name" || echo "FAILED: $name (see $out/$name.err)"
}
export exe out targets F0
run_variants "$jobs" "$@"
