#!/usr/bin/env bash
# End-to-end tests of the image stream with real processes over loopback: an MPI job
# (samples/spin) streams to pgl-view. Bounded: every wait has a deadline, and the job is
# bounded by its frame count.
#
#   stream_e2e.sh MODE BIN_DIR WORK_DIR [RANKS] [CODEC]
#     roundtrip  the job on RANKS ranks in CODEC streams to a headless viewer; the last
#                frame the viewer decoded equals the job's own, byte for byte.
#     resize     the job changes its frame size mid-stream (a new OSMesaMakeCurrent): the
#                viewer takes the new size, and its last frame equals the job's.
#     field      the same with spin's field scene, where every pixel of every frame
#                changes, and every frame the viewer shows must equal the job's frame
#                of that number (hashes): each difference frame is coded against the
#                rows the ranks keep of the last one sent.
#     window     under Xvfb: a screenshot of pgl-view's window equals the rendered frame
#                (and has the stream's size: the window resized); a key pressed in the
#                window reaches every rank at the same frame, and so does a mouse drag,
#                in image pixels; killing the viewer leaves
#                the job running; a second viewer attaches and quits the job with Q.
#     hostile    hostile viewers (garbage_client) are each closed, while the job goes
#                on and a real viewer still gets frames; hostile jobs (garbage_server)
#                make pgl-view say so and exit 1, headless and in a window.
#     silent     four connections that connect and never greet (every viewer slot) do
#                not keep a real viewer out: it gets its frames and exits 0; with four
#                real viewers attached a fifth is refused and exits non-zero, saying why.
#     slow       a viewer that stops reading for 4 s: the job keeps rendering, another
#                viewer keeps getting frames meanwhile, the missed frames are counted
#                (PGL_STATS=1's stream lines), and the stalled viewer then gets whole
#                frames again.
#     listen     PGL_LISTEN's forms: PORT (loopback), HOST:PORT by name and by number,
#                [::1]:PORT where the machine has IPv6 loopback; each serves a viewer.
#                Refused forms: the job says so once and renders on without a stream;
#                pglListen (spin --listen) returns -1.
#     stats      PGL_STATS=1 prints the stream's share of each frame end and its counts,
#                and a run summary that agrees with pglGetStreamStats (spin --stats).
set -euo pipefail
mode=$1 bin=$2 work=$3 ranks=${4:-2} codec=${5:-rle}
spin=$bin/samples/spin/spin view=$bin/src/viewer/pgl-view tools=$bin/conformance/stream
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in *.out *.err; do echo "== $f"; tail -20 "$f"; done >&2; exit 1; }

# Waits up to $2 seconds for the command $1 to succeed.
wait_for() {
  local deadline=$((SECONDS + $2))
  until eval "$1"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}

# Starts the job: $1 extra arguments; sets job_pid and port.
start_job() {
  PGL_LISTEN=127.0.0.1:0 PGL_STREAM_CODEC=$codec \
    mpirun --oversubscribe -np "$ranks" "$spin" $1 > job.out 2> job.err &
  job_pid=$!
  pids+=("$job_pid")
  wait_for "grep -q 'listening for viewers' job.err" 60 || fail "the job never listened"
  port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' job.err | head -1)
}

finish_job() {
  local rc=0
  wait "$job_pid" || rc=$?
  [ "$rc" = 0 ] || fail "the job exited with $rc"
}

# A windowed pgl-view loads the system's GL driver, whose own allocations a sanitized
# build would report as leaks at exit, and whose unwinder deadlocks against the slow
# unwinding CI asks for on malloc (fast_unwind_on_malloc=0: malloc inside
# _Unwind_Find_FDE re-enters it). Both stay as CI sets them for everything else.
gui=(env "LSAN_OPTIONS=fast_unwind_on_malloc=1"
     "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0:fast_unwind_on_malloc=1")

start_x() {
  # -noreset: by default the server resets whenever its last client leaves (the display
  # probe below, the killed viewer), and a client that connects meanwhile can be refused.
  Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp -noreset 3> display.txt 2> xvfb.err &
  pids+=($!)
  wait_for "[ -s display.txt ]" 20 || fail "Xvfb did not start"
  export DISPLAY=":$(cat display.txt)"
  # The display number comes before the server takes clients on a loaded machine; a
  # viewer started too early finds no display (seen once in CI).
  if command -v xdotool > /dev/null; then
    wait_for "xdotool getdisplaygeometry > /dev/null 2>&1" 20 || fail "Xvfb does not answer"
  fi
}

