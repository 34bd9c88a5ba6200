# Shared by the study scripts (preparation_study.sh, front_study.sh); source it. A study is an array `variants` of
# entries "name|key=value key=value ..." and a function run_variant "<entry>" [extra args] that runs one of them.

# Keeps only the entries that VARIANTS (space-separated names) names, all of them when VARIANTS is empty; exits 2
# when it names none.
select_variants() {
  [ -n "${VARIANTS:-}" ] || return 0
  local chosen=() v w
  for v in "${variants[@]}"; do
    for w in $VARIANTS; do [ "${v%%|*}" = "$w" ] && chosen+=("$v"); done
  done
  [ ${#chosen[@]} -gt 0 ] || { echo "VARIANTS=$VARIANTS names no variant" >&2; exit 2; }
  variants=("${chosen[@]}")
}

# run_variants JOBS [ARGS...]: run_variant on every entry, JOBS at a time, each with ARGS after the entry. The
# variables run_variant reads must be exported by the caller.
run_variants() {
  local jobs=$1
  shift
  export -f run_variant
  printf '%s\n' "${variants[@]}" | xargs -P "$jobs" -I{} bash -c 'run_variant "$@"' _ {} "$@"
}
