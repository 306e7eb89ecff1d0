#!/usr/bin/env python3
"""Regenerates tests/data/bad_maps/: one malformed map per file, each derived from a small valid map, and
expected.json, which names for every file the JSON path (or byte offset) and the message the loader must
report. Run from this folder: python3 make_bad_maps.py"""
import copy
import json
import os

FIELD = {
    "format": "eurosim-map", "version": 1, "name": "tiny_field", "kind": "field", "rules": "eurobot2015",
    "field": {"width_mm": 3000, "height_mm": 2000},
    "obstacles": [{"id": "stairs", "shape": {"type": "rect", "x_min_mm": 967, "y_min_mm": 0,
                                             "x_max_mm": 2033, "y_max_mm": 580}}],
    "zones": [
        {"id": "start.yellow", "team": "yellow", "roles": ["starting_area", "building_area"], "forbidden_to": "green",
         "shapes": [{"type": "rect", "x_min_mm": 0, "y_min_mm": 778, "x_max_mm": 400, "y_max_mm": 1222}]},
        {"id": "start.green", "team": "green", "roles": ["starting_area", "building_area"], "forbidden_to": "yellow",
         "shapes": [{"type": "rect", "x_min_mm": 2600, "y_min_mm": 778, "x_max_mm": 3000, "y_max_mm": 1222}]},
    ],
    "elements": [
        {"id": "stand.yellow.1", "type": "stand", "team": "yellow", "x_mm": 850, "y_mm": 200},
        {"id": "stand.green.1", "type": "stand", "team": "green", "x_mm": 2150, "y_mm": 200},
        {"id": "cup.1", "type": "cup", "team": "common", "x_mm": 1500, "y_mm": 1650, "popcorn": 4},
    ],
    "robots": [{"id": "main", "team": "yellow", "start": {"x_mm": 250, "y_mm": 1000, "theta_rad": 0},
                "radius_mm": 150}],
}

GRID = {
    "format": "eurosim-map", "version": 1, "name": "tiny_grid", "kind": "grid", "rules": "thesis-grid",
    "grid": {"width_cells": 10, "height_cells": 10, "capacity": 5, "blocked": [[5, 5]]},
    "start_cell": [0, 0], "boxes": [[3, 3], [7, 2]], "stands": [[9, 9]],
}

cases = []  # (file, mutate or raw text, where, what)


def case(name, base, mutate, where, what):
    m = copy.deepcopy(base)
    mutate(m)
    cases.append((name, json.dumps(m, indent=2) + "\n", where, what))


def raw(name, text, where, what):
    cases.append((name, text, where, what))


def el(i, **kv):
    return lambda m: m["elements"][i].update(kv)


raw("not_json.json", "{ this is not json }\n", "byte 3", "invalid JSON")
raw("truncated.json", json.dumps(FIELD, indent=2)[:300], "byte 300", "invalid JSON")
raw("empty.json", "", "byte 0", "invalid JSON")
raw("root_array.json", "[1, 2, 3]\n", "", "expected an object, got an array")
raw("huge_number.json", json.dumps(FIELD).replace('"x_mm": 850', '"x_mm": 1e400'), "byte 791", "number overflow")
raw("duplicate_key.json", json.dumps(FIELD, indent=2).replace('"name": "tiny_field",',
    '"name": "tiny_field",\n  "name": "again",'), "name", "duplicate key")
case("wrong_format.json", FIELD, lambda m: m.update(format="eurosim-policy"), "format", 'expected "eurosim-map"')
case("wrong_version.json", FIELD, lambda m: m.update(version=2), "version", "unsupported map version 2")
case("missing_name.json", FIELD, lambda m: m.pop("name"), "name", "missing required key")
case("missing_kind.json", FIELD, lambda m: m.pop("kind"), "kind", "missing required key")
case("unknown_root_key.json", FIELD, lambda m: m.update(colour="blue"), "colour", "unknown key")
case("unknown_element_key.json", FIELD, el(0, colour="blue"), "elements[0].colour", "unknown key")
case("negative_x.json", FIELD, el(0, x_mm=-12), "elements[0].x_mm", "expected a number in [0, 3000], got -12")
case("x_as_string.json", FIELD, el(0, x_mm="850"), "elements[0].x_mm", 'expected a number in [0, 3000], got "850"')
case("missing_y.json", FIELD, lambda m: m["elements"][1].pop("y_mm"), "elements[1].y_mm", "missing required key")
case("bad_element_type.json", FIELD, el(0, type="tower"), "elements[0].type", 'expected one of stand, cup')
case("bad_team.json", FIELD, el(1, team="red"), "elements[1].team", 'got "red"')
case("duplicate_id.json", FIELD, el(1, id="stand.yellow.1"), "elements[1].id", 'duplicate id "stand.yellow.1"')
case("element_in_obstacle.json", FIELD, el(0, x_mm=1200, y_mm=300), "elements[0]", 'inside obstacle "stairs"')
case("elements_overlap.json", FIELD, el(2, x_mm=870, y_mm=230), "elements[2]", "overlaps elements[0]")
case("popcorn_on_stand.json", FIELD, el(0, popcorn=3), "elements[0].popcorn", "holds no popcorn")
case("held_by_unknown.json", FIELD, el(0, held_by="ghost"), "elements[0].held_by", 'no robot is called "ghost"')
case("negative_width.json", FIELD, lambda m: m["field"].update(width_mm=-5), "field.width_mm",
     "expected a number in [1, 100000], got -5")
case("inverted_rect.json", FIELD, lambda m: m["obstacles"][0]["shape"].update(x_max_mm=900),
     "obstacles[0].shape.x_max_mm", "expected x_max_mm > x_min_mm")
