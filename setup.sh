#!/usr/bin/env bash
# Quick start 1: install the Debian packages, build, and render the embedded default
# scene offscreen (PNG and depth image under out/).
set -euo pipefail
root=$(cd "$(dirname "$0")" && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build=${SDFTRACE_BUILD_DIR:-$root/build}
mkdir -p "$root/out"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$build/bin/sdftrace" render \
  --out "$root/out/default.png" --depth "$root/out/default-depth.vti"
