#!/usr/bin/python3
"""mimic learn with several demonstrations (docs/promp.md): five variations of the example
demonstration (known by construction: each slower or faster, its start moved, a sideways bump at
mid-path) learn one skill whose report names them all and no outlier; a sixth on another path (2 dm
higher at mid-path) is named an outlier on stderr and in the report, and --exclude-outliers learns
without it; the skill written rolls out as any skill does; a one-demo --report is refused in one line.

Usage: learn_together_test.py MIMIC EXAMPLE_CSV"""
import json
import math
import pathlib
import subprocess
import sys
import tempfile

mimic, example = sys.argv[1], pathlib.Path(sys.argv[2])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run([mimic, *map(str, args)], capture_output=True, text=True, timeout=120)


rows = [line.split(",") for line in example.read_text().splitlines() if line and line[0].isdigit()]
base = [[float(v) for v in r] for r in rows]
duration = base[-1][0]


def variant(path, speed, start_dx, bump, lift=0.0):
    """The example at `speed` (its time divided), its start moved by start_dx metres in x (fading out
    linearly), `bump` metres in y and `lift` in z at mid-path (a raised cosine over the middle half)."""
    out = ["t,x,y,z,qw,qx,qy,qz,grip"]
    for r in base:
        u = r[0] / duration
        w = 0.5 * (1 + math.cos(2 * math.pi * (u - 0.5) / 0.5)) if 0.25 <= u <= 0.75 else 0.0
        x, y, z = r[1] + start_dx * (1 - u), r[2] + bump * w, r[3] + lift * w
        out.append(",".join(f"{v:.6f}" for v in [r[0] / speed, x, y, z, *r[4:8], r[8]]))
    path.write_text("\n".join(out) + "\n")


with tempfile.TemporaryDirectory(prefix="mimic-learn-together-") as tmp:
    tmp = pathlib.Path(tmp)
    demos = []
    for i, (speed, dx, bump) in enumerate([(1.0, 0.0, 0.0), (0.9, 0.01, 0.02), (1.1, -0.01, -0.02), (0.95, 0.02, 0.01), (1.05, -0.02, -0.01)]):
        demos.append(tmp / f"d{i + 1}.csv")
        variant(demos[-1], speed, dx, bump)
    skill, report = tmp / "skill.json", tmp / "report.json"
    r = run("learn", *demos, "-o", skill, "--report", report)
    check(r.returncode == 0, f"five demonstrations learn one skill ({r.stderr.strip()[-300:]})")
    rep = json.loads(report.read_text()) if report.exists() else {}
    q = rep.get("quality", {})
    check(q.get("demos") == 5 and q.get("used") == 5 and not any(d["outlier"] for d in q.get("per_demo", [])),
          f"the report names five demonstrations, all used, no outlier ({q.get('demos')}, {q.get('used')})")
    check(q.get("spread", {}).get("middle", {}).get("position", 0) > 0.005 and "loo_rmse" in q and q.get("alignment_cost", -1) >= 0,
          "the report has the spread at mid-path, the leave-one-out error and the alignment cost")
    check(len(rep.get("grasp", {}).get("changes", [])) >= 1, "the report has the grasp schedule learned")
    doc = json.loads(skill.read_text()) if skill.exists() else {}
    check(abs(doc.get("tau", 0) - duration * sum(1 / s for s in (1.0, 0.9, 1.1, 0.95, 1.05)) / 5) < 1e-3,
          f"the skill lasts the demonstrations' mean duration ({doc.get('tau')})")
    traj = tmp / "traj.json"
    r = run("rollout", skill, "--start", "0.45,-0.3,0.2", "--goal", "0.55,0.2,0.15", "-o", traj)
    check(r.returncode == 0 and traj.exists(), f"the skill rolls out as any skill ({r.stderr.strip()[-200:]})")

    corrupted = tmp / "d6.csv"
    variant(corrupted, 1.0, 0.0, 0.0, lift=0.2)
    r = run("learn", *demos, corrupted, "-o", skill, "--report", report)
    rep = json.loads(report.read_text()) if report.exists() else {}
    per = rep.get("quality", {}).get("per_demo", [])
    check(r.returncode == 0 and len(per) == 6 and per[5]["outlier"] and not any(d["outlier"] for d in per[:5]),
          f"a sixth on another path is flagged, the five are not ({[round(d['outlier_distance'], 2) for d in per]})")
    check("outlier: demonstration 6" in r.stderr and "spreads" in r.stderr, f"stderr names the outlier and why ({r.stderr.strip()[-300:]})")
    r = run("learn", *demos, corrupted, "-o", skill, "--report", report, "--exclude-outliers")
    rep = json.loads(report.read_text()) if report.exists() else {}
    q = rep.get("quality", {})
    check(r.returncode == 0 and q.get("demos") == 6 and q.get("used") == 5 and not q["per_demo"][5]["used"],
          f"--exclude-outliers learns from the five ({q.get('demos')}, {q.get('used')})")

    before = skill.read_bytes()
    r = run("learn", demos[0], "-o", skill, "--report", report)
    lines = r.stderr.strip().splitlines()
    check(r.returncode != 0 and len(lines) == 1 and "--report" in lines[0] and skill.read_bytes() == before,
          f"--report with one demonstration is refused in one line, nothing written ({r.stderr.strip()})")
    r = run("learn", demos[0], demos[1], "-o", skill, "--formulation", "original")
    lines = r.stderr.strip().splitlines()
    check(r.returncode != 0 and len(lines) == 1 and "formulation" in lines[0], f"another formulation is refused naming it ({r.stderr.strip()})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
