#!/usr/bin/env bash
# run.sh: every PGL benchmark against Mesa's llvmpipe, from the same sources, in one run;
# writes a Markdown report and PNG plots.
#
#   run.sh [-b BUILD_DIR] [-o OUT_DIR] [-r ROUNDS] [-q]
#   defaults: the build tree this copy sits in, OUT_DIR = BUILD_DIR/samples/bench/report,
#             3 rounds; -q is a quick pass at tiny sizes (a smoke run, figures meaningless)
#
# Sections of the report (issues 4, 6 and 7):
#   1. rate against message length, 1, 2 and 4 ranks, figure-7 scene (paper figure 6)
#   2. the localized scene (paper figure 5), interleaved rows against strips, 2 and 4 ranks
#   3. speed-up 1 -> 2 ranks and PGL against llvmpipe (default threads), figure-7 scene
#   4. where the time goes: stage times per rank (PGL's own clocks, pglGetFrameStats)
#   5. peak memory per rank (getrusage) beside PGL's accounting, up to 1,000,000 triangles
#   6. every scene against Mesa at 1, 2 and 4 ranks: scene, resolution, ranks, PGL ms,
#      Mesa ms, ratio (figure 7, localized, fill-bound, lit, arrays, display list, gears,
#      the OBJ viewer)
#   7. the plume at Crockett 1994's 176,712 particles, 800x640, and its table 1
#      (samples/plume/bench.sh)
#
# Noise: these machines are shared. Each round runs every configuration once, in an
# order reversed from one round to the next, so that a drift in load hits all of them
# alike; a run's figure is the median of its timed frames, a table's the median over
# rounds, and the spread over rounds (min..max) is printed beside it. The load average
# at the start and end is in the report: read the figures against it.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
build=""
out=""
rounds=3
quick=0
while getopts "b:o:r:qh" opt; do
  case $opt in
    b) build=$OPTARG ;;
    o) out=$OPTARG ;;
    r) rounds=$OPTARG ;;
    q) quick=1 ;;
    *) sed -n '2,8p' "$0"; exit 2 ;;
  esac
done
# The build tree holds a copy of this script in samples/bench/.
[ -n "$build" ] || build="$(cd "$here/../.." && pwd)"
tri="$build/samples/triangles"
loc="$build/samples/localized"
gears="$build/samples/gears"
viewer="$build/samples/viewer"
for prog in "$tri/triangles_pgl" "$tri/triangles_mesa" "$tri/pixel_share" \
            "$loc/localized_pgl" "$loc/localized_mesa" \
            "$build/samples/lit_triangles/lit_triangles_pgl" \
            "$build/samples/lit_triangles/lit_triangles_mesa" \
            "$gears/gears_pgl" "$gears/gears_mesa" "$viewer/viewer" "$viewer/viewer_mesa" \
            "$build/samples/plume/plume" "$build/samples/plume/plume_mesa"; do
  if [ ! -x "$prog" ]; then
    echo "run.sh: no $prog; build first or pass -b BUILD_DIR" >&2
    exit 1
  fi
done
[ -n "$out" ] || out="$build/samples/bench/report"
mkdir -p "$out/raw" "$out/pictures"
report="$out/report.md"

# Open MPI refuses root unless told; these machines log in as root.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
mpirun="${MPIRUN:-mpirun}"
# The environment must not choose for us: each configuration sets what it varies.
unset PGL_MESSAGE_SPANS PGL_ROWS PGL_EXCHANGE_BYTES PGL_BATCH PGL_STATS PGL_STREAMS \
      PGL_TRANSPORT PGL_ROUTING LP_NUM_THREADS

if ((quick)); then
  size=128 count=2000 frames=2 big_count=20000 lengths="1 16 max" sizes="128" fill_count=20
  gear_frames=2 viewer_obj="$viewer/wing_small.obj" viewer_size="160 128"
  loc_args=(--size 128 --layers 2 --grid 16)
else
  size=1024 count=100000 frames=5 big_count=1000000 lengths="1 4 16 64 256 1024 4096 max"
  fill_count=400 gear_frames=30 viewer_obj="$viewer/wing.obj" viewer_size="800 640"
  sizes="512 1024 2048"
  loc_args=(--size 1024)
