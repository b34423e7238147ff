#!/usr/bin/env bash
# The plume streaming to pgl-view (CTest sample.plume_stream): a 2-rank job listens on a
# free loopback port, a headless pgl-view attaches, takes frames and presses Q after its
# 5th; the job must end there on both ranks (the event reached every rank at the same
# frame end), long before its step limit, write its final PNG all the same, and both
# sides must exit 0.
#
#   stream_test.sh MPIEXEC PLUME PGL_VIEW WORK_DIR
set -euo pipefail
mpiexec=$1 plume=$2 view=$3 dir=$4
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
fail() { echo "stream_test: $*" >&2; [ -n "${job:-}" ] && kill "$job" 2>/dev/null; exit 1; }

"$mpiexec" --oversubscribe -np 2 "$plume" --particles 3000 --size 160 128 --steps 100000 \
  --fill 4 --listen 127.0.0.1:0 --quiet --png final.png > job.out 2> job.err &
job=$!
for _ in $(seq 600); do
  grep -q 'listening for viewers' job.err && break
  kill -0 "$job" 2>/dev/null || fail "the job ended before listening: $(cat job.err)"
  sleep 0.1
done
port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' job.err | head -1)
[ -n "$port" ] || fail "the job never listened"
timeout 120 "$view" --headless --retry 20 --frames 100000 --key-after 5:81 --dump view.ppm \
  "127.0.0.1:$port" > view.out 2> view.err || fail "pgl-view failed: $(cat view.err)"
for _ in $(seq 1200); do
  kill -0 "$job" 2>/dev/null || break
  sleep 0.1
done
kill -0 "$job" 2>/dev/null && fail "the job did not end after Q"
wait "$job" || fail "the job exited with $?: $(cat job.err)"
job=
steps=$(sed -n 's/^plume_bench .* steps=\([0-9]*\) .*/\1/p' job.out)
[ -n "$steps" ] && [ "$steps" -lt 1000 ] || fail "the job ran ${steps:-?} steps: Q did not stop it"
[ -s view.ppm ] || fail "pgl-view showed no frame"
grep -q "plume: wrote final.png" job.out || fail "the job did not write its final PNG after Q"
[ "$(head -c 8 final.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
  fail "final.png is not a PNG"
echo "stream_test: Q after frame 5 ended the job at step $steps, with final.png"