# Starts windowed viewer $1 on the job's port; sets viewer_pid.
start_viewer() {
  "${gui[@]}" "$view" -v "127.0.0.1:$port" > "view$1.out" 2> "view$1.err" &
  viewer_pid=$!
  pids+=("$viewer_pid")
}

# Waits until viewer $1 (pid $2) has printed $3 frame lines; a viewer that exits first
# fails at once, with its own words in view$1.err, rather than at the deadline. The X
# server refusing the viewer's connection (seen twice in CI, never reproduced) is the
# machine's fault, not the stream's: that alone is retried, once, and said; the job
# then counts one more connection (extra_connections).
extra_connections=0
wait_viewer_frames() {
  local deadline=$((SECONDS + 150)) pid=$2 retried=0
  until [ -f "view$1.out" ] && [ "$(wc -l < "view$1.out")" -ge "$3" ]; do
    if ! kill -0 "$pid" 2>/dev/null; then
      if [ "$retried" = 0 ] && grep -q "no display" "view$1.err"; then
        echo "note: the X server refused viewer $1 ($(grep GLFW "view$1.err" | head -1)); retrying"
        cat "view$1.err" >> "view$1.refused"
        retried=1 extra_connections=$((extra_connections + 1))
        sleep 0.5
        start_viewer "$1"
        pid=$viewer_pid
        [ "$1" = 1 ] && v1=$pid || v2=$pid
        continue
      fi
      fail "viewer $1 exited before showing $3 frames"
    fi
    ((SECONDS < deadline)) || fail "viewer $1 shows no frames"
    sleep 0.1
  done
}

# The window of the viewer on $port: its id, once it shows a frame.
viewer_window() {
  local id
  id=$(xdotool search --name "pgl-view 127.0.0.1:$port frame" 2>/dev/null | head -1) || true
  [ -n "$id" ] && echo "$id"
}

same_image() { # differing pixels between two pictures, 0 when equal
  compare -metric AE "$1" "$2" null: 2>&1 || true
}

case $mode in
roundtrip|field|resize)
  # Still from frame 20 on: the viewer's 30th frame and the job's last one are the same.
  # The field scene never holds still: every frame the viewer shows is checked instead.
  scene=spin still=20 extra=""
  [ "$mode" = field ] && scene=field still=-1
  [ "$mode" = resize ] && extra="--resize 12 97 211"
  start_job "--size 173 131 --scene $scene --still $still --frames 400 --sleep-ms 5 --ppm job.ppm --stats --hashes $extra"
  "$view" --headless -v --frames 30 --dump view.ppm --stats "127.0.0.1:$port" > view.out 2> view.err ||
    fail "viewer failed"
  finish_job
  [ "$mode" = field ] || cmp job.ppm view.ppm || fail "the viewer's frame differs from the job's"
  if [ "$mode" != roundtrip ]; then
    checked=0
    while read -r _ n _ _ h; do
      grep -qx "hash $n $h" job.out || fail "the viewer's frame $n differs from the job's"
      checked=$((checked + 1))
    done < <(grep '^frame ' view.out)
    [ "$checked" = 30 ] || fail "checked $checked frames, not 30"
    echo "all $checked frames shown equal the job's"
  fi
  if [ "$mode" = resize ]; then
    grep -q '^frame [0-9]* 97x211 ' view.out || fail "the viewer never took the new size"
    echo "the viewer went from $(grep -m1 -o ' [0-9]*x[0-9]* ' view.out) to 97x211"
  fi
  sed -i '/^frame \|^hash /d' view.out job.out
  grep -q "rejected 0" job.out || fail "the job rejected a viewer"
  echo "ranks=$ranks codec=$codec: $(cat view.out)"
  ;;
