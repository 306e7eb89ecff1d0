#!/usr/bin/env bash
# Regenerates assets/policies/default.json, the policy the workbench (eurosim gui) opens with: 30,000 episodes of
# SARSA on the four thesis Medium maps with the tuned preset and per-action weights. Deterministic (seed 1).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${EUROSIM_BIN:-build/app/eurosim}
"$bin" train --map maps/thesis/medium_1.json maps/thesis/medium_2.json maps/thesis/medium_3.json maps/thesis/medium_4.json \
  --features ActionStates+Time+StaticThreat --weights per-action --params tuned --episodes 30000 --seed 1 \
  -o assets/policies/default.json
