#!/usr/bin/env python3
"""Trains ActionStates policies (10 seeds x 30,000 episodes) on the thesis maps and prints a Markdown table
beside the optimum, the greedy baseline and the thesis's tables 5.3/5.4. Usage:
  python3 scripts/policy_table.py [EUROSIM] > docs/results/policy-table.md"""
import json, os, subprocess, sys, tempfile

eurosim = sys.argv[1] if len(sys.argv) > 1 else "build/app/eurosim"
maps = ["small_1", "small_2", "medium_1", "medium_2", "medium_3", "medium_4", "large_1", "large_2"]
thesis = {"small_1": (100, 111), "small_2": (117, 117), "medium_1": (143, 176), "medium_2": (161, 175),
          "large_1": (523, 610), "large_2": (444, 482)}  # ActionStates avg and max, tables 5.3 / 5.4
configs = [("thesis: single weights, normal (0.1/0.6/0.05)", ["--weights", "single", "--params", "normal"]),
           ("EuroSim: per-action weights, tuned (0.02/0.99/0.1)", ["--weights", "per-action", "--params", "tuned"])]

def run(args):
    return subprocess.run([eurosim] + args, check=True, capture_output=True, text=True).stdout

tmp = tempfile.mkdtemp()
print("| map | optimum Pf (or best / bound) | greedy | config | mean of 10 | best of 10 | mean / optimum | thesis avg / max |")
print("|---|---|---|---|---|---|---|---|")
for m in maps:
    path = f"maps/thesis/{m}.json"
    opt = json.loads(run(["solve", "--map", path, "--json"]))
    greedy = json.loads(run(["solve", "--map", path, "--method", "greedy", "--json"]))
    opt_text = f"{opt['score']:g}" if opt["status"] == "optimal" else f"{opt['score']:g} / ≤ {opt['upper_bound']:g}"
    for name, flags in configs:
        out = os.path.join(tmp, f"{m}.json")
        run(["train", "--map", path, "--features", "ActionStates", "--episodes", "30000", "--runs", "10",
             "--seed", "1", "-o", out] + flags)
        pfs = []
        for r in range(10):
            ev = json.loads(run(["eval", "--policy", os.path.join(tmp, f"{m}.run{r}.json"), "--map", path, "--json"]))
            pfs.append(ev[0]["pf"])
        mean = sum(pfs) / len(pfs)
        t = thesis.get(m)
        print(f"| {m} | {opt_text} | {greedy['score']:g} | {name} | {mean:.1f} | {max(pfs):g} | "
              f"{100 * mean / opt['score']:.1f}% | {f'{t[0]} / {t[1]}' if t else '–'} |", flush=True)
