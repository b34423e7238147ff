#!/usr/bin/env bash
# bench.sh: the plume (Crockett 1994, section 5.1 DSMC demo) drawn by PGL against the same
# source drawn by Mesa's llvmpipe, and Crockett 1994's table 1 for each run.
#
#   bench.sh [-b BUILD_DIR] [-n PARTICLES] [-W WIDTH] [-H HEIGHT] [-s STEPS] [-f FILL]
#            [-r ROUNDS] [-p "RANKS..."] [-o OUT_DIR]
#   defaults: 176712 particles, 800x640, 100 steps (Crockett 1994's run) of which the first
#             40 fill the box, 3 rounds, PGL ranks "1 2", files in ./plume-bench
#
# BUILD_DIR is the CMake build tree; without it the programs are looked for next to this
# script (the build tree holds a copy of it in samples/plume/). Each round runs plume_mesa
# once (one MPI rank, Mesa's OSMesa) and plume once per rank count, one after the other,
# so that drifts in machine load hit both sides alike. A run's figures are medians over
# its steps with the full population (the steady state); the tables show the median over
# rounds. The jet enters rank 0's slab: the ranks share the particles evenly only once
# the plume fills the box, hence the 100 steps. "ms" is the graphics of a step:
# modelling (the GL calls) plus rendering (the frame end until the image is in rank 0's
# buffer), the slowest rank's. PGL's runs write
# every frame as a PNG (that is their display time); Mesa's write the final PNG only.
# Mesa keeps its default thread count (LP_NUM_THREADS is removed from the environment)
# and is not bound to one core (mpirun --bind-to none).
#
# Prints on stdout two Markdown tables: PGL ms against Mesa ms, then table 1 (median ms
# per step of simulation, modelling, rendering, display, whole step; and the last round's
# cumulative seconds). Progress goes to stderr; every run's plume_bench line is kept in
# OUT_DIR/runs.txt. With 1 among the ranks, the share of identical pixels between PGL's
# and Mesa's final pictures follows the first table (same seed: the same particles).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
bin=""
particles=176712 width=800 height=640 steps=100 fill=40 rounds=3 ranks="1 2"
out="$PWD/plume-bench"
while getopts "b:n:W:H:s:f:r:p:o:h" opt; do
  case $opt in
    b) bin="$OPTARG/samples/plume" ;;
    n) particles=$OPTARG ;;
    W) width=$OPTARG ;;
    H) height=$OPTARG ;;
    s) steps=$OPTARG ;;
    f) fill=$OPTARG ;;
    r) rounds=$OPTARG ;;
    p) ranks=$OPTARG ;;
    o) out=$OPTARG ;;
    *) sed -n '2,10p' "$0"; exit 2 ;;
  esac
done
[ -n "$bin" ] || bin="$here"
for prog in plume plume_mesa; do
  if [ ! -x "$bin/$prog" ]; then
    echo "bench.sh: no $bin/$prog; build first or pass -b BUILD_DIR" >&2
    exit 1
  fi
done
mkdir -p "$out"
: > "$out/runs.txt"

# Open MPI refuses root unless told; these machines log in as root.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMPI_MCA_mpi_yield_when_idle=1
mpirun="${MPIRUN:-mpirun}"
args=(--particles "$particles" --size "$width" "$height" --steps "$steps" --fill "$fill"
      --quiet)

# Runs one program; keeps and prints its plume_bench line, fails loudly without one.
run() {
  local line
  line="$("$@" | grep '^plume_bench ')" || { echo "bench.sh: run failed: $*" >&2; exit 1; }
  echo "$line" >>"$out/runs.txt"
  echo "$line"
}

# The value of key=... in a plume_bench line.
field() {
  sed -n "s/.* $2=\([0-9.]*\).*/\1/p" <<<" $1"
}

# Median of the numbers on stdin, one a line.
median() {
  sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2];
                                      else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

keys="graphics_ms sim_ms model_ms render_ms display_ms step_ms"
declare -A vals last
for ((r = 1; r <= rounds; r++)); do
  line=$(run env -u LP_NUM_THREADS "$mpirun" --bind-to none -np 1 "$bin/plume_mesa" "${args[@]}" \
         --png "$out/mesa.png")
  for k in $keys; do vals[mesa.$k]+="$(field "$line" "$k") "; done
  last[mesa]="$line"
  echo "round $r/$rounds: Mesa $(field "$line" graphics_ms) ms" >&2
  for p in $ranks; do
    rm -rf "$out/pgl-p$p"
    mkdir -p "$out/pgl-p$p"
    line=$(run "$mpirun" --oversubscribe -np "$p" "$bin/plume" "${args[@]}" \
           --frames "$out/pgl-p$p/plume%04d.png" --png "$out/pgl-p$p.png")
    for k in $keys; do vals[p$p.$k]+="$(field "$line" "$k") "; done
    last[p$p]="$line"
    echo "round $r/$rounds: PGL p=$p $(field "$line" graphics_ms) ms" >&2
  done
done

med() { tr ' ' '\n' <<<"${vals[$1]}" | grep . | median; }

mesa_ms=$(med mesa.graphics_ms)
echo
echo "| scene | resolution | PGL ranks | PGL ms | Mesa ms | ratio (Mesa/PGL) |"
echo "|---|---|---|---:|---:|---:|"
for p in $ranks; do
  pgl_ms=$(med "p$p.graphics_ms")
  ratio=$(awk -v m="$mesa_ms" -v g="$pgl_ms" 'BEGIN { printf "%.2f", m / g }')
  echo "| plume, $particles particles | ${width}x${height} | $p | $pgl_ms | $mesa_ms | $ratio |"
done
# Same seed, one rank: both builds simulate the same particles, so the pictures match.
share="$bin/../triangles/pixel_share"
if [ -x "$share" ] && [ -f "$out/pgl-p1.png" ]; then
  echo
  echo "Final pictures, PGL at 1 rank against Mesa: $("$share" "$out/pgl-p1.png" "$out/mesa.png")"
fi
echo
echo "Table 1 per step (median ms at the full population; total s: the last round's run of" \
     "$steps steps, filling included)"
echo
echo "| run | simulation | modelling | rendering | display | step | total s |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for cfg in mesa $(for p in $ranks; do echo "p$p"; done); do
  if [ "$cfg" = mesa ]; then name="Mesa, 1 rank"; else name="PGL, ${cfg#p} rank(s)"; fi
  echo "| $name | $(med "$cfg.sim_ms") | $(med "$cfg.model_ms") | $(med "$cfg.render_ms")" \
       "| $(med "$cfg.display_ms") | $(med "$cfg.step_ms") | $(field "${last[$cfg]}" total_s) |"
done
echo
echo "Mesa: LP_NUM_THREADS unset (llvmpipe default threads), $(nproc) cores; PGL writes" \
     "every frame as PNG (display), Mesa only the last; $steps steps per run, the first" \
     "$fill filling the box; median of $rounds rounds. Files in $out."
