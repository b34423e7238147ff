#!/bin/sh
# The font metrics of freeglut (under Xvfb, which glutInit needs) and of PGL's GLUT
# must print the same text.   run_font_metrics.sh OUT_DIR MESA_EXE PGL_EXE
set -eu
out=$1 mesa=$2 pgl=$3
mkdir -p "$out"
xvfb-run -a "$mesa" > "$out/freeglut.txt"
"$pgl" > "$out/pgl.txt"
[ -s "$out/freeglut.txt" ] || { echo "FAIL: freeglut printed nothing"; exit 1; }
if ! diff "$out/freeglut.txt" "$out/pgl.txt" > "$out/diff.txt"; then
  echo "FAIL: PGL's font metrics differ from freeglut's:"; head -20 "$out/diff.txt"; exit 1
fi
# The freeglut build on PGL (libpgl under its library names, PGL_GLUT_DROPIN_LIB):
# its font handles are its own copies of freeglut's variables, which PGL must know.
if [ -n "${PGL_GLUT_DROPIN_LIB:-}" ]; then
  mkdir -p "$out/dropin"
  for lib in libglut.so.3.12 libglut.so.3 libGL.so.1; do
    ln -sf "$PGL_GLUT_DROPIN_LIB" "$out/dropin/$lib"
  done
  LD_LIBRARY_PATH="$out/dropin" "$mesa" > "$out/dropin.txt"
  diff -q "$out/freeglut.txt" "$out/dropin.txt" > /dev/null ||
    { echo "FAIL: the freeglut binary on PGL prints other metrics"; exit 1; }
fi
echo "PASS: $(wc -l < "$out/pgl.txt") lines of metrics agree (freeglut, PGL${PGL_GLUT_DROPIN_LIB:+, freeglut's binary on PGL})"
