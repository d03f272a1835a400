#!/usr/bin/python3
"""512 trajectory requests (4 s at 100 Hz) of bench/pick for random start/goal pairs, one target
per line, the same every run (seed 1). With OBSTACLES (a count, 1 to 5) each request names that
many obstacles (docs/obstacles.md): a cup under the middle of its carry, then spheres, a box and
a cylinder beside the path; obstacles_policy=best_effort, so every reply is a trajectory (its
obstacles member says whether every margin was kept). With SPREAD=1 in the environment each asks
for its spread (spread=1); with VIA=1, for a via-point at mid-movement 15 cm above the middle of its start and goal (near the carry's top,
where the mean passes within a few cm; a version learned from several demos: bench/learn_from_variants.py).
Usage: write_targets.py FILE [OBSTACLES]"""
import json, os, random, sys, urllib.parse
random.seed(1)
count = int(sys.argv[2]) if len(sys.argv) > 2 else 0
spread = os.environ.get("SPREAD", "") == "1"
via = os.environ.get("VIA", "") == "1"


def obstacles(s, g):
    mid = [(a + b) / 2 for a, b in zip(s, g)]
    top = mid[2] - 0.02
    every = [{"name": "cup", "shape": "cylinder", "position": [mid[0], mid[1], top / 2], "radius": 0.04, "height": top},
             {"shape": "sphere", "position": [mid[0] + 0.25, mid[1], mid[2]], "radius": 0.05},
             {"shape": "box", "position": [mid[0] - 0.25, mid[1], 0.1], "size": [0.1, 0.2, 0.2], "yaw": 0.3},
             {"shape": "sphere", "position": [g[0], g[1] + 0.2, g[2] + 0.1], "radius": 0.04, "margin": 0.01},
             {"shape": "cylinder", "position": [s[0] + 0.2, s[1], 0.1], "radius": 0.05, "height": 0.2}]
    return every[:count]


with open(sys.argv[1], "w") as f:
    for _ in range(512):
        s = [random.uniform(0.35, 0.55), random.uniform(-0.35, -0.25), random.uniform(0.2, 0.3)]
        g = [random.uniform(0.45, 0.55), random.uniform(0.1, 0.3), random.uniform(0.28, 0.34)]
        fmt = lambda p: ",".join(f"{v:.4f}" for v in p)
        extra = ""
        if count:
            extra = "&obstacles_policy=best_effort&obstacles=" + urllib.parse.quote(json.dumps(obstacles(s, g), separators=(",", ":")))
        if spread:
            extra += "&spread=1"
        if via:
            extra += "&via=2," + fmt([(a + b) / 2 for a, b in zip(s, g)][:2] + [max(s[2], g[2]) + 0.15])
        f.write(f"/v1/libraries/bench/skills/pick/trajectory?start={fmt(s)}&goal={fmt(g)}&duration=4&dt=0.01&continue_past_tau=false{extra}\n")
