#!/usr/bin/env bash
# bench.sh: the lit figure-7 scene (lit_triangles.c), PGL against Mesa's llvmpipe.
#
#   bench.sh [-b BUILD_DIR] [-s SIZE] [-n TRIANGLES] [-f FRAMES] [-r ROUNDS] [-p "RANKS..."]
#   defaults: 1024, 100000 triangles, 5 timed frames, 3 rounds, ranks "1"
#
# Each round runs Mesa once, then PGL once per rank count, so that drifts in machine
# load hit both alike; the table shows the median over rounds of each run's median
# frame time, and Mesa's time divided by PGL's (above 1: PGL is faster).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="$here" size=1024 count=100000 frames=5 rounds=3 ranks="1"
while getopts "b:s:n:f:r:p:h" opt; do
  case $opt in
    b) bin="$OPTARG/samples/lit_triangles" ;;
    s) size=$OPTARG ;; n) count=$OPTARG ;; f) frames=$OPTARG ;;
    r) rounds=$OPTARG ;; p) ranks=$OPTARG ;;
    *) sed -n '2,5p' "$0"; exit 2 ;;
  esac
done
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
args=(--size "$size" --count "$count" --frames "$frames")
median_of() { "$@" | sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p' | head -1; }
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
declare -A runs
for ((r = 0; r < rounds; r++)); do
  runs[mesa]+="$(env -u LP_NUM_THREADS "$bin/lit_triangles_mesa" "${args[@]}" | sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p')"$'\n'
  for p in $ranks; do
    if [ "$p" = 1 ]; then
      runs[$p]+="$(median_of "$bin/lit_triangles_pgl" "${args[@]}")"$'\n'
    else
      runs[$p]+="$(median_of mpirun --oversubscribe -np "$p" "$bin/lit_triangles_pgl" "${args[@]}")"$'\n'
    fi
  done
done
mesa=$(printf '%s' "${runs[mesa]}" | grep . | median)
printf 'lit figure-7 scene, %sx%s, %s triangles: Mesa llvmpipe %s ms/frame\n' "$size" "$size" "$count" "$mesa"
for p in $ranks; do
  t=$(printf '%s' "${runs[$p]}" | grep . | median)
  awk -v p="$p" -v t="$t" -v m="$mesa" 'BEGIN { printf "  PGL %d rank(s): %s ms/frame, Mesa/PGL = %.2f\n", p, t, m / t }'
done