fi

# ---------------------------------------------------------------------------------------
# Running one configuration.
#
# run LABEL NP PROG ARGS... runs PROG (under mpirun with NP ranks when NP > 0, alone when
# NP is 0: the Mesa build), keeps its whole stdout as raw/LABEL.rROUND, and appends its
# median frame time to times[LABEL]. Environment for PGL goes in front as VAR=value words
# in the array cfg_env (set by the caller, reset after each call).
declare -A times
cfg_env=()
round=0
run() {
  local label=$1 np=$2
  shift 2
  local raw="$out/raw/$label.r$round" cmd=()
  if ((np > 0)); then
    cmd=(env "${cfg_env[@]}" "$mpirun" --oversubscribe -np "$np" "$@" --report)
  else
    cmd=(env -u LP_NUM_THREADS "$@" --report)
  fi
  if ! "${cmd[@]}" >"$raw" 2>"$raw.err"; then
    echo "run.sh: failed: ${cmd[*]} (see $raw.err)" >&2
    exit 1
  fi
  local ms
  ms=$(sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p' "$raw" | head -1)
  [ -n "$ms" ] || { echo "run.sh: no median_ms from ${cmd[*]}" >&2; exit 1; }
  times[$label]+="$ms "
  cfg_env=()
  printf '  %-34s %10s ms\n' "$label" "$ms" >&2
}

# Median, min and max of the numbers in $1 (space separated).
stat3() {
  tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '
    { v[NR] = $1 }
    END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
          printf "%.1f %.1f %.1f\n", m, v[1], v[NR] }'
}
med() { stat3 "${times[$1]}" | cut -d' ' -f1; }
spread() { stat3 "${times[$1]}" | awk '{ printf "%.0f..%.0f", $2, $3 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

# A field of the rank_report lines of LABEL: the largest over the ranks of each round,
# then the median over rounds (a frame takes as long as its slowest rank).
field_max() {
  local label=$1 key=$2 vals="" f v
  for f in "$out/raw/$label".r[0-9]*; do
    [[ $f == *.err ]] && continue
    v=$(grep '^rank_report' "$f" | sed -n "s/.* $key=\([0-9.]*\).*/\1/p" |
        sort -g | tail -1)
    vals+="$v "
  done
  stat3 "$vals" | cut -d' ' -f1
}
# The same for the smallest over the ranks (shows imbalance next to field_max).
field_min() {
  local label=$1 key=$2 vals="" f v
  for f in "$out/raw/$label".r[0-9]*; do
    [[ $f == *.err ]] && continue
    v=$(grep '^rank_report' "$f" | sed -n "s/.* $key=\([0-9.]*\).*/\1/p" | sort -g | head -1)
    vals+="$v "
  done
  stat3 "$vals" | cut -d' ' -f1
}
# A field of one rank in the last round's run of LABEL.
field_rank() {
  grep "^rank_report.* rank=$3 " "$out/raw/$1.r$rounds" | sed -n "s/.* $2=\([0-9.]*\).*/\1/p"
}

# Runs the configurations named in the array configs once each, in the given order on
# odd rounds and reversed on even ones. Each entry is "LABEL NP ENV... -- PROG ARGS...".
run_round() {
  local -a order=("${configs[@]}")
  if ((round % 2 == 0)); then
    local -a rev=()
    for ((i = ${#order[@]} - 1; i >= 0; i--)); do rev+=("${order[i]}"); done
    order=("${rev[@]}")
  fi
  local entry
  for entry in "${order[@]}"; do
    local -a words
    read -r -a words <<<"$entry"
    local label=${words[0]} np=${words[1]} i=2
    cfg_env=()
    while [ "${words[i]}" != "--" ]; do cfg_env+=("${words[i]}"); i=$((i + 1)); done
    run "$label" "$np" "${words[@]:i+1}"
  done
}

run_rounds() {
  for ((round = 1; round <= rounds; round++)); do
    echo "round $round/$rounds" >&2
    run_round
  done
}

load() { cut -d' ' -f1-3 /proc/loadavg; }
cpu_model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
load_start=$(load)
started=$(date -u '+%Y-%m-%d %H:%M UTC')
# The source tree, from the build tree's cache (this script runs from the build tree).
src_dir=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null)
commit=$(git -C "${src_dir:-$here}" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "${src_dir:-$here}" status --porcelain -- src include samples 2>/dev/null)" ]; then
  commit+=" (with uncommitted changes)"
fi

targs=(--count "$count" --frames "$frames")

# ---------------------------------------------------------------------------------------
echo "1. rate against message length" >&2
configs=("mesa_fig7 0 -- $tri/triangles_mesa --size $size ${targs[*]}"
         "fig7_p1 1 -- $tri/triangles_pgl --size $size ${targs[*]}")
for len in $lengths; do
  # "max": ask for more than the cap allows; the exchange clamps to its useful maximum
  # (cap / (4 p) bytes of spans per message) and reports the length it used.
  spans=$len
  [ "$len" = max ] && spans=16777216
  for p in 2 4; do
    configs+=("len${len}_p$p $p PGL_MESSAGE_SPANS=$spans -- $tri/triangles_pgl --size $size ${targs[*]}"
              "len${len}_p${p}_msg $p PGL_TRANSPORT=messages PGL_MESSAGE_SPANS=$spans -- $tri/triangles_pgl --size $size ${targs[*]}")
  done
done
run_rounds

tri_per_s() { awk -v n="$count" -v ms="$1" 'BEGIN { printf "%.0f", n / (ms / 1e3) }'; }
mesa_ms=$(med mesa_fig7)
p1_ms=$(med fig7_p1)
sweep_dat="$out/rate_vs_length.dat"
{
  echo "# spans_per_message p=2_tri_per_s p=4_tri_per_s then over messages p=2 p=4 (actual lengths differ only at max)"
} >"$sweep_dat"
sweep_md="| message length (spans) | p=2 tri/s | p=2 vs Mesa | p=4 tri/s | p=4 vs Mesa | p=2 ms (spread) | p=4 ms (spread) | over messages: p=2 tri/s | p=4 tri/s |
|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for len in $lengths; do
  l2=$(field_max "len${len}_p2" message_spans)
  l4=$(field_max "len${len}_p4" message_spans)
  m2=$(med "len${len}_p2")
  m4=$(med "len${len}_p4")
  shown=$len
  [ "$len" = max ] && shown="max (p=2: ${l2%.*}, p=4: ${l4%.*})"
  sweep_md+="
| $shown | $(tri_per_s "$m2") | $(ratio "$mesa_ms" "$m2") | $(tri_per_s "$m4") | $(ratio "$mesa_ms" "$m4") | $m2 ($(spread "len${len}_p2")) | $m4 ($(spread "len${len}_p4")) | $(tri_per_s "$(med "len${len}_p2_msg")") | $(tri_per_s "$(med "len${len}_p4_msg")") |"
  echo "${l2%.*} $(tri_per_s "$m2") ${l4%.*} $(tri_per_s "$m4") $(tri_per_s "$(med "len${len}_p2_msg")") $(tri_per_s "$(med "len${len}_p4_msg")")" >>"$sweep_dat"
done

# ---------------------------------------------------------------------------------------
echo "2. localized scene: interleaved rows against strips" >&2
configs=("loc_mesa 0 -- $loc/localized_mesa ${loc_args[*]} --frames $frames"
         "loc_p1 1 -- $loc/localized_pgl ${loc_args[*]} --frames $frames")
for p in 2 4; do
  configs+=("loc_p${p}_interleaved $p PGL_ROWS=interleaved -- $loc/localized_pgl ${loc_args[*]} --frames $frames"
            "loc_p${p}_strips $p PGL_ROWS=strips -- $loc/localized_pgl ${loc_args[*]} --frames $frames")
done
run_rounds
# One picture of each, for the pixel check against Mesa.
"$loc/localized_mesa" "${loc_args[@]}" --frames 1 --out "$out/pictures/localized_mesa.png" >/dev/null
for rows in interleaved strips; do
  PGL_ROWS=$rows "$mpirun" --oversubscribe -np 2 "$loc/localized_pgl" "${loc_args[@]}" \
    --frames 1 --out "$out/pictures/localized_p2_$rows.png" >/dev/null
done

loc_mesa=$(med loc_mesa)
loc_md="| configuration | PGL ms (spread) | Mesa ms | Mesa/PGL | fragment ms, busiest rank | fragment ms, idlest rank | local spans, busiest / idlest |
|---|---:|---:|---:|---:|---:|---:|
| 1 rank | $(med loc_p1) ($(spread loc_p1)) | $loc_mesa | $(ratio "$loc_mesa" "$(med loc_p1)") | | | |"
for p in 2 4; do
  for rows in interleaved strips; do
    l="loc_p${p}_$rows"
    loc_md+="
| $p ranks, $rows | $(med "$l") ($(spread "$l")) | $loc_mesa | $(ratio "$loc_mesa" "$(med "$l")") | $(field_max "$l" fragment_ms) | $(field_min "$l" fragment_ms) | $(field_max "$l" spans_local | cut -d. -f1) / $(field_min "$l" spans_local | cut -d. -f1) |"
  done
done
loc_tris=$(sed -n 's/.*triangles=\([0-9]*\).*/\1/p' "$out/raw/loc_mesa.r1" | head -1)
loc_same=$("$tri/pixel_share" "$out/pictures/localized_p2_interleaved.png" \
           "$out/pictures/localized_mesa.png" | sed 's/identical=\([0-9.]*\).*/\1/')

# ---------------------------------------------------------------------------------------
echo "3. speed-up and PGL against llvmpipe" >&2
configs=()
for s in $sizes; do
  configs+=("su_mesa_$s 0 -- $tri/triangles_mesa --size $s ${targs[*]}"
            "su_p1_$s 1 -- $tri/triangles_pgl --size $s ${targs[*]}"
            "su_p2_$s 2 -- $tri/triangles_pgl --size $s ${targs[*]}"
            "su_p4_$s 4 -- $tri/triangles_pgl --size $s ${targs[*]}")
done
# At the main size also Crockett 1994's SPMD setting (partitioned streams: each rank draws its
# own contiguous share, --split) and the exchange over MPI messages.
for p in 1 2 4; do
  configs+=("su_split_p${p}_$size $p -- $tri/triangles_pgl --split --size $size ${targs[*]}")
done
for p in 2 4; do
  configs+=("su_msg_p${p}_$size $p PGL_TRANSPORT=messages -- $tri/triangles_pgl --size $size ${targs[*]}")
done
run_rounds
"$tri/triangles_mesa" --size "$size" --count "$count" --frames 1 \
  --out "$out/pictures/fig7_mesa.png" >/dev/null
"$mpirun" --oversubscribe -np 2 "$tri/triangles_pgl" --size "$size" --count "$count" \
  --frames 1 --out "$out/pictures/fig7_p2.png" >/dev/null
fig7_same=$("$tri/pixel_share" "$out/pictures/fig7_p2.png" "$out/pictures/fig7_mesa.png" |
            sed 's/identical=\([0-9.]*\).*/\1/')

su_md="| scene | resolution | ranks | PGL ms (spread) | Mesa ms (spread) | Mesa/PGL | speed-up over 1 rank |
|---|---|---:|---:|---:|---:|---:|"
su_dat="$out/speedup.dat"
echo "# ranks speedup_over_p1 (one block per resolution)" >"$su_dat"
for s in $sizes; do
  m=$(med "su_mesa_$s")
  one=$(med "su_p1_$s")
  for p in 1 2 4; do
    g=$(med "su_p${p}_$s")
    su_md+="
| $count random triangles (fig. 7) | ${s}x$s | $p | $g ($(spread "su_p${p}_$s")) | $m ($(spread "su_mesa_$s")) | $(ratio "$m" "$g") | $(ratio "$one" "$g") |"
    echo "$p $(ratio "$one" "$g")" >>"$su_dat"
  done
  printf '\n\n' >>"$su_dat"
done
m=$(med "su_mesa_$size")
one=$(med "su_p1_$size")
one_split=$(med "su_split_p1_$size")
for p in 1 2 4; do
  g=$(med "su_split_p${p}_$size")
  su_md+="
| $count random triangles, partitioned (--split) | ${size}x$size | $p | $g ($(spread "su_split_p${p}_$size")) | $m | $(ratio "$m" "$g") | $(ratio "$one_split" "$g") |"
done
for p in 2 4; do
  g=$(med "su_msg_p${p}_$size")
  su_md+="
| $count random triangles, over MPI messages | ${size}x$size | $p | $g ($(spread "su_msg_p${p}_$size")) | $m | $(ratio "$m" "$g") | $(ratio "$one" "$g") |"
done

# ---------------------------------------------------------------------------------------
# 4. where the time goes, from the runs of section 3 at the main size.
stage_md="| ranks | record | render (geometry + raster + sends) | exchange wait | fragment | assembly | total (PGL's clock) | frame (app's clock) |
|---:|---:|---:|---:|---:|---:|---:|---:|"
stage_dat="$out/stages.dat"
echo "# ranks record render wait fragment assembly (ms, slowest rank)" >"$stage_dat"
for p in 1 2 4; do
  l="su_p${p}_$size"
  r=$(field_max "$l" record_ms) re=$(field_max "$l" render_ms) w=$(field_max "$l" wait_ms)
  fr=$(field_max "$l" fragment_ms) a=$(field_max "$l" assembly_ms) t=$(field_max "$l" total_ms)
  stage_md+="
| $p | $r | $re | $w | $fr | $a | $t | $(med "$l") |"
  echo "$p $r $re $w $fr $a" >>"$stage_dat"
done

# ---------------------------------------------------------------------------------------
echo "5. memory" >&2
configs=()
for n in "$count" "$big_count"; do
  for p in 1 2 4; do
    configs+=("mem_${n}_p$p $p -- $tri/triangles_pgl --size $size --count $n --frames 2")
  done
  configs+=("mem_${n}_mesa 0 -- $tri/triangles_mesa --size $size --count $n --frames 2")
done
# A quarter of the default cap on the big scene: the exchange shrinks its buffers to fit
# and the frame still completes (messages get shorter, memory does not grow).
configs+=("mem_${big_count}_p2_cap2M 2 PGL_EXCHANGE_BYTES=2097152 -- $tri/triangles_pgl --size $size --count $big_count --frames 2")
saved_rounds=$rounds
rounds=1 # memory does not depend on the load
run_rounds
rounds=$saved_rounds

mem_md="| triangles | ranks | rank | maxrss MiB | framebuffer share MiB | exchange cap MiB | recorded stream MiB | spans sent per frame | message length | frame ms |
|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
mib() { awk -v b="$1" 'BEGIN { printf "%.1f", b / 1048576 }'; }
for l in "mem_${count}_p1" "mem_${count}_p2" "mem_${count}_p4" \
         "mem_${big_count}_p1" "mem_${big_count}_p2" "mem_${big_count}_p4" \
         "mem_${big_count}_p2_cap2M"; do
  f="$out/raw/$l.r1"
  n=$(sed -n 's/.*triangles=\([0-9]*\).*/\1/p' "$f" | head -1)
  ms=$(sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p' "$f" | head -1)
  while read -r line; do
    get() { sed -n "s/.* $1=\([0-9.]*\).*/\1/p" <<<"$line"; }
    mem_md+="
| $n | $(get ranks) | $(get rank) | $(awk -v k="$(get maxrss_kb)" 'BEGIN { printf "%.1f", k / 1024 }') | $(mib "$(get framebuffer_bytes)") | $(mib "$(get exchange_bytes)") | $(mib "$(get stream_bytes)") | $(get spans_sent) | $(get message_spans) | $ms |"
  done < <(grep '^rank_report' "$f" | sort -t= -k3 -n)
done
# The exchange's share of the peak: rank 0's maxrss at p ranks minus at 1 rank (which has
# no exchange), for the small and the big scene. If the exchange grew with the scene the
# difference would grow with it; the framebuffer share shrinks by the same amount in both.
rss0() { grep '^rank_report.* rank=0 ' "$out/raw/$1.r1" | sed -n 's/.* maxrss_kb=\([0-9]*\).*/\1/p'; }
delta_md="| ranks | maxrss minus 1 rank, $count triangles (MiB) | the same, $big_count triangles (MiB) |
|---|---:|---:|"
for p in 2 4; do
  delta_md+="
| $p | $(awk -v a="$(rss0 "mem_${count}_p$p")" -v b="$(rss0 "mem_${count}_p1")" 'BEGIN { printf "%+.1f", (a - b) / 1024 }') | $(awk -v a="$(rss0 "mem_${big_count}_p$p")" -v b="$(rss0 "mem_${big_count}_p1")" 'BEGIN { printf "%+.1f", (a - b) / 1024 }') |"
done
delta_md+="
| 2, cap 2 MiB | | $(awk -v a="$(rss0 "mem_${big_count}_p2_cap2M")" -v b="$(rss0 "mem_${big_count}_p1")" 'BEGIN { printf "%+.1f", (a - b) / 1024 }') |"
mesa_rss() { sed -n 's/.*maxrss_kb=\([0-9]*\).*/\1/p' "$out/raw/mem_$1_mesa.r1" | head -1 |
             awk '{ printf "%.1f", $1 / 1024 }'; }

# ---------------------------------------------------------------------------------------
echo "6. every scene against Mesa" >&2
# Each scene: "NAME|RESOLUTION|PGL program and arguments|Mesa program and arguments", run
# at 1, 2 and 4 ranks against the Mesa build of the same source. The figure-7 scene and
# the localized one are in sections 1 to 3; they come back here from those runs.
lit="$build/samples/lit_triangles"
scenes=("fill-bound: $fill_count large triangles (legs half the cube)|${size}x$size|$tri/triangles_pgl --size $size --count $fill_count --leg 0.5 --frames $frames|$tri/triangles_mesa --size $size --count $fill_count --leg 0.5 --frames $frames"
        "lit: $count triangles, 2 lights, two-sided|${size}x$size|$lit/lit_triangles_pgl --size $size --count $count --frames $frames|$lit/lit_triangles_mesa --size $size --count $count --frames $frames"
        "fig. 7 by glDrawArrays|${size}x$size|$tri/triangles_pgl --size $size ${targs[*]} --mode arrays|$tri/triangles_mesa --size $size ${targs[*]} --mode arrays"
        "fig. 7 from a display list|${size}x$size|$tri/triangles_pgl --size $size ${targs[*]} --mode list|$tri/triangles_mesa --size $size ${targs[*]} --mode list"
        "gears: three lit gears from display lists|${size}x$size|$gears/gears_pgl --size $size --frames $gear_frames|$gears/gears_mesa --size $size --frames $gear_frames"
        "viewer: wing-and-body OBJ mesh (@TRIANGLES@ triangles), partitioned|${viewer_size/ /x}|$viewer/viewer --obj $viewer_obj --size $viewer_size --frames $frames|$viewer/viewer_mesa --obj $viewer_obj --size $viewer_size --frames $frames")
configs=()
for ((k = 0; k < ${#scenes[@]}; k++)); do
  IFS='|' read -r _ _ pgl_cmd mesa_cmd <<<"${scenes[k]}"
  configs+=("sc${k}_mesa 0 -- $mesa_cmd")
  for p in 1 2 4; do
    configs+=("sc${k}_p$p $p -- $pgl_cmd")
  done
done
run_rounds

all_md="| scene | resolution | ranks | PGL ms (spread) | Mesa ms (spread) | Mesa/PGL |
|---|---|---:|---:|---:|---:|"
# The figure-7 and localized rows come from the runs of sections 2 and 3.
for s in $sizes; do
  for p in 1 2 4; do
    all_md+="
| fig. 7: $count random triangles | ${s}x$s | $p | $(med "su_p${p}_$s") ($(spread "su_p${p}_$s")) | $(med "su_mesa_$s") ($(spread "su_mesa_$s")) | $(ratio "$(med "su_mesa_$s")" "$(med "su_p${p}_$s")") |"
  done
done
for l in loc_p1 loc_p2_interleaved loc_p4_interleaved; do
  p=${l#loc_p}
  p=${p%%_*}
  all_md+="
| localized (fig. 5), interleaved rows | ${loc_args[1]}x${loc_args[1]} | $p | $(med "$l") ($(spread "$l")) | $loc_mesa ($(spread loc_mesa)) | $(ratio "$loc_mesa" "$(med "$l")") |"
done
for ((k = 0; k < ${#scenes[@]}; k++)); do
  IFS='|' read -r name res _ _ <<<"${scenes[k]}"
  # Scenes that count their own triangles say so in the name (the viewer's mesh).
  tris=$(sed -n 's/.* triangles=\([0-9]*\).*/\1/p' "$out/raw/sc${k}_mesa.r1" | head -1)
  name=${name/@TRIANGLES@/$tris}
  m=$(med "sc${k}_mesa")
  for p in 1 2 4; do
    all_md+="
| $name | $res | $p | $(med "sc${k}_p$p") ($(spread "sc${k}_p$p")) | $m ($(spread "sc${k}_mesa")) | $(ratio "$m" "$(med "sc${k}_p$p")") |"
  done
done

# ---------------------------------------------------------------------------------------
echo "7. the plume (paper section 5.1, table 1)" >&2
# samples/plume/bench.sh alternates Mesa and PGL runs itself and prints two Markdown
# tables (PGL ms against Mesa ms; table 1); they go into the report as they are.
if ((quick)); then
  plume_args=(-n 2000 -W 160 -H 128 -s 4 -f 2 -r 1 -p "1 2")
else
  plume_args=(-r "$rounds" -p "1 2 4")
fi
plume_md=$(bash "$build/samples/plume/bench.sh" -b "$build" -o "$out/plume" "${plume_args[@]}")

# ---------------------------------------------------------------------------------------
# Plots (gnuplot, when installed; scripts/install-deps.sh installs gnuplot-nox).
plots=""
if command -v gnuplot >/dev/null; then
  gnuplot <<EOF
set terminal pngcairo size 900,560 font "sans,11"
set output "$out/rate_vs_length.png"
set title "Figure-7 scene ($count triangles, ${size}x$size): rate against message length"
set logscale x 2
set xlabel "spans per message"
set ylabel "triangles per second"
set key bottom right
set grid
mesa = $(tri_per_s "$mesa_ms")
one = $(tri_per_s "$p1_ms")
plot "$sweep_dat" using 1:2 with linespoints lw 2 title "PGL, 2 ranks, shared memory", \
     "$sweep_dat" using 3:4 with linespoints lw 2 title "PGL, 4 ranks, shared memory", \
     "$sweep_dat" using 1:5 with linespoints lw 2 dt 4 title "PGL, 2 ranks, MPI messages", \
     "$sweep_dat" using 3:6 with linespoints lw 2 dt 4 title "PGL, 4 ranks, MPI messages", \
     one with lines dt 2 lw 2 title "PGL, 1 rank (no exchange)", \
     mesa with lines dt 3 lw 2 title "Mesa llvmpipe, default threads"
set output "$out/speedup.png"
set title "Figure-7 scene: speed-up of PGL over its own 1-rank time"
unset logscale x
set xlabel "ranks"
set ylabel "speed-up"
set xtics 1
set key top left
sizes = "$sizes"
plot for [i=1:words(sizes)] "$su_dat" index (i - 1) using 1:2 with linespoints lw 2 \
       title word(sizes, i)."x".word(sizes, i), \
     x with lines dt 2 title "linear"
set output "$out/stages.png"
set title "Figure-7 scene at ${size}x$size: time per stage (slowest rank, ms)"
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border -1
set boxwidth 0.6
set xlabel "ranks"
set ylabel "ms per frame"
set key top left
plot "$stage_dat" using 2:xtic(1) title "record", "" using 3 title "render", \
     "" using 4 title "exchange wait", "" using 5 title "fragment", "" using 6 title "assembly"
EOF
  plots="![rate against message length](rate_vs_length.png)

![speed-up](speedup.png)

![stages](stages.png)"
else
  plots="(gnuplot not installed: no plots; the data are in rate_vs_length.dat, speedup.dat, stages.dat)"
fi

load_end=$(load)
cat >"$report" <<EOF
# PGL benchmarks against Mesa llvmpipe

Machine: $(nproc) cores, $cpu_model. Load average (1, 5, 15 min) at the start
$load_start, at the end $load_end. Started $started, commit $commit.
Mesa: llvmpipe with its default thread count (LP_NUM_THREADS unset). PGL ranks run
oversubscribed under \`$mpirun\`. Every figure is the median over $rounds rounds of a run's
median frame time ($frames timed frames after one warm-up); "spread" is the smallest and
largest run over the rounds. Configurations alternate within each round (order reversed
every other round). Mesa/PGL above 1 means PGL is faster.

Reproduce: \`bash samples/bench/run.sh -b <build dir>\` (this report: \`$report\`).

## 1. Rate against message length (paper figure 6), figure-7 scene

$count random triangles, ${size}x$size. PGL 1 rank (no exchange): $p1_ms ms,
$(tri_per_s "$p1_ms") triangles/s. Mesa: $mesa_ms ms, $(tri_per_s "$mesa_ms") triangles/s.
"max" asks for more than the exchange cap allows; the exchange uses its useful maximum
(cap / (4 p) bytes of spans per message, default cap 8 MiB). All ranks are on this one
machine, so the exchange runs over shared memory, where a message is a publication of
spans into the owner's queue; the last two columns are the same runs over MPI messages
(PGL_TRANSPORT=messages), the setting of Crockett 1994's figure 6.

$sweep_md

## 2. Localized scene (paper figure 5): interleaved rows against strips

$loc_tris triangles, almost all in the bottom-left 1/16 of a ${loc_args[*]#--size } window.
Fragment ms: time applying spans on the busiest and idlest rank. PGL 2 ranks
(interleaved) against Mesa: $loc_same% of pixels identical.

$loc_md

## 3. Speed-up and PGL against llvmpipe, figure-7 scene

Targets (issue 4): 1 -> 2 ranks at 1024x1024 at least 1.8x; 2 ranks at least 2x faster
than llvmpipe. PGL 2 ranks against Mesa at ${size}x$size: $fig7_same% of pixels identical.
The first rows are an unchanged serial program (replicated streams: every rank makes
every GL call, so its recording does not shrink with the rank count); "partitioned" is
Crockett 1994's SPMD setting, where each rank draws only its own share of the triangles (the
same picture); "over MPI messages" is the first setting with PGL_TRANSPORT=messages.

$su_md

## 4. Where the time goes (figure-7 scene, ${size}x$size, slowest rank, ms per frame)

PGL's own clocks (pglGetFrameStats; PGL_STATS=1 prints the same). record: the
application's GL calls, from the previous frame end to glFinish (every rank makes every
call of the replicated stream, storing the vertices of its own batches). render: geometry, rasterization and handing spans to the
exchange. exchange wait: blocked on credits, buffers or the ordered merge. fragment:
applying spans. assembly: gathering the image to every rank.

$stage_md

## 5. Peak memory per rank (figure-7 scene, ${size}x$size)

maxrss is the process's peak resident set (getrusage), which includes the application's
own scene ($((count * 45 / 1048576)) MiB for $count triangles, $((big_count * 45 / 1048576)) MiB for
$big_count), its full-size colour buffer, MPI's own buffers and the gathered image. The
other columns are PGL's accounting (pglGetFrameStats): the framebuffer share is
W x ceil(H/p) x 8 bytes (colour + depth), the exchange cap is fixed, and the recorded
stream is the replicated stream (every rank holds all of it). Mesa's maxrss for the same
program: $(mesa_rss "$count") MiB ($count triangles), $(mesa_rss "$big_count") MiB ($big_count).

$mem_md

Whether the exchange grows with the scene: rank 0's peak at p ranks minus its peak at one
rank (which has no exchange), for both scene sizes. The spans sent per frame grow with the
scene (table above); a fixed exchange keeps this difference the same for both, and a
smaller cap (PGL_EXCHANGE_BYTES) lowers it.

$delta_md

## 6. Every scene against Mesa

Mesa/PGL above 1: PGL is faster. The fill-bound scene is the figure-7 generator with legs
25 times longer: a few hundred triangles of tens of thousands of pixels each, overlapping
many times, so that nearly all the time goes to applying fragments, where llvmpipe's
vectorized, JIT-compiled shading is strongest.

$all_md

## 7. The plume (paper section 5.1) and its table 1

Partitioned streams: each rank simulates and draws the particles of its own slab of the
box as points, every step; Mesa draws them all on one rank. Details and options:
samples/plume/README.md (\`samples/plume/bench.sh\`, which this section runs).

$plume_md

## Plots

$plots
EOF
echo "report: $report" >&2
