#!/usr/bin/env bash
# Renders the workbench screenshots of the README and docs/workbench.md headless (xvfb-run), from scripts,
# so that they can be regenerated after a change of the GUI. Run from anywhere; writes docs/*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${EUROSIM_BIN:-build/app/eurosim}
shot() {  # NAME SCRIPT
  printf '%b' "$2" > "/tmp/eurosim-$1.script"
  xvfb-run -a -s "-screen 0 1400x900x24" "$bin" gui --script "/tmp/eurosim-$1.script" --screenshot "docs/$1.png" \
    --size 1280x800 --frames 3
}
shot workbench-match 'play 14.5\npanel plan\nselect-candidate 6\n'
shot workbench-editor 'panel editor\nselect opponent\nedit opponent 1900 1250 3.14159\nedit behaviour patrol\nedit waypoint-add 2300 1500\nedit waypoint-add 1500 1300\nedit waypoint-add 700 1500\n'
shot workbench-training 'panel training\ntrain maps/thesis/medium_1.json maps/thesis/medium_2.json episodes=6000 runs=4\nwait-training\n'
shot workbench-grid 'map maps/thesis/medium_1.json\ngrid-step 4\n'
shot workbench-compare 'panel training\nevaluate assets/policies/default.json on maps/thesis/medium_1.json maps/thesis/medium_2.json maps/thesis/medium_3.json maps/thesis/medium_4.json maps/thesis/large_1.json\n'
