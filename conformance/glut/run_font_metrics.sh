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
echo "PASS: $(wc -l < "$out/pgl.txt") lines of metrics agree"
