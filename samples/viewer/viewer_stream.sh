#!/usr/bin/env bash
# sample.viewer_stream: the viewer turned, zoomed and ended from pgl-view, over loopback,
# with real processes. Bounded: every wait has a deadline.
#
#   viewer_stream.sh VIEWER PGL_VIEW MESH.obj WORK_DIR
#
# The job runs on 2 ranks (partitioned streams) until the viewer says Q. Headless
# pgl-view connections, one after another, each send one key (--key-after) or just
# take frames:
#   space   pauses the turning: two later connections then dump the same frame
#   =       zooms in: a later frame differs from the still one
#   Q       ends the job, which must exit 0, say it quit from the viewer, and write
#           its last frame
set -euo pipefail
viewer=$1 view=$2 mesh=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
job_pid=""
cleanup() { [ -z "$job_pid" ] || kill -9 "$job_pid" 2>/dev/null || true; }
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in *.out *.err; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done >&2
  exit 1
}
wait_for() { # $1 a command, $2 seconds
  local deadline=$((SECONDS + $2))
  until eval "$1"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}
# One headless connection: $1 a name, then pgl-view's options. 60 s at most.
connect() {
  local name=$1
  shift
  timeout 60 "$view" --headless --retry 10 "$@" "127.0.0.1:$port" > "$name.out" 2> "$name.err" ||
    fail "pgl-view ($name) exited with $?"
}

mpirun --oversubscribe -np 2 "$viewer" --obj "$mesh" --size 200 160 --listen 127.0.0.1:0 \
  --out last.png > job.out 2> job.err &
job_pid=$!
wait_for "grep -q 'listening for viewers' job.err" 60 || fail "the job never listened"
port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' job.err | head -1)
[ -n "$port" ] || fail "no port in the job's output"

connect pause --key-after 1:32 --frames 6
connect still1 --frames 3 --dump still1.ppm
connect still2 --frames 3 --dump still2.ppm
cmp -s still1.ppm still2.ppm || fail "frames still differ after space paused the turning"
connect zoom --key-after 1:61 --frames 12 --dump zoomed.ppm
cmp -s still1.ppm zoomed.ppm && fail "the picture did not change after = (zoom in)"
connect quit --key-after 1:81 --frames 100000

deadline=$((SECONDS + 60))
while kill -0 "$job_pid" 2>/dev/null; do
  ((SECONDS < deadline)) || fail "the job did not end after Q"
  sleep 0.1
done
rc=0
wait "$job_pid" || rc=$?
job_pid=""
[ "$rc" = 0 ] || fail "the job exited with $rc"
grep -q "quit=viewer" job.out || fail "the job does not say it quit from the viewer"
[ -s last.png ] || fail "the job wrote no last frame"
echo "viewer_stream: paused, zoomed and quit from pgl-view; 1 passed, 0 failed"
