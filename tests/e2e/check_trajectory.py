#!/usr/bin/python3
"""Checks a trajectory served for a new start/goal against the same skill's trajectory for its own
start and goal (the demo reproduced): it ends within 1 mm of its goal, its orientation profile is
the demo's (replayed: the same quaternion at the same time, within 0.01 deg) and so is its grasp
timing (the gripper channel closes and opens at the same times), and it arrives on time: within
the goal tolerance by 1.05 tau (tau the demo's duration; settling is cut at 1.1 tau anyway). Prints one line: "ok: ..." or "bad: ...".

Usage: check_trajectory.py NEW.json OWN.json GOAL_X,GOAL_Y,GOAL_Z TAU"""
import json
import math
import sys

new, own = (json.load(open(p)) for p in sys.argv[1:3])
goal = [float(v) for v in sys.argv[3].split(",")]
tau = float(sys.argv[4])


def angle_deg(a, b):
    dot = abs(sum(x * y for x, y in zip(a, b)))
    return math.degrees(2 * math.acos(min(1.0, dot)))


def switches(traj):
    g = traj["gripper"]
    return [round(traj["t"][i], 6) for i in range(1, len(g)) if (g[i] > 0.5) != (g[i - 1] > 0.5)]


problems = []
end = new["position"][-1]
miss = math.dist(end, goal)
if miss > 1e-3:
    problems.append(f"ends {miss * 1e3:.2f} mm from its goal")
common = min(len(new["t"]), len(own["t"]))
worst = max(angle_deg(new["orientation"][i], own["orientation"][i]) for i in range(common))
if worst > 0.01:
    problems.append(f"orientation differs from the demo's by up to {worst:.3f} deg")
if switches(new) != switches(own) or len(switches(new)) != 2:
    problems.append(f"grasp timing {switches(new)} vs the demo's {switches(own)}")
# Settling stops at 1.1 tau whatever happens: on time means within the tolerance well before;
# within the Panda's limits as asked (not time-scaled), the eased ends adding their seconds.
scaling = new.get("time_scaling", {})
if scaling.get("factor", 1) != 1 or not new.get("feasibility", {}).get("within_limits", True):
    problems.append(f"not within the robot's limits as asked: {scaling}")
tau += scaling.get("eased_start", 0) + scaling.get("eased_end", 0)
if new["t"][-1] > 1.05 * tau or not new["reached_goal"]:
    problems.append(f"lasts {new['t'][-1]:.2f} s for tau {tau:.2f} s, reached_goal {new['reached_goal']} "
                    f"(on time: within tolerance by 1.05 tau)")
if problems:
    print("bad: " + "; ".join(problems))
else:
    print(f"ok: ends {miss * 1e3:.3f} mm from its goal, the demo's orientation profile (max {worst:.4f} deg) "
          f"and grasp timing (close/open at {switches(new)} s), {new['t'][-1]:.2f} s for tau {tau:.2f} s")
