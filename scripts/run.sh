#!/usr/bin/env bash
# README command (a): set up, build, then open the GUI on the Eurobot 2015 map, or print a headless
# summary of that map when no display is available.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/app/eurosim gui --map maps/eurobot2015.json
fi
echo "== no display: headless summary of maps/eurobot2015.json"
build/app/eurosim map check maps/eurobot2015.json
exec build/app/eurosim map show maps/eurobot2015.json
