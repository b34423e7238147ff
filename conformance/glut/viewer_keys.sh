#!/bin/bash
# Keys typed into pgl-view drive a GLUT program on every rank. Under Xvfb: the keys
# program (keys.c, PGL's build) runs on RANKS ranks listening for viewers, with no
# script (the loop runs on rank 0's broadcast clock); a windowed pgl-view attaches, and
# xdotool types into it: two Left arrows, an Up arrow, resizes the viewer's window to
# 300x200 (the program reshapes), drags with the left button, then 'p', which makes
# every rank save its frame and end. Every rank's picture must be the same bytes, must equal the
# picture of the same keys given as a PGL_GLUT_EVENTS script, and must differ from the
# picture with no keys at all (so the keys did change it).
#
#   viewer_keys.sh OUT_DIR KEYS_EXE PGL_VIEW RANKS
set -euo pipefail
out=$1 exe=$2 view=$3 ranks=$4
mkdir -p "$out"
cd "$out"
rm -f ./*.png ./*.png.rank* ./*.out ./*.err display.txt
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in ./*.out ./*.err; do echo "== $f"; tail -10 "$f"; done >&2; exit 1; }
wait_for() {
  local deadline=$((SECONDS + $2))
  until eval "$1"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}

Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp -noreset 3> display.txt 2> xvfb.err &
pids+=($!)
wait_for "[ -s display.txt ]" 20 || fail "Xvfb did not start"
export DISPLAY=":$(cat display.txt)"
wait_for "xdotool getdisplaygeometry > /dev/null 2>&1" 20 || fail "Xvfb does not answer"

GLUT_TEST_DUMP="$out/live.png" PGL_LISTEN=127.0.0.1:0 \
  mpirun --oversubscribe -np "$ranks" "$exe" > job.out 2> job.err &
job=$!
pids+=("$job")
wait_for "grep -q 'listening for viewers' job.err" 60 || fail "the program never listened"
port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' job.err | head -1)
env LSAN_OPTIONS=fast_unwind_on_malloc=1 \
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0:fast_unwind_on_malloc=1" \
    "$view" "127.0.0.1:$port" > view.out 2> view.err &
pids+=($!)
wait_for "xdotool search --name 'pgl-view 127.0.0.1:$port frame' > /dev/null 2>&1" 60 ||
  fail "no pgl-view window"
wid=$(xdotool search --name "pgl-view 127.0.0.1:$port frame" | head -1)
sleep 0.5
xdotool key --window "$wid" Left
sleep 0.2
xdotool key --window "$wid" Left
sleep 0.2
xdotool key --window "$wid" Up
sleep 0.3
# The viewer's window resized by hand: the program reshapes to it, and the viewer
# takes the new frames' size.
xdotool windowsize "$wid" 300 200
wait_for "xdotool search --name 'pgl-view 127.0.0.1:$port frame [0-9]+ [0-9.]+ fps 300x200' > /dev/null 2>&1" 30 ||
  fail "the program's frames did not take the viewer's new size: $(xdotool getwindowname "$wid")"
# A left-button drag in the viewer turns the object as the same drag scripted does
# (GLUT's coordinates from the top left, as the viewer's window has them).
xdotool mousemove --window "$wid" 100 80 mousedown 1
sleep 0.3
xdotool mousemove --window "$wid" 130 100
sleep 0.3
xdotool mouseup 1
sleep 0.3
# A middle-button press puts a marker where it was: the viewer's coordinates must
# arrive as the window's.
xdotool mousemove --window "$wid" 40 30 click 2
sleep 0.3
xdotool key --window "$wid" p
wait_for "! kill -0 $job 2> /dev/null" 60 || fail "the program did not end on 'p'"
wait "$job" || fail "the program failed"
[ -s live.png ] || fail "no picture saved"
k=1
while [ $k -lt "$ranks" ]; do
  cmp -s live.png "live.png.rank$k" || fail "rank $k's picture differs from rank 0's"
  k=$((k + 1))
done

GLUT_TEST_DUMP="$out/scripted.png" PGL_GLUT_EVENTS="0 special left; 0 special left; 0 special up; 0 reshape 300 200; 0 mouse left down 100 80; 0 motion 130 100; 0 mouse left up 130 100; 0 mouse middle down 40 30; 0 mouse middle up 40 30; 0 key p" \
  mpirun --oversubscribe -np 1 "$exe" > scripted.out 2>&1 || fail "the scripted run failed"
GLUT_TEST_DUMP="$out/untouched.png" PGL_GLUT_EVENTS="0 key p" \
  mpirun --oversubscribe -np 1 "$exe" > untouched.out 2>&1 || fail "the run without keys failed"
cmp -s live.png scripted.png || fail "the viewer's keys did not give the scripted keys' picture"
if cmp -s live.png untouched.png; then fail "the keys changed nothing"; fi
echo "PASS: keys typed into pgl-view turned the picture on all $ranks ranks alike"
