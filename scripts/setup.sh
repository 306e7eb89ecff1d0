#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages only), then configures and builds EuroSim (Release) in build/
# with the `release` preset of CMakePresets.json.
# Safe to re-run: installs nothing when everything is present, and rebuilds only what changed.
# Usage: scripts/setup.sh [extra CMake arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
          libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
          libzmq3-dev cppzmq-dev
          libsdl2-dev libimgui-dev libstb-dev fonts-dejavu-core libfontconfig-dev libgl1-mesa-dri xvfb xauth
          clang libclang-rt-14-dev
          dpkg-dev help2man desktop-file-utils parallel slurm-wlm munge)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

echo "== building (Release) in build/"
cmake --preset release "$@" >/dev/null
cmake --build --preset release -j"$(nproc)"
