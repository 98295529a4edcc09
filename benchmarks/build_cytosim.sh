#!/usr/bin/env bash
# Build Cytosim's 2-D `sim` for bench_peers.py into .venv/cytosim-2d/ (from its source distribution
# on the package index). Needs: cmake g++ gfortran libblas-dev liblapack-dev libncurses-dev
# (apt-get install -y ...). Its -DDIMENSION=2 option is broken; -DDIM=2 in the flags works.
set -euo pipefail
cd "$(dirname "$0")/.."
out=.venv/cytosim-2d
for tool in cmake c++ gfortran; do
  command -v "$tool" >/dev/null || { echo "missing $tool: apt-get install -y cmake g++ gfortran libblas-dev liblapack-dev libncurses-dev"; exit 1; }
done
mkdir -p "$out"
.venv/bin/python -m pip download --quiet --no-deps --no-binary :all: -d "$out" "cytosim==1.0.5"
tar xzf "$out"/cytosim-1.0.5.tar.gz -C "$out"
mkdir -p "$out/build" && cd "$out/build"
cmake ../cytosim-1.0.5 -DCMAKE_CXX_FLAGS="-DDIM=2" -DMAKE_PLAY=OFF >/dev/null
make -j2 sim >/dev/null
echo "built $(pwd)/bin/sim"
