#!/usr/bin/env bash
# Packs the render and particle benchmarks for a machine with a GPU but no packages: the two
# programs, every shared library they need that a plain glibc system lacks, Mesa's GLX and
# llvmpipe driver (the fallback), glvnd (which loads the machine's NVIDIA driver), Xvfb with
# xkbcomp and its keyboard data, and run.sh, into one xz archive.
#
#   scripts/gpu-bundle.sh [BUILD_DIR] [ARCHIVE]
#     BUILD_DIR  the build with bin/sdftrace_benchmark and bin/sdftrace_particles_benchmark
#                (default build/, or $SDFTRACE_BUILD_DIR)
#     ARCHIVE    default BUILD_DIR/gpu-bundle/sdftrace-gpu.tar.xz
#
# On the machine: tar xJf sdftrace-gpu.tar.xz && sdftrace-gpu/run.sh (see run.sh's header).
# Fails when the archive would exceed SDFTRACE_BUNDLE_LIMIT_MIB (default 48).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-${SDFTRACE_BUILD_DIR:-$root/build}}" && pwd)
archive=${2:-$build/gpu-bundle/sdftrace-gpu.tar.xz}
limit_mib=${SDFTRACE_BUNDLE_LIMIT_MIB:-48}
multiarch=/usr/lib/x86_64-linux-gnu

die() { echo "gpu-bundle: $*" >&2; exit 1; }
programs=("$build/bin/sdftrace_benchmark" "$build/bin/sdftrace_particles_benchmark")
for p in "${programs[@]}"; do
  [ -x "$p" ] || die "$p is missing: build the benchmarks first (scripts/build.sh)"
done
# The X server and the GL pieces loaded at run time (dlopen, so ldd of the programs misses
# them): Mesa's GLX vendor library and its software DRI driver (llvmpipe).
xvfb=/usr/bin/Xvfb
xkbcomp=/usr/bin/xkbcomp
glxinfo=$(command -v glxinfo || true)
mesa_glx=$multiarch/libGLX_mesa.so.0
swrast=$multiarch/dri/swrast_dri.so
for f in "$xvfb" "$xkbcomp" "$mesa_glx" "$swrast" /usr/share/X11/xkb/rules/evdev; do
  [ -e "$f" ] || die "$f is missing (Debian: apt-get install xvfb x11-xkb-utils libglx-mesa0 libgl1-mesa-dri)"
done

stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
dest=$stage/sdftrace-gpu
mkdir -p "$dest/bin" "$dest/lib/dri" "$dest/share/X11" "$dest/share/scenes"

# What any glibc-based Linux has: the C and C++ runtimes. Everything else travels.
is_base() {
  case "$1" in
    linux-vdso.so.* | ld-linux-x86-64.so.* | libc.so.* | libm.so.* | libpthread.so.* | \
      libdl.so.* | librt.so.* | libstdc++.so.* | libgcc_s.so.*) return 0 ;;
  esac
  return 1
}

# The libraries of each file, by soname, into lib/ (the file the soname resolves to).
pack_libraries() {
  local line name path
  while read -r line; do
    name=${line%% *}
    path=$(awk '{print $3}' <<<"$line")
    case "$line" in *"not found"*) die "$1 needs $name, not found" ;; esac
    if [ -z "$path" ] || [ ! -e "$path" ]; then continue; fi
    is_base "$name" && continue
    [ -e "$dest/lib/$name" ] || cp -L "$path" "$dest/lib/$name"
  done < <(ldd "$1" | grep '=>' | sed 's/^[[:space:]]*//')
}

for p in "${programs[@]}" "$xvfb" "$xkbcomp" ${glxinfo:+"$glxinfo"}; do
  cp -L "$p" "$dest/bin/"
  pack_libraries "$p"
done
cp -L "$mesa_glx" "$dest/lib/"
pack_libraries "$mesa_glx"
cp -L "$swrast" "$dest/lib/dri/"
pack_libraries "$swrast"
cp -a /usr/share/X11/xkb "$dest/share/X11/"
cp "$root"/Examples/scenes/*.json "$dest/share/scenes/"
cp "$root/scripts/gpu-bundle-run.sh" "$dest/run.sh"
chmod +x "$dest/run.sh"

# The newest glibc and libstdc++ symbol versions the packed files ask for: the base must
# have them.
find "$dest/bin" "$dest/lib" -type f -exec objdump -T {} + 2>/dev/null |
  grep -o 'GLIBC_2\.[0-9]*\|GLIBCXX_3\.4\.[0-9]*' | sort -uV |
  awk -F_ '{v[$1]=$0} END {print "needs from the base system: " v["GLIBC"] ", " v["GLIBCXX"]}' \
    >"$dest/REQUIRES"

mkdir -p "$(dirname "$archive")"
echo "gpu-bundle: $(du -sh "$dest" | cut -f1) unpacked, $(ls "$dest/lib" | wc -l) libraries; compressing"
tar -C "$stage" -cf - sdftrace-gpu | xz -9 -T0 >"$archive.part"
mv "$archive.part" "$archive"
bytes=$(stat -c %s "$archive")
mib=$(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1048576}')
echo "gpu-bundle: wrote $archive ($mib MiB; $(cat "$dest/REQUIRES"))"
if [ "$bytes" -gt $((limit_mib * 1048576)) ]; then
  die "the archive is $mib MiB, over the limit of $limit_mib MiB"
fi
