#!/usr/bin/env bash
# Installs what building and testing PGL needs on Debian 12, as root, when it is missing.
set -euo pipefail
packages=(build-essential cmake pkg-config libopenmpi-dev openmpi-bin libpng-dev
          libosmesa6-dev libglu1-mesa-dev
          # the image stream and its viewer: codecs compared with Crockett 1994's, the GLFW
          # window, the fuzzers (clang's libFuzzer), and the viewer's tests under Xvfb
          zlib1g-dev liblz4-dev libglfw3-dev clang libclang-rt-14-dev xvfb xdotool
          x11-apps imagemagick
          # the benchmark report's plots (samples/bench/run.sh; no test uses it)
          gnuplot-nox
          # GLUT: freeglut to compare with, and the X bitmap fonts GLUT's fonts are made
          # from at build time
          freeglut3-dev xfonts-base xfonts-75dpi)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
