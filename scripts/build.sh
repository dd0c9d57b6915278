#!/usr/bin/env bash
# Configures and builds SDFTrace into build/ (or $SDFTRACE_BUILD_DIR). Arguments go to the
# configuration, e.g. scripts/build.sh -DSDFTRACE_ENABLE_OPENVDB=OFF (the options are in
# CMakeLists.txt; each part is ON by default).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SDFTRACE_BUILD_DIR:-$root/build}
jobs=${SDFTRACE_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
cmake --build "$build" -j "$jobs"