window)
  start_x
  # The job runs until Q comes from the viewer; the frame bound (minutes, more than the
  # test's time limit) only keeps a lost job from running on.
  start_job "--size 200 150 --still 5 --frames 30000 --sleep-ms 10 --log --ppm job.ppm --stats"
  start_viewer 1
  v1=$viewer_pid
  wait_viewer_frames 1 "$v1" 15
  wid=$(viewer_window) || fail "no viewer window titled with its frame number"
  title=$(xdotool getwindowname "$wid")
  echo "$title"
  # The title has the frame number, the rate and the stream's size.
  grep -Eq "^pgl-view 127\.0\.0\.1:$port frame [0-9]+ [0-9]+\.[0-9] fps 200x150$" <<<"$title" ||
    fail "the window's title '$title' lacks the frame number, rate or size"
  import -window "$wid" shot1.ppm
  # A key pressed in the window goes to rank 0 and from there to every rank.
  xdotool key --window "$wid" a
  wait_for "[ \$(grep -c 'event type 1 action 1 key 65' job.out) -ge $ranks ]" 30 ||
    fail "the key did not reach every rank"
  frames=$(grep 'event type 1 action 1 key 65' job.out | sed 's/.*frame \([0-9]*\) .*/\1/' | sort -u)
  [ "$(wc -l <<<"$frames")" = 1 ] || fail "ranks got the key at different frames: $frames"
  echo "key 'a' reached all $ranks ranks at frame $frames"
  # A drag with the right button (spin turns only on left drags: the picture holds):
  # press, motion and release reach every rank at one frame each, in image pixels with
  # the origin at the bottom left (the window has the image's size).
  xdotool mousemove --window "$wid" 50 40 mousedown 3 sleep 0.3 \
    mousemove --window "$wid" 120 90 sleep 0.3 mouseup 3
  for want in "type 2 action 1 key 1 x 50.0 y 110.0" "type 3 action 0 key 0 x 120.0 y 60.0" \
              "type 2 action 0 key 1 x 120.0 y 60.0"; do
    wait_for "[ \$(grep -c 'event $want\$' job.out) -ge $ranks ]" 30 ||
      fail "'$want' did not reach every rank: $(grep 'event type [23]' job.out | head -5)"
    frames=$(grep "event $want\$" job.out | sed 's/.*frame \([0-9]*\) .*/\1/' | sort -u)
    [ "$(wc -l <<<"$frames")" = 1 ] || fail "ranks got '$want' at different frames: $frames"
  done
  echo "a right-button drag reached all $ranks ranks, in image pixels"
  # Killing the viewer mid-stream: the job goes on.
  kill -9 "$v1"
  before=$(grep -c . job.out || true)
  sleep 1
  kill -0 "$job_pid" 2>/dev/null || fail "the job died with its viewer"
  # A second viewer attaches, shows the same picture, and ends the job with Q.
  start_viewer 2
  v2=$viewer_pid
  wait_viewer_frames 2 "$v2" 10
  wid=$(viewer_window) || fail "no window for viewer 2"
  import -window "$wid" shot2.ppm
  xdotool key --window "$wid" q
  finish_job
  wait "$v2" || true
  grep -q "quit from the viewer" job.out || fail "Q did not end the job"
  [ "$(grep -c 'quit from the viewer' job.out)" = "$ranks" ] || fail "not every rank quit"
  for s in shot1.ppm shot2.ppm; do
    size=$(identify -format '%wx%h' "$s")
    [ "$size" = 200x150 ] || fail "$s is $size, not the stream's 200x150"
    d=$(same_image "$s" job.ppm)
    [ "$d" = 0 ] || fail "$s differs from the rendered frame in $d pixels"
  done
  grep -q "connections $((2 + extra_connections))" job.out || fail "the job did not count two viewers"
  echo "screenshots of both viewers equal the rendered frame"
  ;;
