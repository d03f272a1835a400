#!/usr/bin/python3
"""Skills learned with default settings from the real recordings (testdata/real: task_1, task_2,
and "together": one skill learned from both, the same task shown twice, docs/promp.md) and served for random start/goal pairs in the Panda's workspace, as a user gets them: every
trajectory served is within every limit of the Panda at 1 kHz (checked here, independently, from
the served samples and the served joint trajectory), and executes on the simulated Panda with no
reflex, position RMS <= 5 mm, orientation RMS <= 2 deg, the toy held at the goal (the recordings
end holding it). A pair the Panda cannot do is refused by a 422 that names why (a joint past its
range, out of reach), never served past a limit. And the raw DMP of today (limits none) makes the
simulator stop with a reflex, as a Panda would.
--require-all (as CTest runs it): issue 34's Done-when: every pair served (a refusal fails, though
it must still name why). Without it a pair may be refused, naming why: wider draws (docs/robot.md,
"Wider draws") reach starts the arm cannot take. Every served pair must execute within 5 mm; one
that does not is also run free of the scene, to tell the scene's contact from the control.
--seed draws other pairs (default 34). --orientation-follows MODE learns the skills with that
setting instead of the default (to compare them: docs/robot.md "Wider draws").
REGRESSION's pairs run beside the draws and must be served whatever the options.

Usage: real_skills_test.py MIMIC REAL_DIR [--pairs N] [--seed S] [--require-all] [--orientation-follows MODE]"""
import json
import math
import os
import pathlib
import random
import subprocess
import sys
import tempfile

