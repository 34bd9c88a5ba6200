#!/usr/bin/env bash
# The consolidation-front experiment of docs/reproduction.md ("What makes the front"): the seed's scale
# (--preset paper, N = 20000, F0 = 0.005, seed 1) compressed to its first target phi = 0.145 only, with the wall
# speed V0 and the Brownian strength kT = (V_over_V0 V0)^2 set apart, and a short test (three increments, no
# probes: the point is the phi profile along z after the compression, profiles.csv). Usage:
#   scripts/front_study.sh <gelmech-consolidate> <output dir> [jobs]
# V0 = 0.0141854... is what gilabert_margin = 10 gives with 0.145 as the largest target (2.35x the paper preset's
# 0.00605 with all five targets); VARIANTS="a b" runs only those named. About 2-30 min per variant on one core.
set -euo pipefail
exe=$1; out=$2; jobs=${3:-1}
mkdir -p "$out"
variants=(
  "fast_hot|V0=0.014185449994119944 V_over_V0=0.6"
  "fast_cold|V0=0.014185449994119944 V_over_V0=0.06"
  "fast_noiseless|V0=0.014185449994119944 brownian=false"
  "slow_cold|V0=0.0014185449994119944 V_over_V0=0.6"
  "slow_hot|V0=0.0014185449994119944 V_over_V0=6"
  "flocculated_slowest_stated_kT|V0=0.000604967720337468 V_over_V0=6 flocculate_time=100000 flocculate_every=5000"
)
source "$(dirname "$0")/study_variants.sh"
select_variants
run_variant() {
  local name=${1%%|*} sets=${1#*|} args=()
  for s in $sets; do args+=(--set "$s"); done
  "$exe" --preset paper --accuracy balanced --F0 0.005 --seeds 1 --jobs 1 --no-figures --set threads=1 \
    --set 'phi_targets=[0.145]' --set max_test_strain=0.003 --set probe_every=0 --set max_hold_steps=4000 \
    --set snapshot=0 "${args[@]}" --out "$out/$name" > "$out/$name.log" 2> "$out/$name.err" \
    && echo "done: $name" || echo "FAILED: $name (see $out/$name.err)"
}
export exe out
run_variants "$jobs"
