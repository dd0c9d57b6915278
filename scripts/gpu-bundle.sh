#!/usr/bin/env bash
# Packs the render and particle benchmarks for a machine with a GPU but no packages: the two
# programs, every shared library they need that a plain glibc system lacks, Mesa's GLX and
# llvmpipe driver (the fallback), glvnd (which loads the machine's NVIDIA driver), Xvfb with
# xkbcomp and its keyboard data, and run.sh, into one xz archive. Z3 and libxml2, which
# llvmpipe's LLVM links but never calls, travel as stand-ins (stub_unused_libraries).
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

# A stand-in for the packed library SONAME: every symbol the importers take from it, with
# the symbol versions they ask for; a function names itself on stderr and aborts, a data
# object is zeros of the real one's size.
# stub_library SONAME IMPORTER...
stub_library() {
  local soname=$1 real=$dest/lib/$1 src=$stage/stub-${1%%.so*}
  shift
  [ -e "$real" ] || return 0
  nm -D --undefined-only "$@" | awk '{print $2}' | sort -u >"$src.wanted"
  nm -D -S --defined-only "$real" | awk 'NF == 4 {sub(/@.*/, "", $4); print $4, $3, $2}' |
    sort -u >"$src.defined"
  # name version kind size, for each wanted symbol the real library defines
  awk 'NR == FNR {kind[$1] = $2; size[$1] = $3; next}
       {n = $1; v = "-"; i = index(n, "@"); if (i) {v = substr(n, i + 1); n = substr(n, 1, i - 1)}
        if (n in kind) print n, v, kind[n], size[n]}' "$src.defined" "$src.wanted" >"$src.list"
  [ -s "$src.list" ] || die "no packed file takes a symbol from $soname"
  awk -v lib="$soname" -v q="'" 'BEGIN {
      print "#include <stdio.h>\n#include <stdlib.h>"
      print "static void stub(const char* f) { fprintf(stderr, \"sdftrace-gpu: %s called; the bundle" q "s " lib " is a stand-in\\n\", f); abort(); }" }
    $3 ~ /^[TtWi]$/ {print "void " $1 "(void) { stub(\"" $1 "\"); }"; next}
    {printf "char %s[0x%s] __attribute__((aligned(16))) = {0};\n", $1, $4}' \
    "$src.list" >"$src.c"
  # The versions the importers ask for, each a node of the version script.
  awk '$2 != "-" {v[$2] = v[$2] " " $1 ";"} END {for (k in v) print k " {" v[k] " };"}' \
    "$src.list" >"$src.map"
  local map_option=()
  [ -s "$src.map" ] && map_option=(-Wl,--version-script,"$src.map")
  ${CC:-cc} -shared -fPIC -O1 -Wl,-soname,"$soname" "${map_option[@]}" -o "$real" "$src.c" ||
    die "cannot compile the stand-in for $soname"
  echo "gpu-bundle: $soname is a stand-in ($(wc -l <"$src.list") symbols)"
}

# llvmpipe's libLLVM links Z3 (the static analyzer's solver) and libxml2 (Windows manifest
# tools), which links ICU with its 31 MB of locale data; Mesa's shader JIT calls none of
# them. Stand-ins for Z3 and libxml2 (and so no ICU) keep the archive under the limit;
# should anything call one of them, the run aborts with the function named.
stub_unused_libraries() {
  local llvm lib
  llvm=$(ls "$dest/lib/"libLLVM-*.so* 2>/dev/null | head -1)
  [ -n "$llvm" ] || return 0
  for lib in libz3 libxml2; do
    stub_library "$(packed "$lib")" "$llvm"
  done
  for lib in libicuuc libicudata; do
    lib=$(packed "$lib")
    [ -n "$lib" ] || continue
    ! needed_by_any "$lib" || die "a packed file still needs $lib"
    rm -f "$dest/lib/$lib"
  done
}

# The packed library NAME.so.* (its soname), or nothing.
packed() {
  ls "$dest/lib/" | grep "^$1\.so\." | head -1 || true
}

# True when a packed program or library lists SONAME as needed.
needed_by_any() {
  find "$dest/bin" "$dest/lib" -type f -exec readelf -d {} + 2>/dev/null |
    grep -q "(NEEDED).*\[$1\]"
}

for p in "${programs[@]}" "$xvfb" "$xkbcomp" ${glxinfo:+"$glxinfo"}; do
  cp -L "$p" "$dest/bin/"
  pack_libraries "$p"
done
cp -L "$mesa_glx" "$dest/lib/"
pack_libraries "$mesa_glx"
cp -L "$swrast" "$dest/lib/dri/"
pack_libraries "$swrast"
stub_unused_libraries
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
# One stream with a dictionary that spans the whole tar: the libraries share much, and the
# unpacking needs 256 MiB of memory.
tar -C "$stage" -cf - sdftrace-gpu | xz -T1 --lzma2=preset=9e,dict=256MiB >"$archive.part"
mv "$archive.part" "$archive"
bytes=$(stat -c %s "$archive")
mib=$(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1048576}')
echo "gpu-bundle: wrote $archive ($mib MiB; $(cat "$dest/REQUIRES"))"
if [ "$bytes" -gt $((limit_mib * 1048576)) ]; then
  die "the archive is $mib MiB, over the limit of $limit_mib MiB"
fi
