#!/usr/bin/env bash
# bench.sh: the image stream's speed. The spin sample turns its scene continuously at
# 1280x1024 (Crockett 1994's demanding case: 30 frames per second) under mpirun and streams
# it over loopback to pgl-view; for each codec: frames per second delivered to the
# viewer, bytes per frame, frames dropped; then the codecs against zlib and LZ4 on one
# run's recorded frames (codec_bench).
#
#   bench.sh [-b BUILD_DIR] [-s "W H"] [-n FRAMES] [-p RANKS] [-S SCENE] [-w] [-o OUT_DIR]
#   defaults: "1280 1024", 120 frames delivered, 2 ranks, scene spin, headless viewer,
#   ./stream-bench
#   -S field: spin's field scene (every pixel changes every frame: the stream's worst case)
#   -w: the viewer opens its window (needs a display; under Xvfb when DISPLAY is unset)
# With PGL_STATS=1 in the job, each run also prints where a streamed frame end's time went
# (the slowest rank's render, exchange wait, fragment, assembly and stream: encode,
# gather, send; ms per frame end).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="" size="1280 1024" frames=120 ranks=2 window=0 out="$PWD/stream-bench" scene=spin
while getopts "b:s:n:p:S:wo:h" opt; do
  case $opt in
    b) build=$OPTARG ;;
    s) size=$OPTARG ;;
    n) frames=$OPTARG ;;
    p) ranks=$OPTARG ;;
    S) scene=$OPTARG ;;
    w) window=1 ;;
    o) out=$OPTARG ;;
    *) sed -n '2,16p' "$0"; exit 2 ;;
  esac
done
[ -n "$build" ] || build="$(cd "$here/../.." && pwd)"
spin=$build/samples/spin/spin view=$build/src/viewer/pgl-view bench=$build/samples/spin/codec_bench
for p in "$spin" "$view" "$bench"; do
  [ -x "$p" ] || { echo "bench.sh: no $p; build first or pass -b BUILD_DIR" >&2; exit 1; }
done
mkdir -p "$out"
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMPI_MCA_mpi_yield_when_idle=1
pids=()
trap 'for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done' EXIT
view_args=(--headless)
if [ "$window" = 1 ]; then
  view_args=()
  if [ -z "${DISPLAY:-}" ]; then
    Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp 3> "$out/display" 2>/dev/null &
    pids+=($!)
    for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
    export DISPLAY=":$(cat "$out/display")"
  fi
fi

# One run: the job renders until the viewer, after FRAMES frames, sends Q.
# Prints "fps bytes_per_frame dropped sent" and leaves the job's PGL_STATS summary in
# job-CODEC.err.
run() { # codec, extra viewer args...
  local codec=$1; shift
  PGL_STATS=1 PGL_LISTEN=127.0.0.1:0 PGL_STREAM_CODEC=$codec mpirun --oversubscribe -np "$ranks" \
    "$spin" --size $size --scene "$scene" --stats > "$out/job-$codec.out" 2> "$out/job-$codec.err" &
  local job=$!
  pids+=("$job")
  for _ in $(seq 600); do grep -q 'listening for viewers' "$out/job-$codec.err" && break; sleep 0.1; done
  local port
  port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' "$out/job-$codec.err" | head -1)
  "$view" "${view_args[@]}" --stats --frames "$frames" --key-after "$frames:81" "$@" \
    "127.0.0.1:$port" > "$out/view-$codec.out" 2> "$out/view-$codec.err"
  wait "$job"
  local fps bpf dropped sent
  fps=$(sed -n 's/.*fps=\([0-9.]*\).*/\1/p' "$out/view-$codec.out")
  bpf=$(sed -n 's/.*bytes_per_frame=\([0-9]*\).*/\1/p' "$out/view-$codec.out")
  dropped=$(sed -n 's/.*dropped \([0-9]*\),.*/\1/p' "$out/job-$codec.out")
  sent=$(sed -n 's/.*sent \([0-9]*\) (key.*/\1/p' "$out/job-$codec.out")
  echo "$fps $bpf $dropped $sent"
}

# The renderer alone, no viewer: the rate the stream is to keep up with.
start=$(date +%s.%N)
PGL_STATS=1 mpirun --oversubscribe -np "$ranks" "$spin" --size $size --scene "$scene" \
  --frames "$frames" > /dev/null 2> "$out/alone.err"
alone=$(awk -v s="$start" -v e="$(date +%s.%N)" -v n="$frames" 'BEGIN { printf "%.1f", n / (e - s) }')

echo "| codec | frames/s delivered | bytes/frame | ratio | frames dropped / sent |"
echo "|---|---:|---:|---:|---:|"
raw=$(awk -v s="$size" 'BEGIN { split(s, a, " "); print a[1] * a[2] * 4 }')
for codec in rle zlib lz4; do
  read -r fps bpf dropped sent < <(run "$codec")
  ratio=$(awk -v r="$raw" -v b="$bpf" 'BEGIN { printf "%.1f", r / b }')
  echo "| $codec | $fps | $bpf | $ratio | $dropped / $sent |"
done
echo
# Where the time went: per frame end, slowest rank (PGL_STATS run summaries).
stage() { # file: "render wait fragment assembly total"
  sed -n 's/.*render \([0-9.]*\)  exchange wait \([0-9.]*\)  fragment \([0-9.]*\)  assembly \([0-9.]*\)  total \([0-9.]*\);.*/\1 \2 \3 \4 \5/p' "$1" | tail -1
}
streamed() { # file: "stream encode gather send"
  sed -n 's/.*stream \([0-9.]*\)  encode \([0-9.]*\)  gather \([0-9.]*\)  send \([0-9.]*\);.*/\1 \2 \3 \4/p' "$1" | grep . | tail -1
}
echo "| ms per frame end | render | exchange wait | fragment | assembly | stream | encode | gather | send | total |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
read -r r w f a t < <(stage "$out/alone.err")
echo "| no stream | $r | $w | $f | $a | - | - | - | - | $t |"
for codec in rle zlib lz4; do
  read -r r w f a t < <(stage "$out/job-$codec.err")
  read -r st en ga se < <(streamed "$out/job-$codec.err")
  echo "| $codec | $r | $w | $f | $a | $st | $en | $ga | $se | $t |"
done
echo
echo "${size/ /x}, scene $scene, $ranks ranks, $(nproc) cores, loopback, $([ "$window" = 1 ] && echo "pgl-view window" || echo "headless pgl-view");" \
     "the renderer alone (no stream, startup included): $alone frames/s."
echo
# The codecs on one run's frames (recorded by a separate run, so that writing them does
# not slow the figures above).
run rle --record "$out/frames.rec" > /dev/null
"$bench" "$out/frames.rec" --markdown
rm -f "$out/frames.rec"
