#!/usr/bin/env bash
# Installs every Debian 12 package SDFTrace needs (as root; does nothing when all are
# present). ParaView 5.11 brings the VTK 9.2 we build against; its CMake config also
# looks for the -dev packages of everything ParaView was built with.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  paraview-dev python3-paraview
  libopenvdb-dev libopenvdb-tools libboost-iostreams-dev libimath-dev libtbb-dev
  libglm-dev nlohmann-json3-dev
  libgtest-dev googletest libbenchmark-dev
  xvfb xauth mesa-utils libosmesa6-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools
  libboost-dev libexpat1-dev libeigen3-dev libavcodec-dev libavformat-dev libavutil-dev
  libswscale-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev libhdf5-dev
  libhdf5-mpi-dev libjpeg-dev liblz4-dev liblzma-dev libxml2-dev libopenmpi-dev openmpi-bin
  libnetcdf-dev libpng-dev libtheora-dev libtiff-dev libx11-dev zlib1g-dev python3-mpi4py
  libutfcpp-dev libdouble-conversion-dev libpugixml-dev libprotobuf-dev protobuf-compiler
  libcgns-dev libjsoncpp-dev libogg-dev libsqlite3-dev libproj-dev
  python3-dev python3-numpy python3-matplotlib glslang-tools
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run as root" >&2
  exit 1
fi
echo "install-deps: installing ${#missing[@]} packages"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q "${missing[@]}"