case("self_intersecting_polygon.json", FIELD, lambda m: m["obstacles"].append(
    {"id": "bowtie", "shape": {"type": "polygon", "points_mm": [[1000, 1000], [1200, 1200], [1200, 1000], [1000, 1200]]}}),
    "obstacles[1].shape.points_mm", "cross each other")
case("zone_outside_field.json", FIELD, lambda m: m["zones"][0]["shapes"].append(
    {"type": "disc", "x_mm": 100, "y_mm": 1000, "radius_mm": 300}), "zones[0].shapes[1]", "outside the field")
case("robot_in_obstacle.json", FIELD, lambda m: m["robots"][0]["start"].update(x_mm=1100, y_mm=650),
     "robots[0].start", 'overlaps obstacle "stairs"')
case("robot_in_forbidden_zone.json", FIELD, lambda m: m["robots"][0]["start"].update(x_mm=2800),
     "robots[0].start", "forbidden to yellow")
case("bad_theta.json", FIELD, lambda m: m["robots"][0]["start"].update(theta_rad=100),
     "robots[0].start.theta_rad", "expected a number in")
case("no_robots.json", FIELD, lambda m: m.update(robots=[]), "robots", "at least one robot")


def enclose(m):
    # A closed ring of walls around the robot's start: nothing can be reached from it.
    walls = [(50, 650, 650, 700), (50, 1300, 650, 1350), (600, 650, 650, 1350), (0, 0, 1, 1)]
    for i, (x0, y0, x1, y1) in enumerate(walls[:3]):
        m["obstacles"].append({"id": f"wall.{i}", "shape": {"type": "rect", "x_min_mm": x0, "y_min_mm": y0,
                                                            "x_max_mm": x1, "y_max_mm": y1}})
    m["robots"][0]["start"].update(x_mm=300, y_mm=1000)
    m["zones"][0]["shapes"][0].update(x_min_mm=0, x_max_mm=40)


case("unreachable_start.json", FIELD, enclose, "robots[0].start", "unreachable start")


def caps(**kv):
    return lambda m: m["robots"][0].update(capabilities=kv)


def carpets_held(n):
    def mutate(m):
        for i in range(n):
            m["elements"].append({"id": "carpet.yellow.%d" % (i + 1), "type": "carpet", "team": "yellow",
                                  "x_mm": 250, "y_mm": 1000, "held_by": "main"})
        m["robots"][0]["capabilities"] = {"carpets": 3}
    return mutate


case("caps_zero_capacity.json", FIELD, caps(stand_capacity=0), "robots[0].capabilities.stand_capacity",
     "expected an integer in [1, 8], got 0")
case("caps_fractional_capacity.json", FIELD, caps(stand_capacity=2.5), "robots[0].capabilities.stand_capacity",
     "expected an integer in [1, 8], got 2.5")
case("caps_two_cups.json", FIELD, caps(cups=2), "robots[0].capabilities.cups", "expected an integer in [0, 1], got 2")
case("caps_bulb_not_bool.json", FIELD, caps(bulb="yes"), "robots[0].capabilities.bulb", "expected true or false")
case("caps_unknown_key.json", FIELD, caps(jetpack=True), "robots[0].capabilities.jetpack", "unknown key")
case("caps_more_carpets_than_held.json", FIELD, carpets_held(2), "robots[0].capabilities.carpets",
     'expected at most the carpet elements the map preloads on "main" (2), got 3')
case("caps_cup_too_small.json", FIELD, caps(cup_capacity_popcorn=3), "robots[0].capabilities.cup_capacity_popcorn",
     "a cup of this map holds 4 popcorn, more than the robot's cup takes (3)")
case("caps_not_object.json", FIELD, lambda m: m["robots"][0].update(capabilities=[4]), "robots[0].capabilities",
     "expected an object")
case("grid_box_on_blocked.json", GRID, lambda m: m["boxes"].append([5, 5]), "boxes[2]", "already taken by grid.blocked[0]")
case("grid_cell_out_of_range.json", GRID, lambda m: m["boxes"].append([10, 3]), "boxes[2][0]",
     "expected an integer in [0, 9], got 10")
case("grid_unreachable_box.json", GRID, lambda m: m["grid"].update(blocked=[[8, 0], [8, 1], [9, 1]]) or m["boxes"].append([9, 0]),
     "boxes[2]", "cannot be reached from the start (0, 0)")
case("grid_with_field_key.json", GRID, lambda m: m.update(elements=[]), "elements", "not allowed in a grid map")
case("grid_no_stands.json", GRID, lambda m: m.update(stands=[]), "stands", "at least one stand")
case("grid_carried_over_capacity.json", GRID, lambda m: m.update(carried_boxes=6), "carried_boxes",
     "expected an integer in [0, 5], got 6")
case("grid_cell_not_pair.json", GRID, lambda m: m.update(start_cell=[1, 2, 3]), "start_cell", "expected a cell [x, y]")

os.makedirs("bad_maps", exist_ok=True)
for f in os.listdir("bad_maps"):
    os.remove(os.path.join("bad_maps", f))
expected = {}
for name, text, where, what in cases:
    with open(os.path.join("bad_maps", name), "w") as out:
        out.write(text)
    expected[name] = {"where": where, "what": what}
with open("bad_maps_expected.json", "w") as out:
    json.dump(expected, out, indent=2, sort_keys=True)
    out.write("\n")
with open("tiny_field.json", "w") as out:
    out.write(json.dumps(FIELD, indent=2) + "\n")
with open("tiny_grid.json", "w") as out:
    out.write(json.dumps(GRID, indent=2) + "\n")
print(len(cases), "bad maps")
