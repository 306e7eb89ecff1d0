#!/usr/bin/env bash
# Regenerates the seed corpora of the fuzz targets (tests/fuzz/corpus/TARGET/) from the real files and
# messages: every map of the repository and the malformed test maps, trained policies, a match record and
# its telemetry messages, the MotorController commands and replies of docs/telemetry.md, experiment job
# files. Usage: scripts/make_fuzz_corpus.sh [EUROSIM]
set -euo pipefail
cd "$(dirname "$0")/.."
eurosim=${1:-build/app/eurosim}
out=tests/fuzz/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -rf "$out"
mkdir -p "$out"/{map,policy,recording,telemetry,command,job,state}

# Maps: the real field, the thesis maps, the malformed maps of the map tests.
cp maps/eurobot2015.json "$out/map/eurobot2015.json"
for f in maps/thesis/*.json; do cp "$f" "$out/map/thesis_$(basename "$f")"; done
for f in tests/data/bad_maps/*.json; do cp "$f" "$out/map/bad_$(basename "$f")"; done
cp tests/data/tiny_field.json tests/data/tiny_grid.json "$out/map/"

# Policies: the shipped one and short trainings of each weights mode and feature family.
cp assets/policies/default.json "$out/policy/default.json"
train() { "$eurosim" train --episodes 200 --seed 3 "$@" >/dev/null 2>&1; }
train --map maps/thesis/small_1.json -o "$out/policy/single_actionstates.json"
train --map maps/thesis/small_1.json --weights per-action --params multi --features NoPosition+Time -o "$out/policy/per_action_time.json"
train --map maps/thesis/opponent_1_1.json --features ActionStates+StaticThreat+Opponent -o "$out/policy/threat.json"
train --map maps/thesis/small_1.json --approximator neural --hidden 6x4 --weights per-action --params stable-neural --features NoPosition+Stand+Rollout --select-every 50 --lambda 0.5 --traces accumulating -o "$out/policy/neural.json"

# A match record (first lines) and the telemetry messages in it, as TOPIC\0PAYLOAD\0TIMESTAMP.
"$eurosim" sim --opponent rival --seed 2 --record "$tmp/match.jsonl" >/dev/null
head -n 40 "$tmp/match.jsonl" > "$out/recording/match_record.jsonl"
head -n 12 "$tmp/match.jsonl" > "$out/recording/match_record_cut.jsonl"
head -n 13 "$tmp/match.jsonl" | tail -n 1 | head -c 60 >> "$out/recording/match_record_cut.jsonl"
python3 - "$tmp/match.jsonl" "$out" <<'PY'
import json, sys
src, out = sys.argv[1], sys.argv[2]
lines = open(src).read().splitlines()
seen = {}
for line in lines[1:]:
    m = json.loads(line)
    topic = m["topic"]
    if seen.get(topic, 0) >= 2:
        continue
    seen[topic] = seen.get(topic, 0) + 1
    data = topic.encode() + b"\0" + json.dumps(m["payload"], separators=(",", ":")).encode() + b"\0" + repr(m["t"]).encode()
    open(f"{out}/telemetry/{topic}_{seen[topic]}", "wb").write(data)
# The topics a simulated match does not send (docs/telemetry.md).
extra = {
    "actuators": {"v": 1, "robot": "main", "gripper_closed": True, "arm_out": False, "angles_rad": {"arm_left": 0.75}},
    "plan": {"v": 1, "robot": "main", "target": "stand.yellow.3", "steps": ["PickStand", "BuildTower"],
             "path_mm": [[300.0, 1000.0], [850.0, 200.0]]},
    "opponent": {"v": 1, "x_mm": 2400.0, "y_mm": 1000.0, "radius_mm": 150.0, "source": "lidar"},
}
for topic, payload in extra.items():
    open(f"{out}/telemetry/{topic}_1", "wb").write(
        topic.encode() + b"\0" + json.dumps(payload, separators=(",", ":")).encode() + b"\0" + b"12.5")
# A live recording in the recording format, built from the same messages.
rec = [json.dumps({"format": "eurosim-recording", "version": 1, "source": "tcp://127.0.0.1:5556",
                   "started": "2026-12-12T10:00:00Z"})]
for i, line in enumerate(lines[1:30]):
    m = json.loads(line)
    rec.append(json.dumps({"rx": 0.01 * i, "topic": m["topic"],
                           "payload": json.dumps(m["payload"], separators=(",", ":")),
                           "ts": repr(m["t"])}))
open(f"{out}/recording/live.jsonl", "w").write("\n".join(rec) + "\n")
PY
"$eurosim" replay "$out/recording/live.jsonl" --summary >/dev/null || {
  echo "the generated live recording does not read back" >&2; exit 1; }

# MotorController requests and replies (docs/telemetry.md).
n=0
while IFS= read -r line; do n=$((n + 1)); printf '%s' "$line" > "$out/command/c$n.json"; done <<'JSON'
{"v":1,"id":7,"cmd":"move_to","x_mm":1200.5,"y_mm":800.0}
{"v":1,"cmd":"rotate_to","theta_rad":1.57}
{"v":1,"cmd":"set_actuator","name":"arm_left","angle_rad":0.75}
{"v":1,"cmd":"stop"}
{"v":1,"id":3,"cmd":"get_state"}
{"v":1,"id":7,"ok":true}
{"v":1,"id":7,"ok":false,"error":"move_to: x_mm: 5000 is outside -500..3500"}
{"v":1,"id":12,"ok":true,"x_mm":1500.0,"y_mm":1000.0,"theta_rad":0.5,"driving":true,"queue_length":2,"actuators":{"arm_left":0.75,"gripper":0.0}}
{"v":2,"cmd":"stop"}
JSON

# Experiment job files.
"$eurosim" experiment run edge-cases --fast --runs 1 --episodes 50 --job 0 --job 3 --out "$tmp/exp" >/dev/null 2>&1
cp "$tmp"/exp/jobs/*.json "$out/job/"

# Mid-game states on small_1 (docs/planner.md).
n=0
while IFS= read -r line; do n=$((n + 1)); printf '%s' "$line" > "$out/state/s$n.json"; done <<'JSON'
{"format": "eurosim-state", "version": 1, "robot_cell": [4, 4], "updates": 10, "carried": 2, "picked": 2, "delivered": 0, "boxes_taken": [0, 1], "stands_closed": []}
{"format": "eurosim-state", "version": 1}
{"format": "eurosim-state", "version": 1, "robot_cell": [4, 40], "boxes_taken": [9]}
{"format": "eurosim-state", "version": 1, "carried": 0, "stands_closed": [0], "updates": 55}
JSON

for t in map policy recording telemetry command job state; do echo "$t: $(ls "$out/$t" | wc -l) seeds"; done
