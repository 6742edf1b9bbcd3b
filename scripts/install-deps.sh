#!/usr/bin/env bash
# Installs Lockstep's build and test dependencies from Debian 12 packages.
# Idempotent: installs only what is missing. Needs root or sudo when something is missing.
set -euo pipefail

pkgs=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libosmesa6-dev libegl-dev libgl-dev libglu1-mesa-dev libgl1-mesa-dri
  libtinygltf-dev nlohmann-json3-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libassimp-dev
  libimgui-dev
  xvfb xauth twm python3
  python3-yaml
  gfxreconstruct
  gnuplot-nox
)
# `make fuzz-readers` only (not make test): clang with libFuzzer and the sanitizer runtimes.
if [ "${1:-}" = --fuzz ]; then pkgs+=(clang-14 libclang-rt-14-dev); fi
# scripts/perf-profile.sh only: the profiler.
if [ "${1:-}" = --perf ]; then pkgs+=(linux-perf); fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 2; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
