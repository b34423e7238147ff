#!/bin/sh
# One GLUT program, two builds, one picture each: the freeglut build on Mesa's llvmpipe
# under Xvfb, driven by xdotool; PGL's build under mpirun at each rank count, driven by
# the same input as a PGL_GLUT_EVENTS script. Each ends by saving its frame (key 'p',
# conformance/glut/glut_dump.h). Every rank's copy must be byte-identical to rank 0's,
# and rank 0's must match Mesa's by imgcmp.
#
#   run_glut.sh NAME OUT_DIR MESA_EXE PGL_EXE IMGCMP TITLE "XDOTOOL ARGS" "EVENTS" \
#               "LAUNCH" "RANKS" [IMGCMP OPTIONS...]
# EVENTS are separated by '|' (CMake lists split at ';').
# XDOTOOL ARGS run once the window is up, the pointer at its top left; LAUNCH contains
# N, replaced by the rank count. Exit 0 when every picture agrees.
set -eu
name=$1 out=$2 mesa=$3 pgl=$4 imgcmp=$5 title=$6 xdo=$7 launch=$9
events=$(printf '%s' "$8" | tr '|' '\n')
shift 9
ranks=$1
shift
mkdir -p "$out"
cd "$out"
rm -f ./*.png ./*.png.rank* display.txt
fail() { echo "FAIL $name: $*" >&2; exit 1; }

# Mesa: freeglut under a private X server.
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp -noreset 3> display.txt 2> xvfb.err &
xvfb=$!
trap 'kill $xvfb 2> /dev/null || true' EXIT
i=0
while [ ! -s display.txt ]; do
  i=$((i + 1)); [ $i -lt 200 ] || fail "Xvfb did not start"; sleep 0.1
done
DISPLAY=":$(cat display.txt)"
export DISPLAY
GLUT_TEST_DUMP="$out/mesa.png" GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1 "$mesa" \
  > mesa.log 2>&1 &
app=$!
if [ -n "$xdo" ]; then # a program that needs no input may be gone before it is seen
  wid=$(timeout 30 xdotool search --sync --onlyvisible --name "^$title\$" | head -1)
  [ -n "$wid" ] || fail "the freeglut window did not appear"
  xdotool mousemove --window "$wid" 0 0
  sleep 0.3
  # shellcheck disable=SC2086 # the argument list is meant to split
  xdotool $xdo
fi
i=0
while kill -0 $app 2> /dev/null; do
  i=$((i + 1)); [ $i -lt 300 ] || { kill $app; fail "the freeglut build did not end"; }
  sleep 0.1
done
wait $app || fail "the freeglut build failed: $(cat mesa.log)"
[ -s mesa.png ] || fail "the freeglut build saved no picture"

# PGL at each rank count.
for n in $ranks; do
  cmd=$(echo "$launch" | sed "s/\bN\b/$n/")
  # shellcheck disable=SC2086
  GLUT_TEST_DUMP="$out/pgl_$n.png" PGL_GLUT_EVENTS="$events" timeout 120 $cmd "$pgl" \
    > "pgl_$n.log" 2>&1 || fail "PGL at $n ranks failed: $(cat "pgl_$n.log")"
  [ -s "pgl_$n.png" ] || fail "PGL at $n ranks saved no picture"
  k=1
  while [ $k -lt "$n" ]; do
    cmp -s "pgl_$n.png" "pgl_$n.png.rank$k" || fail "rank $k's picture differs from rank 0's at $n ranks"
    k=$((k + 1))
  done
  "$imgcmp" --name "${name}_$n" --out-dir "$out" "$@" mesa.png "pgl_$n.png" ||
    fail "PGL at $n ranks differs from freeglut on Mesa"
done
# The freeglut build itself, unchanged, on PGL: with PGL_GLUT_DROPIN_LIB naming libpgl,
# a folder of the library names the binary was linked with (libglut.so.3.12, libGL.so.1,
# libGLU.so.1), each a link to libpgl, goes first on the loader's path, as pglrun does
# with the installed drop-in folder.
if [ -n "${PGL_GLUT_DROPIN_LIB:-}" ]; then
  mkdir -p dropin
  for lib in libglut.so.3 libglut.so.3.12 libGL.so.1 libGLU.so.1 libOpenGL.so.0 libOSMesa.so.8; do
    ln -sf "$PGL_GLUT_DROPIN_LIB" "dropin/$lib"
  done
  for n in $ranks; do
    cmd=$(echo "$launch" | sed "s/\bN\b/$n/")
    # shellcheck disable=SC2086
    LD_LIBRARY_PATH="$out/dropin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
      GLUT_TEST_DUMP="$out/dropin_$n.png" PGL_GLUT_EVENTS="$events" timeout 120 $cmd "$mesa" \
      > "dropin_$n.log" 2>&1 || fail "the freeglut binary on PGL at $n ranks failed: $(cat "dropin_$n.log")"
    grep -q "freeglut (pgl)" "dropin_$n.log" && fail "the freeglut binary did not run on PGL quietly: $(cat "dropin_$n.log")"
    cmp -s "pgl_$n.png" "dropin_$n.png" ||
      fail "the freeglut binary on PGL at $n ranks differs from the program built against PGL"
  done
  dropin_note=", and so does the freeglut binary run on PGL"
fi
echo "PASS $name: ranks $ranks agree byte for byte and match freeglut on Mesa${dropin_note:-}"
