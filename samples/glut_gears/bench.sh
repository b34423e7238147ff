#!/bin/sh
# GLUT gears, PGL against Mesa: frames per second over FRAMES frames at WxH, PGL at 1
# and 2 ranks headless (no viewer) and streamed to a headless pgl-view, freeglut on
# Mesa's llvmpipe under Xvfb (its frames go to the X server).
#   bench.sh BUILD_DIR [FRAMES [W H]]
set -eu
b=$1 frames=${2:-300} w=${3:-1280} h=${4:-1024}
g=$b/samples/glut_gears
xvfb-run -a -s "-screen 0 ${w}x${h}x24" "$g/glut_gears_mesa" "$frames" "$w" "$h" | sed 's/^/mesa (freeglut, llvmpipe, Xvfb): /'
for n in 1 2; do
  mpirun --oversubscribe -np $n "$g/glut_gears" "$frames" "$w" "$h" | sed "s/^/pgl $n ranks, headless: /"
done
for n in 1 2; do
  PGL_LISTEN=127.0.0.1:0 mpirun --oversubscribe -np $n "$g/glut_gears" "$frames" "$w" "$h" \
    > job.out 2> job.err &
  job=$!
  until grep -q 'listening for viewers' job.err 2> /dev/null; do sleep 0.1; done
  port=$(sed -n 's/.*listening for viewers on .*:\([0-9][0-9]*\)$/\1/p' job.err | head -1)
  "$b/src/viewer/pgl-view" --headless "127.0.0.1:$port" > /dev/null 2>&1 &
  wait $job
  sed "s/^/pgl $n ranks, streamed: /" job.out
done
