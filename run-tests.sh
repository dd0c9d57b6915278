#!/usr/bin/env bash
# Quick start 2: install what is missing, build, and run the whole test suite offscreen
# under Xvfb (Mesa's software OpenGL; no GPU needed).
set -euo pipefail
root=$(cd "$(dirname "$0")" && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build=${SDFTRACE_BUILD_DIR:-$root/build}
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j "${SDFTRACE_TEST_JOBS:-2}" "$@"
