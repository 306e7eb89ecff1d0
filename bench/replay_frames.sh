#!/usr/bin/env bash
# Issue 21's acceptance bench: decoding and plotting 100,000 recorded frames keeps the workbench's frame p99
# within 2 ms of a tiny recording. Makes a long match record (matches of `eurosim sim --record`, seeds 1, 2,
# ..., one after another on one clock, cut at 100,000 frames) and a tiny one (its first 20 s); then,
# RUNS times and alternating, opens each in the workbench's replay with three signals plotted and the replay
# playing at 1x from 5 s (the FRAMES frames play 5 s to 5 + FRAMES/60 s of both), and measures FRAMES frames with `eurosim gui --frame-stats` (same window size, same script).
# Prints each run's p50/p99 and the p99 difference long - tiny per run. Needs a display (xvfb-run -a).
#
#   bench/replay_frames.sh [BUILD_DIR] [RUNS] [FRAMES]     (defaults: build 3 600)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
runs=${2:-3}
frames=${3:-600}
eurosim=$build/app/eurosim
[[ -x $eurosim ]] || { echo "no $eurosim: build the eurosim target first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# 1. The long record: whole matches appended until 100,000 frame lines, each match's times shifted to
#    start one tick after the previous match ended.
long=$tmp/long.jsonl
tiny=$tmp/tiny.jsonl
seed=1
lines=0
while ((lines < 100000)); do
  "$eurosim" sim --seed "$seed" --record "$tmp/m$seed.jsonl" >/dev/null
  lines=$((lines + $(wc -l <"$tmp/m$seed.jsonl") - 1))
  seed=$((seed + 1))
done
python3 - "$tmp" "$((seed - 1))" "$long" "$tiny" <<'EOF'
import json, sys
folder, matches, long_path, tiny_path = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
out, header, offset = [], None, 0.0
for k in range(1, matches + 1):
    with open(f"{folder}/m{k}.jsonl") as f:
        rows = f.read().splitlines()
    header = header or rows[0]
    last = offset
    for row in rows[1:]:
        line = json.loads(row)
        line["t"] += offset
        last = max(last, line["t"])
        out.append(json.dumps(line, separators=(",", ":")))
    offset = last + 0.06
with open(long_path, "w") as f:
    f.write("\n".join([header] + out[:100000]) + "\n")
with open(tiny_path, "w") as f:
    f.write("\n".join([header] + [row for row in out if json.loads(row)["t"] < 20.0]) + "\n")
EOF
echo "== long record: $(($(wc -l <"$long") - 1)) frames from $((seed - 1)) matches; tiny: $(($(wc -l <"$tiny") - 1)) frames"
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"

# 2. The same script on both: three signals, cursor at 5 s, playing at 1x.
script() {
  printf 'replay %s\npanel live\nreplay-signals pose[main].x_mm,pose[main].y_mm,sensors[main].front_mm\nreplay-seek 5\nreplay-playing on\n' "$1"
}
script "$long" >"$tmp/long.script"
script "$tiny" >"$tmp/tiny.script"
p99() { sed -n 's/^workbench frame: .*p99 \([0-9.]*\) ms.*/\1/p'; }
p50() { sed -n 's/^workbench frame: p50 \([0-9.]*\) ms.*/\1/p'; }
for ((run = 1; run <= runs; ++run)); do
  for which in tiny long; do
    "$eurosim" gui --size 1280x1100 --frame-stats "$frames" --script "$tmp/$which.script" >"$tmp/$which.out"
  done
  t50=$(p50 <"$tmp/tiny.out") t99=$(p99 <"$tmp/tiny.out") l50=$(p50 <"$tmp/long.out") l99=$(p99 <"$tmp/long.out")
  printf 'run %d: tiny p50 %s p99 %s ms | 100,000 frames p50 %s p99 %s ms | p99 difference %s ms\n' "$run" "$t50" "$t99" \
    "$l50" "$l99" "$(echo "$l99 - $t99" | bc -l | sed 's/^\./0./; s/^-\./-0./')"
done
