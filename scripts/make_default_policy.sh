#!/usr/bin/env bash
# Regenerates assets/policies/default.json, the policy that sim, robot and the workbench (eurosim gui) play with on
# the 2015 field: SARSA(lambda) on the shipped field map itself, at the level of GOAP actions, with real travel
# times (the match engine), the field features and one value head per field action type. The match length
# alternates 90 s, 30 s and 60 s so that the policy also learns to deliver what it holds in a short match.
# Deterministic (seed 1): the same build gives the same bytes (tests/core/FieldPolicyTest.cpp pins its hash).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${EUROSIM_BIN:-build/app/eurosim}
"$bin" train --map maps/eurobot2015.json --opponent static --duration 90 --duration 30 --duration 60 \
  --episodes 10000 --seed 1 -o assets/policies/default.json
