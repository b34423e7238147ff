#!/usr/bin/env bash
# The README's first command: installs what is missing, builds PGL, and runs the main
# job: the hello sample on two MPI ranks, writing hello.png in the current folder.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bash "$top/scripts/install-deps.sh"
source "$top/scripts/mpi-env.sh"
cmake -S "$top" -B "$top/build/release" -DCMAKE_BUILD_TYPE=Release
cmake --build "$top/build/release" -j"$(nproc)"
mpirun --oversubscribe -np 2 "$top/build/release/samples/hello/hello_pgl" "$PWD/hello.png"
echo "wrote $PWD/hello.png"
