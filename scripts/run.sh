#!/usr/bin/env bash
# README command (a): set up, build, then open the workbench on the Eurobot 2015 map, or play a headless
# match on it (timeline and score breakdown) when no display is available.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/app/eurosim gui --map maps/eurobot2015.json
fi
echo "== no display: a headless match on maps/eurobot2015.json with assets/policies/default.json"
build/app/eurosim map check maps/eurobot2015.json
exec build/app/eurosim sim --map maps/eurobot2015.json --policy assets/policies/default.json
