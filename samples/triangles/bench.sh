#!/usr/bin/env bash
# bench.sh: PGL against Mesa's llvmpipe on Crockett 1994's random-triangle scene (figure 7).
#
#   bench.sh [-b BUILD_DIR] [-s SIZE] [-n TRIANGLES] [-f FRAMES] [-r ROUNDS]
#            [-p "RANKS..."] [-o OUT_DIR] [-x "EXTRA PROGRAM OPTIONS"]
#   defaults: 1024, 100000 triangles, 5 timed frames per run, 3 rounds, ranks "1 2",
#             pictures in ./triangles-bench
#
# BUILD_DIR is the CMake build tree; without it the script looks for the programs next
# to itself (the build tree holds a copy of it in samples/triangles/). Each round runs
# the Mesa build once and the PGL build once per rank count, one after the other, so
# that drifts in machine load hit both sides alike; a run's figure is the median of its
# timed frames, and the table shows the median over rounds. Mesa keeps its default
# thread count (LP_NUM_THREADS is removed from the environment). The last round's
# pictures are kept, and the share of pixels identical between PGL's and Mesa's is
# reported as a sanity check, not a verdict.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
bin=""
size=1024 count=100000 frames=5 rounds=3 ranks="1 2" out="$PWD/triangles-bench" extra=""
while getopts "b:s:n:f:r:p:o:x:h" opt; do
  case $opt in
    b) bin="$OPTARG/samples/triangles" ;;
    s) size=$OPTARG ;;
    n) count=$OPTARG ;;
    f) frames=$OPTARG ;;
    r) rounds=$OPTARG ;;
    p) ranks=$OPTARG ;;
    o) out=$OPTARG ;;
    x) extra=$OPTARG ;;
    *) sed -n '2,9p' "$0"; exit 2 ;;
  esac
done
[ -n "$bin" ] || bin="$here"
for prog in triangles_pgl triangles_mesa pixel_share; do
  if [ ! -x "$bin/$prog" ]; then
    echo "bench.sh: no $bin/$prog; build first or pass -b BUILD_DIR" >&2
    exit 1
  fi
done
mkdir -p "$out"

# Open MPI refuses root unless told; these machines log in as root.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
mpirun="${MPIRUN:-mpirun}"
# EXTRA (-x) goes to both builds alike: "--texture" is the textured variant, "--leg 0.5
# --count 300" the fill-bound scene.
read -r -a extra_args <<<"$extra"
args=(--size "$size" --count "$count" --frames "$frames" "${extra_args[@]}")

# Runs one program, prints its median_ms, fails loudly if it printed none.
median_of() {
  local line
  line="$("$@" | grep 'median_ms=')" || { echo "bench.sh: run failed: $*" >&2; exit 1; }
  sed 's/.*median_ms=\([0-9.]*\).*/\1/' <<<"$line"
}

# Median of the numbers on stdin, one a line.
median() {
  sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2];
                                      else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

declare -A runs
for ((r = 1; r <= rounds; r++)); do
  ms=$(median_of env -u LP_NUM_THREADS "$bin/triangles_mesa" "${args[@]}" --out "$out/mesa.png")
  runs[mesa]+="$ms "
  echo "round $r/$rounds: Mesa ${ms} ms" >&2
  for p in $ranks; do
    ms=$(median_of "$mpirun" --oversubscribe -np "$p" "$bin/triangles_pgl" "${args[@]}" \
         --out "$out/pgl-p$p.png")
    runs[p$p]+="$ms "
    echo "round $r/$rounds: PGL p=$p ${ms} ms" >&2
  done
done

mesa_ms=$(tr ' ' '\n' <<<"${runs[mesa]}" | grep . | median)
echo
echo "| scene | resolution | PGL ranks | PGL ms | Mesa ms | ratio (Mesa/PGL) | identical pixels |"
echo "|---|---|---|---:|---:|---:|---:|"
for p in $ranks; do
  pgl_ms=$(tr ' ' '\n' <<<"${runs[p$p]}" | grep . | median)
  ratio=$(awk -v m="$mesa_ms" -v g="$pgl_ms" 'BEGIN { printf "%.2f", m / g }')
  same=$("$bin/pixel_share" "$out/pgl-p$p.png" "$out/mesa.png" |
         sed 's/identical=\([0-9.]*\).*/\1/')
  echo "| $count random triangles | ${size}x${size} | $p | $pgl_ms | $mesa_ms | $ratio | ${same}% |"
done
echo
echo "Mesa: LP_NUM_THREADS unset (llvmpipe default threads), $(nproc) cores;" \
     "$frames timed frames per run after one warm-up, median of $rounds rounds." \
     "Pictures in $out."
