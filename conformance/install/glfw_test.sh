#!/usr/bin/env bash
# install.glfw: a GLFW program using GLFW's OSMesa context back end, built against the
# system's GLFW and run under Xvfb, draws on Mesa by itself and on PGL through pglrun
# (at 2 ranks), reading back the same pixel.
#   glfw_test.sh BUILD_DIR SOURCE_DIR WORK_DIR MPIEXEC CC [EXTRA_FLAGS]
set -euo pipefail
build=$1 src=$2 work=$3 mpiexec=$4 cc=$5 extra=${6:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "install.glfw: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" > install.log
# shellcheck disable=SC2086
"$cc" $extra -std=c11 "$src/dropin/glfw_app.c" -o glfw_app -lglfw || fail "cannot build"

Xvfb -displayfd 3 -screen 0 320x240x24 -nolisten tcp -noreset 3> display.txt 2> xvfb.err &
xvfb=$!
trap 'kill $xvfb 2> /dev/null || true' EXIT
for _ in $(seq 100); do [ -s display.txt ] && break; sleep 0.1; done
[ -s display.txt ] || fail "Xvfb did not start"
export DISPLAY=":$(cat display.txt)"

mesa=$(./glfw_app) || fail "the program failed on Mesa"
case $mesa in renderer=llvmpipe*) ;; *) fail "not Mesa by itself: $mesa" ;; esac
export MPIRUN=$mpiexec
pgl=$("$work/prefix/bin/pglrun" --oversubscribe --allow-run-as-root -np 2 -x DISPLAY -- ./glfw_app) ||
  fail "the program failed through pglrun"
case $pgl in renderer=PGL*) ;; *) fail "not PGL through pglrun: $pgl" ;; esac
[ "${mesa##*pixel=}" = "${pgl##*pixel=}" ] || fail "different pixels: Mesa $mesa, PGL $pgl"
echo "Mesa: $mesa"
echo "PGL:  $pgl"
