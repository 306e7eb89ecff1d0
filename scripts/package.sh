#!/usr/bin/env bash
# Builds the Debian package: set up and build (Release, scripts/setup.sh), then CPack's DEB generator with the
# `deb` preset (runtime dependencies from dpkg-shlibdeps, plus fonts-dejavu-core). Writes
# build/packages/eurosim_VERSION_ARCH.deb and prints its control fields and contents.
# Install it with: sudo apt install ./build/packages/eurosim_*.deb
# Usage: scripts/package.sh [extra CMake arguments for the build...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh "$@"
echo "== packaging (cpack --preset deb)"
rm -f build/packages/eurosim_*.deb
cpack --preset deb >/dev/null
deb=$(ls build/packages/eurosim_*.deb)
dpkg-deb --field "$deb" Package Version Architecture Depends Installed-Size
dpkg-deb --contents "$deb" | awk '{print $6}' | grep -v '/$'
echo "wrote $deb"