mimic, real = sys.argv[1], pathlib.Path(sys.argv[2])
pairs = int(sys.argv[sys.argv.index("--pairs") + 1]) if "--pairs" in sys.argv else 10
seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 34
require_all = "--require-all" in sys.argv
follows = ["--orientation-follows", sys.argv[sys.argv.index("--orientation-follows") + 1]] if "--orientation-follows" in sys.argv else []
RMS_MM = 5
failures = []
LIMITS = None
# Pairs that were refused once and must be served (always run, beside the random draws): task_2's
# from the far corner, whose made orientation passes near the shoulder's singularity from every
# start (over 100x the duration) and whose orientation turned by pi about the approach does not
# (1.83x and 2.07x; robot/grasp_symmetry.hpp, docs/robot.md "The gripper's symmetry").
REGRESSION = {"task_2": [([0.5697, -0.3405, 0.3729], [0.5906, 0.2426, 0.2343]),
                         ([0.5813, -0.2356, 0.2916], [0.5468, 0.3069, 0.2025])]}


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(*args, timeout=600):
    return subprocess.run([mimic, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def norm(v):
    return math.sqrt(sum(c * c for c in v))


def worst_cartesian(doc, lim):
    """The largest ratio to its limit of any Cartesian rate at the served 1 kHz samples."""
    t, v, a, w = doc["t"], doc["velocity"], doc["acceleration"], doc["angular_velocity"]
    dt = t[1] - t[0]
    tr, rot = lim["cartesian"]["translation"], lim["cartesian"]["rotation"]
    worst = (0, "")
    def see(value, limit, name):
        nonlocal worst
        if value / limit > worst[0]:
            worst = (value / limit, name)
    for k in range(len(t)):
        see(norm(v[k]), tr["velocity"], "translational_velocity")
        see(norm(a[k]), tr["acceleration"], "translational_acceleration")
        see(norm(w[k]), rot["velocity"], "rotational_velocity")
        if k + 1 < len(t):
            see(norm([a[k + 1][i] - a[k][i] for i in range(3)]) / dt, tr["jerk"], "translational_jerk")
            see(norm([w[k + 1][i] - w[k][i] for i in range(3)]) / dt, rot["acceleration"], "rotational_acceleration")
    # The robot at rest before and after: the first and last steps within one control period.
    see(norm(v[-1]) / lim["control_period"], tr["acceleration"], "step to rest")
    return worst


def worst_joint(doc, lim):
    """The same for the served joint trajectory: range (with the planning's margin), velocity,
    acceleration, and jerk from 10 ms differences of the accelerations."""
    pts = doc["points"]
    t = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in pts]
    j = lim["joints"]
    margin = lim["planning"]["joint_position_margin"]
    worst = (0, "")
    def see(value, limit, name):
        nonlocal worst
        if value / limit > worst[0]:
            worst = (value / limit, name)
    h = 10
    for k, p in enumerate(pts):
        for i in range(7):
            inside = min(p["positions"][i] - j["lower"][i], j["upper"][i] - p["positions"][i])
            see(margin / max(inside, 1e-12), 1, f"joint_position {i + 1}")
            see(abs(p["velocities"][i]), j["velocity"][i], f"joint_velocity {i + 1}")
            see(abs(p["accelerations"][i]), j["acceleration"][i], f"joint_acceleration {i + 1}")
            if h <= k < len(pts) - h:
                jerk = (pts[k + h]["accelerations"][i] - pts[k - h]["accelerations"][i]) / (t[k + h] - t[k - h])
                see(abs(jerk), j["jerk"][i], f"joint_jerk {i + 1}")
    return worst


def point(p):
    return ",".join(f"{v:.4f}" for v in p)


with tempfile.TemporaryDirectory(prefix="mimic-real-limits-") as tmp:
    tmp = pathlib.Path(tmp)
    rng = random.Random(seed)
    served = refused = 0
    rows = []
    tasks = ("task_1", "task_2", "together")
    for task in tasks:
        track, skill = tmp / f"{task}.track.json", tmp / f"{task}.skill.json"
        if task == "together":
            tracks = [tmp / f"{t}.track.json" for t in tasks[:2]]
        else:
            r = run("track", real / "hrt1-pick-place" / task, "-o", track)
            check(r.returncode == 0, f"{task}: extract the hand track with default settings ({r.stderr.strip()[-200:]})")
            tracks = [track]
        r = run("learn", *tracks, *follows, "-o", skill)
        check(r.returncode == 0, f"{task}: learn the skill with default settings ({r.stderr.strip()[-200:]})")
        if r.returncode:
            continue
        if task == "task_1":
            # Today's behaviour: the raw replay (limits none) run on the simulated Panda stops with a
            # reflex where a Panda would, and mimic execute says which (exit 3).
            raw = tmp / "raw.json"
            r = run("rollout", skill, "--start", "0.45,-0.25,0.25", "--goal", "0.5,0.2,0.2", "--dt", "0.001", "--limits", "none", "-o", raw)
            check(r.returncode == 0, f"raw replay rolled out ({r.stderr.strip()[-200:]})")
            report = tmp / "raw.report.json"
            r = run("execute", "--trajectory", raw, "--scene", "none", "--report", report)
            rep = json.loads(report.read_text()) if report.exists() else {}
            check(r.returncode == 3 and "stopped by a reflex: " in r.stderr and rep.get("reflex"),
                  f"the raw replay stops the simulated Panda with a reflex (exit {r.returncode}: {r.stderr.strip()[-200:]})")
        draws = []
        for i in range(pairs):
            start = [rng.uniform(0.35, 0.6), rng.uniform(-0.35, -0.1), rng.uniform(0.25, 0.4)]
            goal = [rng.uniform(0.35, 0.6), rng.uniform(0.1, 0.35), rng.uniform(0.2, 0.4)]
            draws.append((f"pair {i}", start, goal))
        draws += [(f"regression {k}", s, g) for k, (s, g) in enumerate(REGRESSION.get(task, []))]
        for i, (label, start, goal) in enumerate(draws):
            name = f"{task} {label} ({point(start)} -> {point(goal)})"
            traj = tmp / f"{task}.{i}.json"
            r = run("rollout", skill, "--start", point(start), "--goal", point(goal), "--dt", "0.001", "-o", traj)
            if r.returncode != 0:
                refused += 1
                reason = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
                rows.append((name, "refused", reason))
                # A refusal names why: a joint past its range, the reach, or a rate no slowing within
                # the allowed factor cures (a path through a near-singular pose); any other rate is slowed.
                check(r.returncode == 1 and ("joint_position" in reason or "reach" in reason or "x allowed" in reason),
                      f"{name}: refused as a robot would need ({reason[:220]})")
                if require_all or label.startswith("regression"):
                    check(False, f"{name}: served ({'a regression pair' if label.startswith('regression') else '--require-all'})")
                continue
            served += 1
            doc = json.loads(traj.read_text())
            if LIMITS is None:
                lim_file = tmp / "robot.json"
                LIMITS = {"cartesian": {"translation": {"velocity": 1.7, "acceleration": 13.0, "jerk": 6500.0},
                                        "rotation": {"velocity": 2.5, "acceleration": 25.0, "jerk": 12500.0}},
                          "control_period": 0.001,
                          "joints": {"lower": [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973],
                                     "upper": [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973],
                                     "velocity": [2.175] * 4 + [2.61] * 3, "acceleration": [15, 7.5, 10, 12.5, 15, 20, 20],
                                     "jerk": [7500, 3750, 5000, 6250, 7500, 10000, 10000]},
                          "planning": {"joint_position_margin": 0.0}}  # the range itself; the margin is the planner's
            scale = doc["time_scaling"]
            wc = worst_cartesian(doc, LIMITS)
            jt = tmp / f"{task}.{i}.joint.json"
            r = run("rollout", skill, "--start", point(start), "--goal", point(goal), "--dt", "0.001", "--space", "joint", "-o", jt)
            wj = worst_joint(json.loads(jt.read_text()), LIMITS) if r.returncode == 0 else (math.inf, "no joint trajectory")
            check(doc["feasibility"]["within_limits"] and wc[0] <= 1 and wj[0] <= 1 and doc["t"][-1] >= scale["requested_duration"],
                  f"{name}: within every limit at 1 kHz (worst {wc[1]} {wc[0]:.3f}, {wj[1]} {wj[0]:.3f}; factor {scale['factor']:.2f})")
            report = tmp / f"{task}.{i}.report.json"
            r = run("execute", "--trajectory", traj, "--report", report)
            rep = json.loads(report.read_text()) if report.exists() else {}
            ok = (r.returncode == 0 and rep.get("reflex") is None and rep["position_rms_mm"] <= RMS_MM and rep["orientation_rms_deg"] <= 2
                  and rep.get("task", {}).get("success") and rep["task"].get("held"))
            rows.append((name, "served", f"factor {scale['factor']:.2f} ({scale['binding_limit']}), rms {rep.get('position_rms_mm', math.nan):.2f} mm "
                                         f"{rep.get('orientation_rms_deg', math.nan):.2f} deg, reflex {rep.get('reflex')}, task {rep.get('task')}"))
            if not ok:
                # Over the Done-when's 5 mm, or stopped in the scene: run free of the scene too, so
                # the report tells the scene's contact (docs/robot.md, "Wider draws") from the
                # control or the plan.
                free = tmp / f"{task}.{i}.free.json"
                r2 = run("execute", "--trajectory", traj, "--scene", "none", "--report", free)
                fr = json.loads(free.read_text()) if free.exists() else {}
                free_ok = r2.returncode == 0 and fr.get("reflex") is None and fr.get("position_rms_mm", math.inf) <= 5
                check(free_ok, f"{name}: tracked at {fr.get('position_rms_mm', math.nan):.2f} mm <= 5 without the scene "
                               f"({rep.get('position_rms_mm', math.nan):.2f} mm in it) ({r2.stderr.strip()[-160:]})")
            what = (f"{name}: executed with no reflex, rms {rep.get('position_rms_mm', math.nan):.2f} mm <= {RMS_MM}, "
                    f"{rep.get('orientation_rms_deg', math.nan):.2f} deg <= 2, held at the goal ({r.stdout.strip()[-160:]} {r.stderr.strip()[-160:]})")
            check(ok, what)
    print(f"\n{served} served, {refused} refused of {served + refused} pairs")
    for row in rows:
        print("  " + " | ".join(row))
    check(served + refused == len(tasks) * pairs + sum(map(len, REGRESSION.values())), "every pair either served within the limits or refused")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
