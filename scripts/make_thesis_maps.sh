#!/usr/bin/env bash
# Regenerates maps/thesis/: the thesis's map set (table 5.1 presets from fixed seeds, time-limited and
# opponent variants) and the hand-built edge cases A-E of section 5.4.3. Usage: scripts/make_thesis_maps.sh [EUROSIM]
set -euo pipefail
cd "$(dirname "$0")/.."
eurosim=${1:-build/app/eurosim}
out=maps/thesis
mkdir -p "$out"

gen() { "$eurosim" map generate "$@" >/dev/null; }
for i in 1 2; do gen --preset small --seed "$i" --name "small_$i" -o "$out/small_$i.json"; done
for i in 1 2 3 4; do gen --preset medium --seed "$i" --name "medium_$i" -o "$out/medium_$i.json"; done
for i in 1 2; do gen --preset large --seed "$i" --name "large_$i" -o "$out/large_$i.json"; done
# Delivery on time (5.4.1): medium_1 and medium_2 with 70, 120 and 160 updates.
for i in 1 2; do
  for t in 70 120 160; do gen --preset medium --seed "$i" --time-limit "$t" --name "medium_${i}_t$t" -o "$out/medium_${i}_t$t.json"; done
done
# Avoiding the opponent (5.4.2): three maps, each with the robot at two start positions; position 2 is the
# cell point-symmetric to position 1 (or the nearest free cell to it).
for i in 1 2 3; do
  gen --preset medium --seed "$((10 + i))" --opponent --name "opponent_${i}_1" -o "$out/opponent_${i}_1.json"
  python3 - "$out/opponent_${i}_1.json" "$out/opponent_${i}_2.json" "opponent_${i}_2" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
w, h = m["grid"]["width_cells"], m["grid"]["height_cells"]
used = {tuple(c) for c in m["boxes"] + m["stands"] + m["grid"]["blocked"] + [m["opponent"]["cell"]]}
x, y = m["start_cell"]
target = (w - 1 - x, h - 1 - y)
free = sorted(((abs(cx - target[0]) + abs(cy - target[1]), cx, cy) for cx in range(w) for cy in range(h)
               if (cx, cy) not in used))
m["start_cell"] = [free[0][1], free[0][2]]
m["name"] = sys.argv[3]
json.dump(m, open(sys.argv[2], "w"), indent=2)
PY
done

# Edge cases (5.4.3): one map with both a time limit and an opponent, the training map of the single-map
# variants ("a playing field with a medium time limit and an opponent").
gen --preset medium --seed 11 --opponent --time-limit 120 --name opponent_1_1_t120 -o "$out/opponent_1_1_t120.json"

# Edge cases A-D (5.4.3), built by hand on a 10 x 10 grid. Box order = the thesis's letters A, B, C.
cat > "$out/edge_a.json" <<'JSON'
{"format": "eurosim-map", "version": 1, "name": "edge_a", "kind": "grid", "rules": "thesis-grid",
 "description": "Case A: 5 updates left, 3 boxes carried, next to a stand. Delivering now scores 90; picking the box two cells away first runs out of time and scores 0.",
 "grid": {"width_cells": 10, "height_cells": 10, "capacity": 5, "blocked": []},
 "start_cell": [4, 4], "stands": [[5, 4]], "boxes": [[4, 6], [8, 8], [1, 1]],
 "time_limit_updates": 5, "carried_boxes": 3}
JSON
cat > "$out/edge_b.json" <<'JSON'
{"format": "eurosim-map", "version": 1, "name": "edge_b", "kind": "grid", "rules": "thesis-grid",
 "description": "Case B: as A with box B moved next to box A, so that the pair looks attractive; picking either still runs out of time and scores 0, delivering now scores 90.",
 "grid": {"width_cells": 10, "height_cells": 10, "capacity": 5, "blocked": []},
 "start_cell": [4, 4], "stands": [[5, 4]], "boxes": [[4, 7], [4, 6], [8, 8]],
 "time_limit_updates": 5, "carried_boxes": 3}
JSON
cat > "$out/edge_c.json" <<'JSON'
{"format": "eurosim-map", "version": 1, "name": "edge_c", "kind": "grid", "rules": "thesis-grid",
 "description": "Case C: three candidate boxes A, B, C; the nearest, B, is being taken by the opponent (picking it is a crash).",
 "grid": {"width_cells": 10, "height_cells": 10, "capacity": 5, "blocked": []},
 "start_cell": [5, 5], "stands": [[5, 9]], "boxes": [[8, 5], [5, 3], [2, 5]],
 "opponent": {"cell": [5, 2], "threat_distance_cells": 1}}
JSON
cat > "$out/edge_d.json" <<'JSON'
{"format": "eurosim-map", "version": 1, "name": "edge_d", "kind": "grid", "rules": "thesis-grid",
 "description": "Case D: as C with box A moved next to the dangerous box B; A is safe (two cells from the opponent, outside its threat distance).",
 "grid": {"width_cells": 10, "height_cells": 10, "capacity": 5, "blocked": []},
 "start_cell": [5, 5], "stands": [[5, 9]], "boxes": [[6, 3], [5, 3], [2, 5]],
 "opponent": {"cell": [5, 2], "threat_distance_cells": 1}}
JSON
# Case E: the 2015 field on a 30 x 20 grid (100 mm cells): the yellow stands as boxes, the yellow starting
# area and the common building area as stands, the stairs, popcorn machines and green's starting area blocked.
python3 - "$out/edge_e.json" <<'PY'
import json, sys
blocked = [[x, y] for x in range(9, 21) for y in range(0, 6)]
blocked += [[3, 0], [6, 0], [23, 0], [26, 0]]
blocked += [[x, y] for x in range(26, 30) for y in range(8, 12)]
stands_mm = [(90, 200), (850, 100), (850, 200), (870, 1355), (1100, 1770), (1300, 1400), (90, 1750), (90, 1850)]
m = {"format": "eurosim-map", "version": 1, "name": "edge_e", "kind": "grid", "rules": "thesis-grid",
     "description": "Case E: a replica of the Eurobot 2015 task on a 30 x 20 grid (100 mm cells), no opponent, no time limit.",
     "grid": {"width_cells": 30, "height_cells": 20, "capacity": 5, "blocked": blocked},
     "start_cell": [3, 10], "stands": [[1, 10], [15, 19]],
     "boxes": [[x // 100, y // 100] for x, y in stands_mm]}
json.dump(m, open(sys.argv[1], "w"), indent=2)
PY
"$eurosim" map format "$out"/*.json
"$eurosim" map check -q "$out"/*.json
echo "maps/thesis: $(ls "$out" | wc -l) maps"
