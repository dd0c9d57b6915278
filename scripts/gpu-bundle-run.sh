#!/usr/bin/env bash
# run.sh of the GPU bundle (scripts/gpu-bundle.sh packs it): starts the bundle's Xvfb on a
# free display, checks which OpenGL renderer GLX gives (NVIDIA's, else says so), then runs
# the render benchmark at 1920x1080 and the particle benchmark at 1M balls.
#
#   tar xJf sdftrace-gpu.tar.xz -C DIR && DIR/sdftrace-gpu/run.sh
#
# Results (render.md, particles.md, renderer.txt, xvfb.log) go to $OUT, or results/ beside
# this script. RENDER_ARGS and PARTICLE_ARGS are appended to the benchmarks' options (later
# options win), e.g. RENDER_ARGS="--frames 3" for a quick run.
# GLX: glvnd's libGLX (packed) loads the vendor library __GLX_VENDOR_LIBRARY_NAME names;
# nvidia when the machine has libGLX_nvidia.so.0, else the packed Mesa (llvmpipe).
set -u
here=$(cd "$(dirname "$0")" && pwd)
out=${OUT:-$here/results}
mkdir -p "$out"
say() { echo "run.sh: $*"; }

export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export LIBGL_DRIVERS_PATH="$here/lib/dri" # Mesa's, in the client and in Xvfb
if [ -z "${__GLX_VENDOR_LIBRARY_NAME:-}" ]; then
  __GLX_VENDOR_LIBRARY_NAME=mesa
  for d in /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib /usr/local/nvidia/lib64; do
    [ -e "$d/libGLX_nvidia.so.0" ] && __GLX_VENDOR_LIBRARY_NAME=nvidia
  done
  if /sbin/ldconfig -p 2>/dev/null | grep -q 'libGLX_nvidia\.so\.0'; then
    __GLX_VENDOR_LIBRARY_NAME=nvidia
  fi
fi
export __GLX_VENDOR_LIBRARY_NAME
say "GLX vendor library: $__GLX_VENDOR_LIBRARY_NAME"

# Xvfb runs the keymap compiler as /usr/bin/xkbcomp (a path built into it): lend it the
# bundle's for the run when the machine has none.
lent_xkbcomp=
if [ ! -x /usr/bin/xkbcomp ]; then
  if ln -s "$here/bin/xkbcomp" /usr/bin/xkbcomp 2>/dev/null; then
    lent_xkbcomp=/usr/bin/xkbcomp
  else
    say "no /usr/bin/xkbcomp and /usr/bin is not writable: Xvfb will fail to make a keyboard"
  fi
fi

display=
for n in $(seq 91 199); do
  if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then
    display=$n
    break
  fi
done
[ -n "$display" ] || { say "no free X display number in 91-199"; exit 1; }
"$here/bin/Xvfb" ":$display" -screen 0 1920x1080x24 -nolisten tcp -noreset \
  -xkbdir "$here/share/X11/xkb" >"$out/xvfb.log" 2>&1 &
xvfb=$!
cleanup() {
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
  [ -z "$lent_xkbcomp" ] || rm -f "$lent_xkbcomp"
}
trap cleanup EXIT
for _ in $(seq 100); do
  [ -e "/tmp/.X11-unix/X$display" ] && break
  kill -0 "$xvfb" 2>/dev/null || { say "Xvfb failed:"; cat "$out/xvfb.log"; exit 1; }
  sleep 0.1
done
export DISPLAY=":$display"
say "Xvfb on $DISPLAY"

renderer=$("$here/bin/glxinfo" -B 2>&1 | grep 'OpenGL renderer string' | sed 's/.*string: //')
[ -n "$renderer" ] || { say "glxinfo found no OpenGL renderer:"; "$here/bin/glxinfo" -B; exit 1; }
echo "$renderer" >"$out/renderer.txt"
if grep -qi nvidia <<<"$renderer"; then
  say "OpenGL renderer: $renderer"
else
  say "OpenGL renderer: $renderer -- NOT the NVIDIA GPU; the numbers are that renderer's"
fi

status=0
say "render benchmark, 1920x1080 -> $out/render.md"
# shellcheck disable=SC2086 # the extra options are words
"$here/bin/sdftrace_benchmark" --width 1920 --height 1080 --scenes "$here/share/scenes" \
  ${RENDER_ARGS:-} >"$out/render.md" 2>"$out/render.log" || { status=1; say "render benchmark failed"; }
say "particle benchmark, 1M balls -> $out/particles.md"
# shellcheck disable=SC2086
"$here/bin/sdftrace_particles_benchmark" --counts 1048576 ${PARTICLE_ARGS:-} \
  >"$out/particles.md" 2>"$out/particles.log" || { status=1; say "particle benchmark failed"; }
cat "$out/render.md" "$out/particles.md"
exit "$status"
