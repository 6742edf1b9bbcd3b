#!/usr/bin/env bash
# Builds the Mesa that Debian 12 ships (22.3.6: llvmpipe through OSMesa, lavapipe) from Debian's own
# source tarball, with symbols, into PREFIX, so that `perf` can name Mesa's functions: Debian's
# packages are stripped and its debug-symbol archive is not reachable from every machine.
# scripts/perf-profile.sh uses it when MESA_SYMBOLS=PREFIX is set (LD_LIBRARY_PATH for OSMesa,
# VK_ICD_FILENAMES for lavapipe); nothing else in Lockstep does.
#
# Only what Lockstep profiles is built (gallium swrast = llvmpipe, the lavapipe Vulkan driver,
# OSMesa), with meson's debugoptimized build type (-O2 -g; assertions on, so NIR validates each
# shader as it is compiled: that shows in a profile as validate_* at shader-compile time only).
# About 30 minutes on 2 cores.
# With MESA_DEFINE_DEBUG=1 it also defines DEBUG (-Dc_args=-DDEBUG), which meson's debugoptimized
# does not: only then does llvmpipe read LP_DEBUG (e.g. LP_DEBUG=fs prints every fragment-shader
# variant key; scripts/fs-variant-keys.sh). Such a build is for reading keys, not for timing.
# Usage: scripts/build-mesa-symbols.sh [PREFIX]   (default out/mesa-symbols; sources in PREFIX.src)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath -m "${1:-out/mesa-symbols}")
src=$prefix.src
version=22.3.6
dsc=mesa_${version}-1+deb12u1.dsc
pool=http://deb.debian.org/debian/pool/main/m/mesa
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q meson ninja-build llvm-15-dev python3-mako python3-ply flex bison \
    libelf-dev libzstd-dev libdrm-dev zlib1g-dev libexpat1-dev pkg-config >/dev/null
fi
mkdir -p "$src"
cd "$src"
[ -f "$dsc" ] || curl -fsS -o "$dsc" "$pool/$dsc"
[ -f mesa_${version}.orig.tar.gz ] || curl -fsS -o mesa_${version}.orig.tar.gz "$pool/mesa_${version}.orig.tar.gz"
want=$(awk '/^Files:/{f=1;next} f&&/orig.tar.gz/{print $1; exit}' "$dsc")
have=$(md5sum mesa_${version}.orig.tar.gz | cut -d' ' -f1)
[ "$want" = "$have" ] || { echo "build-mesa-symbols.sh: mesa_${version}.orig.tar.gz has md5 $have, $dsc says $want" >&2; exit 1; }
[ -d mesa-$version ] || tar xzf mesa_${version}.orig.tar.gz
# meson needs the system Python (python3-mako), not a pyenv shim earlier in PATH.
export PATH=/usr/bin:$PATH
extra=()
[ "${MESA_DEFINE_DEBUG:-0}" = 1 ] && extra=(-Dc_args=-DDEBUG -Dcpp_args=-DDEBUG)
[ -f build/build.ninja ] || meson setup build mesa-$version --buildtype=debugoptimized --prefix="$prefix" "${extra[@]}" \
  -Dplatforms= -Dgallium-drivers=swrast -Dvulkan-drivers=swrast -Dglx=disabled -Degl=disabled -Dgbm=disabled \
  -Dgles1=disabled -Dgles2=disabled -Dosmesa=true -Dllvm=enabled -Dshared-llvm=enabled -Dshared-glapi=enabled \
  -Dvalgrind=disabled -Dlibunwind=disabled -Dlmsensors=disabled -Dzstd=enabled -Dbuild-tests=false \
  -Dgallium-vdpau=disabled -Dgallium-va=disabled -Dgallium-xa=disabled -Dgallium-nine=false -Dgallium-opencl=disabled \
  -Dopengl=true -Dxlib-lease=disabled -Dvulkan-layers= -Dtools=
ninja -C build -j"$(nproc)"
ninja -C build install >/dev/null
echo "build-mesa-symbols.sh: Mesa $version with symbols in $prefix (MESA_SYMBOLS=$prefix scripts/perf-profile.sh ...)"
