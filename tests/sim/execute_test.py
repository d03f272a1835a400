#!/usr/bin/python3
"""mimic execute as a user runs it: the paper's demonstration synthesized and extracted from video,
learned, generalized to the paper's three new start/goal pairs and executed on the simulated
Panda in the paper scene (tracking RMS <= 5 mm, max <= 15 mm, the sponge in the box); the log,
plots, scene and report it writes; a skill fetched from mimicd; and bad input, one line each.

Usage: execute_test.py MIMIC MIMICD SCHEMA_DIR [--sanitized]
--sanitized (a sanitizer build, ~10x slower): learns from the synthesized demo's ground-truth
trajectory instead of its video, and executes one pair."""
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

import jsonschema

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "api"))
from mimicd_harness import Server  # noqa: E402

mimic, mimicd, schema_dir = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
sanitized = "--sanitized" in sys.argv[4:]
PAIRS = [((0.37, -0.34, 0.22), (0.51, 0.11, 0.31)),
         ((0.50, -0.25, 0.21), (0.50, 0.19, 0.30)),
         ((0.55, -0.34, 0.28), (0.50, 0.28, 0.32))]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(*args, timeout=600):
    return subprocess.run([mimic, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def point(p):
    return ",".join(f"{v:g}" for v in p)


store = {}
for path in schema_dir.glob("*.schema.json"):
    s = json.loads(path.read_text())
    store[s["$id"]] = s


def valid(doc, name):
    schema = store[f"https://mimic.invalid/schema/{name}.schema.json"]
    resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
    errors = list(jsonschema.Draft202012Validator(schema, resolver=resolver).iter_errors(doc))
    return not errors, errors[:1]


def one_line_error(r, rc, needle, what):
    lines = r.stderr.strip().splitlines()
    check(r.returncode == rc and len(lines) == 1 and lines[0].startswith("mimic: ") and needle in lines[0],
          f"{what}: exit {rc}, one line naming '{needle}' (got {r.returncode}: {r.stderr.strip()[:200]})")


with tempfile.TemporaryDirectory(prefix="mimic-execute-") as tmp:
    tmp = pathlib.Path(tmp)
    demo = tmp / "demo"
    fps = 5 if sanitized else 10
    r = run("synth", "paper", demo, "--fps", fps, "--depth-noise", 2, "--holes", 0.05, "--tremor", 1, "--seed", 4)
    check(r.returncode == 0, f"synthesize the paper demo ({r.stderr.strip()[:200]})")
    skill = tmp / "skill.json"
    if sanitized:
        # The ground truth's trajectory demo (gripper frame, as a robot executes it).
        (tmp / "demo.csv").write_text((demo / "trajectory.csv").read_text())
        r = run("learn", tmp / "demo.csv", "-o", skill)
    else:
        track = tmp / "track.json"
        # Defaults everywhere: what a user who sets no parameter gets.
        r = run("track", demo, "-o", track)
        check(r.returncode == 0, f"extract the hand track from the video ({r.stderr.strip()[:200]})")
        r = run("learn", track, "-o", skill)
    check(r.returncode == 0, f"learn the skill ({r.stderr.strip()[:200]})")

    reports = {}
    for i, (start, goal) in enumerate(PAIRS[:1] if sanitized else PAIRS):
        traj = tmp / f"pair{i}.json"
        r = run("rollout", skill, "--start", point(start), "--goal", point(goal), "-o", traj)
        check(r.returncode == 0, f"pair {i}: roll out ({r.stderr.strip()[:200]})")
        if r.returncode == 0:
            doc, tau = json.loads(traj.read_text()), json.loads(skill.read_text())["tau"]
            # Settling is cut at 1.1 tau anyway: on time means at the goal well before (and within
            # the Panda's limits as asked: not time-scaled; the eased ends add their seconds).
            scaling = doc["time_scaling"]
            check(scaling["factor"] == 1 and doc["feasibility"]["within_limits"],
                  f"pair {i}: within the Panda's limits as asked ({scaling})")
            tau += scaling["eased_start"] + scaling["eased_end"]
            check(doc["reached_goal"] and doc["t"][-1] <= 1.05 * tau,
                  f"pair {i}: at the goal after {doc['t'][-1]:.2f} s <= 1.05 tau ({1.05 * tau:.2f} s; reached {doc['reached_goal']})")
        files = {k: tmp / f"pair{i}.{k}" for k in ("csv", "svg", "report.json", "scene.json")}
        r = run("execute", "--trajectory", traj, "--log", files["csv"], "--plot", files["svg"],
                "--report", files["report.json"], "--write-scene", files["scene.json"])
        check(r.returncode == 0, f"pair {i}: execute ({r.stdout.strip()} {r.stderr.strip()[:200]})")
        if r.returncode != 0:
            continue
        rep = json.loads(files["report.json"].read_text())
        reports[i] = rep
        print(f"     pair {i}: {r.stdout.strip()}")
        check(valid(rep, "execution_report")[0], f"pair {i}: report matches its schema {valid(rep, 'execution_report')[1]}")
        check(rep["position_rms_mm"] <= 5.0, f"pair {i}: position tracking rms {rep['position_rms_mm']:.2f} <= 5 mm")
        check(rep["position_max_mm"] <= 15.0, f"pair {i}: position tracking max {rep['position_max_mm']:.2f} <= 15 mm")
        check(rep["orientation_max_deg"] <= 5.0, f"pair {i}: orientation max {rep['orientation_max_deg']:.2f} <= 5 deg")
        check(rep["task"]["success"], f"pair {i}: the sponge ends in the box ({rep['task']['payload_final']})")
        check(rep["min_obstacle_distance_mm"] is not None and rep["min_obstacle_distance_mm"] > 0,
              f"pair {i}: the robot never touches an obstacle ({rep['min_obstacle_distance_mm']} mm)")
        check(rep["joint_limit_margin_rad"] > 0.1, f"pair {i}: joint limit margin {rep['joint_limit_margin_rad']:.3f} rad")
        scene = json.loads(files["scene.json"].read_text())
        check(valid(scene, "scene")[0], f"pair {i}: written scene matches its schema {valid(scene, 'scene')[1]}")
        names = {o["name"] for o in scene["objects"]}
        check({"table", "sponge", "cup", "box_floor"} <= names, f"pair {i}: the paper scene's objects ({sorted(names)})")
        sponge = next(o for o in scene["objects"] if o["name"] == "sponge")
        w, x, y, z = sponge["orientation"]
        yaw = math.degrees(2 * math.atan2(z, w)) % 180  # a box is the same turned by 180 deg
        check(abs(yaw - 40) <= 5 and abs(x) < 1e-9 and abs(y) < 1e-9 and sorted(sponge["size"]) == [0.04, 0.06, 0.09],
              f"pair {i}: a 9 x 6 x 4 cm sponge lying at 40 deg yaw (the demo's; {yaw:.1f})")
        floor = next(o for o in scene["objects"] if o["name"] == "box_floor")
        fw, fx, fy, fz = floor["orientation"]
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, 1 - 2 * (fx * fx + fy * fy)))))
        check(abs(tilt - 50) < 1e-6, f"pair {i}: the box floor slopes 50 deg ({tilt:.2f})")
        log = files["csv"].read_text().splitlines()
        header = log[0].split(",")
        expected_rows = (rep["duration_s"] + 0.5 + 1.5) * 100
        check({"x_des", "x", "yaw_des", "yaw", "gripper_des", "finger_width", "payload_x", "tau7"} <= set(header)
              and abs(len(log) - 1 - expected_rows) <= 2, f"pair {i}: CSV log at 100 Hz ({len(log) - 1} rows)")
        svg = files["svg"].read_text()
        check(svg.startswith("<svg") and svg.count("<polyline") == 14 and "yaw [deg]" in svg and "gripper" in svg,
              f"pair {i}: SVG with desired and actual X, Y, Z, yaw, pitch, roll, gripper")
        if i == 0:
            # The paper's Fig. 5: the demonstration beside the generated trajectory, and (from a
            # hand track) its thumb-index distance.
            demo_source = tmp / "demo.csv" if sanitized else tmp / "track.json"
            fig5 = tmp / "fig5.svg"
            r5 = run("execute", "--trajectory", traj, "--plot", fig5, "--demo", demo_source)
            svg5 = fig5.read_text() if r5.returncode == 0 else ""
            panels = 7 * 3 + (0 if sanitized else 1)
            check(svg5.count("<polyline") == panels and "demonstration" in svg5 and "time [s]" in svg5
                  and (sanitized or "thumb-index distance [m]" in svg5),
                  f"pair {i}: --demo draws the demonstration in every panel ({svg5.count('<polyline')} lines; {r5.stderr.strip()[:200]})")
            one_line_error(run("execute", "--trajectory", traj, "--demo", demo_source), 1, "--demo", "--demo without --plot")
        # The same scene read back from its file gives the same run.
        r2 = run("execute", "--trajectory", traj, "--scene", files["scene.json"], "--report", tmp / "again.json")
        again = json.loads((tmp / "again.json").read_text()) if r2.returncode == 0 else {}
        # (Its poses pass through quaternions, not bit for bit, and contacts amplify the last bits.)
        check(r2.returncode == 0 and abs(again["position_rms_mm"] - rep["position_rms_mm"]) < 0.5
              and again["task"]["success"] == rep["task"]["success"], f"pair {i}: the written scene reproduces the run")

    # The paper's law (damping on the absolute velocity, no feed-forward) tracks worse; with no
    # posture term its nullspace drifts, and a Panda's reflex may stop it (exit 3, the report
    # naming the reflex) where the tracking law runs through.
    traj = tmp / "pair0.json"
    r = run("execute", "--trajectory", traj, "--law", "paper", "--scene", "none", "--report", tmp / "paper_law.json")
    if r.returncode in (0, 3) and 0 in reports:
        p = json.loads((tmp / "paper_law.json").read_text())
        check(p["position_max_mm"] > reports[0]["position_max_mm"] and "task" not in p,
              f"--law paper lags more: max {p['position_max_mm']:.2f} vs {reports[0]['position_max_mm']:.2f} mm")
        check((r.returncode == 0) == (p["reflex"] is None) and (r.returncode == 0 or "stopped by a reflex: " + p["reflex"]["name"] in r.stderr),
              f"--law paper: a reflex stops it with exit 3, naming it ({r.returncode}, {p['reflex']})")
    else:
        check(False, f"--law paper runs ({r.stderr.strip()[:200]})")

    # A skill served by mimicd.
    server = Server(mimicd).start()
    try:
        url = f"http://127.0.0.1:{server.port}"
        created = server.request("POST", "/v1/libraries", {"name": "paper"})
        check(created.status == 201, f"create the library (HTTP {created.status})")
        source = tmp / ("demo.csv" if sanitized else "track.json")
        r = run("upload", source, "--learn", "paper/sponge-to-box", "--wait", "--server", url, timeout=300)
        check(r.returncode == 0, f"upload and learn on mimicd ({r.stderr.strip()[:200]})")
        start, goal = PAIRS[1] if not sanitized else PAIRS[0]
        r = run("execute", "paper/sponge-to-box", "--start", point(start), "--goal", point(goal), "--server", url,
                "--report", tmp / "served.json")
        served = json.loads((tmp / "served.json").read_text()) if r.returncode == 0 else {}
        check(r.returncode == 0 and served.get("task", {}).get("success"),
              f"execute a skill fetched from mimicd ({r.stdout.strip()} {r.stderr.strip()[:200]})")
        r = run("execute", "paper/no-such-skill", "--start", point(start), "--goal", point(goal), "--server", url)
        one_line_error(r, 4, "no-such-skill", "an unknown skill on the server (4: the server refused)")
    finally:
        server.stop()

    # Bad input: one line, a non-zero exit, nothing written.
    out = tmp / "never.csv"
    one_line_error(run("execute", "--log", out), 1, "skill", "neither a skill nor a trajectory")
    one_line_error(run("execute", "--trajectory", tmp / "missing.json"), 2, "missing.json", "a missing trajectory file")
    bad = tmp / "bad.csv"
    bad.write_text("t,x,y,z\n0,0.4,0,0.3\n0.01,0.4,oops,0.3\n")
    one_line_error(run("execute", "--trajectory", bad, "--log", out), 1, "csv.line 3.y", "a CSV with a bad number")
    far = tmp / "far.csv"
    far.write_text("t,x,y,z,qw,qx,qy,qz,gripper\n0,1.5,0,0.3,0.7071068,0,0.7071068,0,0\n1,1.5,0,0.3,0.7071068,0,0.7071068,0,0\n")
    one_line_error(run("execute", "--trajectory", far, "--scene", "none", "--log", out), 1, "out of the Panda's reach",
                   "an unreachable start")
    still = tmp / "still.csv"
    still.write_text("t,x,y,z,qw,qx,qy,qz,gripper\n0,0.45,0,0.3,0.7071068,0,0.7071068,0,0\n1,0.45,0,0.3,0.7071068,0,0.7071068,0,0\n")
    one_line_error(run("execute", "--trajectory", still, "--log", out), 1, "never closes", "the paper scene without a grasp")
    r = run("execute", "--trajectory", still, "--scene", "none", "--report", tmp / "still.json")
    check(r.returncode == 0 and json.loads((tmp / "still.json").read_text())["position_max_mm"] < 1.0,
          "without a scene a trajectory is only tracked")
    if 0 in reports:
        scene = json.loads((tmp / "pair0.scene.json").read_text())
        scene["objects"][0]["size"] = [1, -1, 1]
        (tmp / "bad_scene.json").write_text(json.dumps(scene))
        one_line_error(run("execute", "--trajectory", traj, "--scene", tmp / "bad_scene.json", "--log", out), 1,
                       "objects[0].size", "a scene file with a bad field")
        scene = json.loads((tmp / "pair0.scene.json").read_text())
        scene["goal"]["position"] = [0.2, -0.5, 0.0]
        (tmp / "elsewhere.json").write_text(json.dumps(scene))
        r = run("execute", "--trajectory", traj, "--scene", tmp / "elsewhere.json")
        one_line_error(r, 3, "task failed", "a task that fails exits 3")
    r = run("execute", "--trajectory", traj, "--stiffness", "-5")
    check(r.returncode == 2 and "--stiffness" in r.stderr, "an out-of-range gain is refused")
    check(not out.exists(), "nothing written on error")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
