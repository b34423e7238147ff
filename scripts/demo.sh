#!/usr/bin/env bash
# The README's first command: installs what is missing, builds PGL, and runs the main
# job: the plume sample (Crockett 1994's DSMC demo, 176,712 particles at 800x640) for 100
# steps on two MPI ranks, every rank drawing its own particles each step; it writes
# every step's frame (plume-step000.png ...) and the last one as plume.png in the
# current folder, and prints Crockett 1994's table 1 for the run.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bash "$top/scripts/install-deps.sh"
source "$top/scripts/mpi-env.sh"
cmake -S "$top" -B "$top/build/release" -DCMAKE_BUILD_TYPE=Release
cmake --build "$top/build/release" -j"$(nproc)"
mpirun --oversubscribe -np 2 "$top/build/release/samples/plume/plume" \
  --frames "${PWD//%/%%}/plume-step%03d.png" --png "$PWD/plume.png"
echo "wrote $PWD/plume-step000.png ... plume-step099.png and $PWD/plume.png"
