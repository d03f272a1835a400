#!/usr/bin/python3
"""512 trajectory requests (4 s at 100 Hz) of bench/pick for random start/goal pairs, one target
per line, the same every run (seed 1). Usage: write_targets.py FILE"""
import random, sys
random.seed(1)
with open(sys.argv[1], "w") as f:
    for _ in range(512):
        s = [random.uniform(0.35, 0.55), random.uniform(-0.35, -0.25), random.uniform(0.2, 0.3)]
        g = [random.uniform(0.45, 0.55), random.uniform(0.1, 0.3), random.uniform(0.28, 0.34)]
        fmt = lambda p: ",".join(f"{v:.4f}" for v in p)
        f.write(f"/v1/libraries/bench/skills/pick/trajectory?start={fmt(s)}&goal={fmt(g)}&duration=4&dt=0.01&continue_past_tau=false\n")