silent)
  start_job "--size 120 90 --frames 3000 --sleep-ms 10"
  # Four silent connections, held open by this shell: every slot the job has.
  exec 5<> "/dev/tcp/127.0.0.1/$port" 6<> "/dev/tcp/127.0.0.1/$port" \
       7<> "/dev/tcp/127.0.0.1/$port" 8<> "/dev/tcp/127.0.0.1/$port"
  sleep 0.5
  rc=0
  timeout 30 "$view" --headless --frames 5 --stats "127.0.0.1:$port" > view.out 2> view.err ||
    rc=$?
  [ "$rc" = 0 ] || fail "a real viewer behind four silent connections exited with $rc: $(cat view.err)"
  exec 5>&- 6>&- 7>&- 8>&-
  # Four real viewers stay attached; a fifth is turned away, non-zero, with the reason.
  for i in 1 2 3 4; do
    "$view" --headless --frames 100000 "127.0.0.1:$port" > "stay$i.out" 2> "stay$i.err" &
    pids+=($!)
  done
  wait_for "[ \$(grep -c 'viewer .* attached' job.err) -ge 5 ]" 30 ||
    fail "the four staying viewers did not attach"
  sleep 1
  rc=0
  timeout 30 "$view" --headless --frames 5 "127.0.0.1:$port" > fifth.out 2> fifth.err || rc=$?
  [ "$rc" != 0 ] || fail "a fifth viewer was not refused"
  grep -q "too many viewers" fifth.err || fail "the fifth viewer does not say why: $(cat fifth.err)"
  grep "silent\|greeting" job.err | head -4
  kill -9 "$job_pid" 2>/dev/null || true
  echo "the real viewer: $(cat view.out); the fifth: $(cat fifth.err)"
  ;;
hostile)
  start_job "--size 120 90 --frames 1500 --sleep-ms 10 --stats"
  kinds="random magic version length type early event flood truncated"
  for k in $kinds; do
    "$tools/stream_garbage_client" "$port" "$k" >> client.out 2>&1 || fail "client $k"
  done
  kill -0 "$job_pid" 2>/dev/null || fail "the job died of hostile viewers"
  "$view" --headless --frames 10 --stats "127.0.0.1:$port" > view.out 2> view.err ||
    fail "a real viewer got no frames after the hostile ones"
  kill -9 "$job_pid" 2>/dev/null || true
  grep -c "connection closed" job.err
  cat client.out
  # The other way: hostile jobs.
  skinds="magic version length type segment delta codec size zlib truncated random"
  for k in $skinds; do
    "$tools/stream_garbage_server" "$k" > srv.out 2> srv.err &
    spid=$!
    pids+=("$spid")
    wait_for "[ -s srv.out ]" 10 || fail "garbage server $k did not start"
    rc=0
    timeout 20 "$view" --headless "127.0.0.1:$(cat srv.out)" > v.out 2> v.err || rc=$?
    [ "$rc" = 1 ] || fail "viewer against '$k' exited with $rc, not 1: $(cat v.err)"
    echo "$k: $(cat v.err)"
    wait "$spid" || true
    rm -f srv.out
  done
  if command -v Xvfb > /dev/null; then
    start_x
    "$tools/stream_garbage_server" segment > srv.out 2> srv.err &
    pids+=($!)
    wait_for "[ -s srv.out ]" 10 || fail "garbage server did not start"
    rc=0
    timeout 60 "${gui[@]}" "$view" "127.0.0.1:$(cat srv.out)" > v.out 2> v.err || rc=$?
    [ "$rc" = 1 ] || fail "windowed viewer against a bad segment exited with $rc"
    # Exit 1 is also what a viewer without a display gives: the segment must be named.
    ! grep -q "no display" v.err || fail "the windowed viewer found no display: $(cat v.err)"
    echo "window: $(cat v.err)"
  fi
  ;;
slow)
  export PGL_STATS=1
  # Frames of about 0.5 MB (every pixel changes): the kernel's socket buffers, which
  # grow to a few MiB on loopback, fill within the stall.
  start_job "--size 640 480 --scene field --frames 3000 --sleep-ms 5 --stats"
  "$tools/stream_garbage_client" "$port" stall > stall.out 2>&1 &
  stall=$!
  pids+=("$stall")
  sleep 0.5
  # While the first viewer reads nothing, a second one still gets frames, in far less
  # than the stall.
  t0=$SECONDS
  timeout 20 "$view" --headless --frames 40 --stats "127.0.0.1:$port" > view.out 2> view.err ||
    fail "the second viewer got no frames while the first stalled"
  echo "second viewer: $(cat view.out) ($((SECONDS - t0)) s)"
  wait "$stall" || fail "the stalled viewer: $(cat stall.out)"
  cat stall.out
  kill -0 "$job_pid" 2>/dev/null || fail "the job died"
  dropped=$(grep -o 'dropped [0-9]*' job.err | tail -1 | cut -d' ' -f2)
  [ "${dropped:-0}" -gt 0 ] || fail "no dropped frames counted while a viewer stalled"
  echo "frames dropped for the stalled viewer: $dropped"
  # Each viewer's own count, said when it goes: the stalled one missed frames.
  wait_for "grep -q 'took [0-9]* frames and missed [1-9]' job.err" 20 ||
    fail "no viewer's own count of missed frames"
  grep 'took [0-9]* frames and missed' job.err
  kill -9 "$job_pid" 2>/dev/null || true
  ;;
