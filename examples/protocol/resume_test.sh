#!/bin/sh
# An interrupted and resumed study gives the same tables as an uninterrupted one (byte for byte).
# Usage: resume_test.sh <gelmech-consolidate> <scratch dir>
set -u
exe=$1; dir=$2
args="--set n=250 --set phi_targets=[0.2,0.26,0.32] --set max_test_strain=0.006 --set probe_every=3 --F0 0.025 --no-figures"
rm -rf "$dir" && mkdir -p "$dir" || exit 1
$exe $args --out "$dir/full" > "$dir/full.log" 2>&1 || { echo "uninterrupted run failed"; cat "$dir/full.log"; exit 1; }
$exe $args --out "$dir/split" --stop-after 1 > "$dir/split1.log" 2>&1
rc=$?
[ $rc -eq 3 ] || { echo "--stop-after 1 returned $rc, expected 3"; cat "$dir/split1.log"; exit 1; }
[ -f "$dir/split.work/F0_0.025_seed_1/checkpoint.bin" ] || { echo "no checkpoint after the interruption"; exit 1; }
[ ! -e "$dir/split" ] || { echo "an interrupted study must not write its results folder"; exit 1; }
$exe $args --out "$dir/split" --resume > "$dir/split2.log" 2>&1 || { echo "resumed run failed"; cat "$dir/split2.log"; exit 1; }
for f in properties.csv stress_strain.csv contact_numbers.csv fits.csv; do
  cmp "$dir/full/$f" "$dir/split/$f" || { echo "$f differs between the uninterrupted and the resumed study"; exit 1; }
done
echo "resumed study identical to the uninterrupted one"