listen)
  forms="0=127.0.0.1 localhost:0=localhost 127.0.0.1:0=127.0.0.1"
  grep -qi '^0\{31\}1 ' /proc/net/if_inet6 2>/dev/null && forms="$forms [::1]:0=[::1]"
  for f in $forms; do
    addr=${f%%=*} host=${f#*=}
    rm -f job.err
    PGL_LISTEN=$addr mpirun --oversubscribe -np "$ranks" "$spin" --size 64 48 --frames 3000 \
      --sleep-ms 5 > job.out 2> job.err &
    job_pid=$!
    pids+=("$job_pid")
    wait_for "grep -q 'listening for viewers' job.err" 60 || fail "PGL_LISTEN=$addr: the job never listened"
    port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' job.err | head -1)
    timeout 30 "$view" --headless --frames 3 --stats "$host:$port" > view.out 2> view.err ||
      fail "PGL_LISTEN=$addr: no frames at $host:$port"
    echo "PGL_LISTEN=$addr: $(grep -o 'listening.*' job.err), viewer at $host:$port got $(cat view.out)"
    kill -9 "$job_pid" 2>/dev/null || true
    wait "$job_pid" 2>/dev/null || true
  done
  for addr in 70000 "host:port"; do
    rc=0
    PGL_LISTEN=$addr timeout 60 mpirun --oversubscribe -np "$ranks" "$spin" --size 64 48 \
      --frames 5 > job.out 2> job.err || rc=$?
    [ "$rc" = 0 ] || fail "PGL_LISTEN='$addr': the job exited with $rc"
    [ "$(grep -c "PGL_LISTEN '$addr' is not PORT or HOST:PORT" job.err)" = 1 ] ||
      fail "PGL_LISTEN='$addr' was not refused once: $(cat job.err)"
    grep -q 'listening for viewers' job.err && fail "PGL_LISTEN='$addr' listened"
    [ "$(grep -c 'ended at frame 5' job.out)" = "$ranks" ] || fail "PGL_LISTEN='$addr': not every rank rendered on"
    rc=0
    timeout 60 mpirun --oversubscribe -np "$ranks" "$spin" --size 64 48 --frames 5 \
      --listen "$addr" > job.out 2> job.err || rc=$?
    [ "$rc" = 2 ] && grep -q "bad --listen address" job.err ||
      fail "pglListen('$addr') was not refused (exit $rc)"
    echo "'$addr' refused by PGL_LISTEN and pglListen"
  done
  ;;
stats)
  export PGL_STATS=1
  start_job "--size 160 120 --frames 60 --sleep-ms 5 --stats"
  "$view" --headless --frames 20 --stats "127.0.0.1:$port" > view.out 2> view.err ||
    fail "viewer failed"
  finish_job
  grep -q '^pgl frame [0-9]* stream (ms): stream [0-9.]*  encode [0-9.]*  gather [0-9.]*  send [0-9.]*;  frames sent [0-9]*, dropped [0-9]*, [0-9]* bytes, this frame sent' job.err ||
    fail "no per-frame stream line"
  summary=$(grep '^pgl run stream:' job.err) || fail "no stream summary"
  echo "$summary"
  sent=$(sed -n 's/.*stream: sent \([0-9]*\) .*/\1/p' job.out)
  bytes=$(sed -n 's/.*dropped [0-9]*, \([0-9]*\) bytes,.*/\1/p' job.out)
  grep -q "frames sent $sent (key [0-9]*), dropped [0-9]*, $bytes bytes" <<<"$summary" ||
    fail "the summary disagrees with pglGetStreamStats (sent $sent, $bytes bytes)"
  [ "$sent" -ge 20 ] || fail "only $sent frames sent"
  grep -q 'encode [0-9.]* ms' job.out || fail "spin --stats shows no stream times"
  ;;
*)
  echo "unknown mode $mode" >&2
  exit 2
  ;;
esac
echo PASS
