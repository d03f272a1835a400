#!/usr/bin/python3
"""Real RGB-D demonstrations (testdata/real/hrt1-pick-place: a robot's head camera, 640x480 at
10 Hz, a person picks a plush toy and drops it into a bin), held to facts of the scene rather
than to any algorithm's output (issue: real demonstrations; docs/hand-3d.md):
- the hand is kept in >= 90 % of frames;
- between consecutive kept frames the wrist moves under 2 m/s, unfiltered and filtered;
- every kept frame's 3D hand is a hand: thumb-index <= 0.20 m, wrist -> index MCP and wrist ->
  pinky MCP within 0.05-0.13 m;
- the hand's rotation between consecutive frames, unfiltered: median <= 5 deg, max <= 30 deg (a
  person carrying a toy turns the hand a few tens of degrees in the whole 4 s); the quality
  report says the same, and the filter only steadies it;
- the grasp with default settings (the whole hand's closure): task_1 open in frames 0-7 and
  closed in 14-39 with one transition; task_2 closed from frame 24 to the end;
- with --filter-window 1 the quality report's filtered jitter equals the raw one;
- a skill learned by mimicd from task_1 (a zip with mimic.json, no parameters) gives, for a new
  start and goal, a trajectory whose gripper is open at the start and closed at the end, that
  arrives on time, learned over the default filter's third of a second (3 frames at 10 Hz) and
  within 10 mm RMS of the raw track.
usage: real_recordings_test.py MIMIC MIMICD REAL_DIR"""
import json
import math
import os
import subprocess
import sys
import tempfile
import zipfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server  # noqa: E402

mimic, mimicd, real = sys.argv[1:4]
root = os.path.join(real, "hrt1-pick-place")
failures = []


def check(cond, what):
    print(("ok  " if cond else "FAIL") + " " + what)
    if not cond:
        failures.append(what)


def track(recording, out, *args):
    r = subprocess.run([mimic, "track", recording, "-o", out, "--report", *args], capture_output=True, text=True, timeout=600)
    check(r.returncode == 0, f"{os.path.basename(recording)} {' '.join(args)}: extraction succeeds {r.stderr.strip()}")
    return (json.loads(r.stdout), json.load(open(out))) if r.returncode == 0 else (None, None)


def max_speed(samples):
    kept = [s for s in samples if s["valid"]]
    return max(math.dist(a["wrist"], b["wrist"]) / (b["t"] - a["t"]) for a, b in zip(kept, kept[1:]))


def turns_deg(samples):
    """The hand's rotation from each observed sample to the next observed one after it."""
    out = []
    for a, b in zip(samples, samples[1:]):
        if a["valid"] and b["valid"]:
            d = abs(sum(x * y for x, y in zip(a["hand"], b["hand"])))
            out.append(math.degrees(2 * math.acos(min(1.0, d))))
    return out


def median(v):
    v = sorted(v)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])


def approach_z(q):
    """The z of the gripper's x axis (its approach) for the quaternion (w, x, y, z)."""
    w, x, y, z = q
    return 2 * (x * z - w * y)


def flags(samples):
    return "".join("1" if s.get("grasp") else "0" for s in samples)


with tempfile.TemporaryDirectory() as work:
    for task in ("task_1", "task_2"):
        recording = os.path.join(root, task)
        report, raw = track(recording, os.path.join(work, task + ".raw.json"), "--filter-window", "1")
        _, filtered = track(recording, os.path.join(work, task + ".json"))
        if raw is None or filtered is None:
            continue
        total = report["frames_total"]
        check(report["frames_kept"] >= 0.9 * total, f"{task}: hand kept in {report['frames_kept']} of {total} frames (>= 90 %)")
        check(report["jitter_mm"]["filtered"] == report["jitter_mm"]["raw"],
              f"{task}: --filter-window 1 reports the same jitter raw and filtered ({report['jitter_mm']})")
        for name, t in (("unfiltered", raw), ("filtered", filtered)):
            v = max_speed(t["samples"])
            check(v < 2.0, f"{task} {name}: the wrist moves under 2 m/s between kept frames (max {v:.2f} m/s)")
        turns = turns_deg(raw["samples"])
        check(median(turns) <= 5 and max(turns) <= 30,
              f"{task}: the hand turns {median(turns):.1f} deg median, {max(turns):.1f} deg at most between frames, unfiltered (<= 5, <= 30)")
        jitter = report["orientation_jitter_deg"]
        check(abs(jitter["raw"]["median"] - median(turns)) < 1e-6 and abs(jitter["raw"]["max"] - max(turns)) < 1e-6
              and jitter["filtered"] == jitter["raw"],
              f"{task}: the report's orientation jitter is the track's, equal raw and filtered with --filter-window 1 ({jitter})")
        smooth = turns_deg(filtered["samples"])
        check(median(smooth) <= median(turns) and max(smooth) <= max(turns),
              f"{task}: the default filter steadies it ({median(smooth):.1f} deg median, {max(smooth):.1f} max)")
        check(report["grasp"]["measure"] == "closure", f"{task}: the default grasp measure is the whole hand's closure")
        worst = {"thumb_index": 0.0, "index_mcp": [1.0, 0.0], "pinky_mcp": [1.0, 0.0]}
        shaped = True
        for s in raw["samples"]:
            if not s["valid"]:
                continue
            p = s["landmarks"]
            ti, i5, p17 = math.dist(p[4], p[8]), math.dist(p[0], p[5]), math.dist(p[0], p[17])
            worst["thumb_index"] = max(worst["thumb_index"], ti, s["thumb_index"])
            for key, d in (("index_mcp", i5), ("pinky_mcp", p17)):
                worst[key] = [min(worst[key][0], d), max(worst[key][1], d)]
            shaped &= ti <= 0.20 and s["thumb_index"] <= 0.20 and 0.05 <= i5 <= 0.13 and 0.05 <= p17 <= 0.13
        check(shaped, f"{task}: every kept frame's 3D hand is hand-shaped ({json.dumps(worst)})")
        # Both grasp the toy from above (the recordings' README): the gripper's approach (its x axis,
        # the palm's facing) points down in every kept frame, whichever way MediaPipe labelled the hand.
        down = [approach_z(s["gripper"]) for s in raw["samples"] if s["valid"]]
        check(max(down) < -0.3, f"{task}: the gripper approaches from above in every kept frame (approach z at most {max(down):.2f} < -0.3)")
        g = flags(raw["samples"])
        print(f"     {task} grasp ({raw['grasp_measure']}): {g} (closes below {raw['grasp_close_below']:.3f}, reopens above {raw['grasp_open_above']:.3f})")
        if task == "task_1":
            transitions = sum(a != b for a, b in zip(g, g[1:]))
            check(g[:8] == "0" * 8 and set(g[14:]) == {"1"} and transitions == 1,
                  f"{task}: open in frames 0-7, closed in 14-39, one transition")
        else:
            check(set(g[24:]) == {"1"}, f"{task}: closed from frame 24 to the end")
        check(flags(filtered["samples"]) == g, f"{task}: the filter leaves the grasp schedule as it is")

    # The server learns a skill from task_1 uploaded as a zip with its mimic.json, no parameters.
    archive = os.path.join(work, "task_1.zip")
    with zipfile.ZipFile(archive, "w") as z:
        for folder, _, files in os.walk(os.path.join(root, "task_1")):
            for f in files:
                path = os.path.join(folder, f)
                z.write(path, os.path.relpath(path, os.path.join(root, "task_1")))
    server = Server(mimicd).start()
    try:
        server.request("POST", "/v1/libraries", {"name": "real"})
        r = server.request("POST", "/v1/demos?name=toy&learn=real/pick-toy", open(archive, "rb").read(), content_type="application/zip")
        check(r.status == 202, f"upload of task_1.zip accepted: {r.status} {r.body[:200]}")
        if r.status == 202:
            job = server.wait_job(r.json()["job"]["id"], timeout=300)
            check(job["state"] == "done", f"extraction job done: {job}")
            demo_id = r.json()['demo']['id']
            demo = server.request("GET", f"/v1/demos/{demo_id}").json()
            csv = server.request("GET", f"/v1/demos/{demo_id}/track?format=csv").body.decode().splitlines()
            header = csv[0].split(",")
            rows = [dict(zip(header, line.split(","))) for line in csv[1:]]
            kept = [row for row in rows if row["valid"] == "1"]
            check("l20_z" in header and len(rows) == 40 and all(row["l20_z"] and row["l0_x"] for row in kept)
                  and all(row["gap"] in ("no_hand", "no_depth", "too_fast", "not_hand_shaped") for row in rows if row["valid"] == "0"),
                  f"the track's CSV has the 21 3D landmarks per kept frame and a gap reason per gap ({len(header)} columns)")
            # The web face's frames: the track's 3D landmarks, projected back through the recording's
            # camera (mimic.json's intrinsics and extrinsics), land on the hand MediaPipe finds in
            # that frame's image (static mode, on its own).
            for n in (5, 20, 35):
                frame = server.request("GET", f"/v1/demos/{demo_id}/frames/{n}?format=json").json()
                found = json.loads(subprocess.run([mimic, "hands", os.path.join(root, "task_1", "color", f"{n:06d}.jpg")],
                                                  capture_output=True, text=True, check=True).stdout)["images"][0]["hands"]
                if frame["landmarks"] and found:
                    seen = [(x * frame["width"], y * frame["height"]) for x, y, _ in found[0]["landmarks"]]
                    off = [((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5 for a, b in zip(frame["landmarks"], seen)]
                    check(sum(off) / 21 < 6 and max(off) < 15,
                          f"frame {n}: the track drawn on the real frame lies on the hand ({sum(off) / 21:.1f} px mean, {max(off):.1f} px max from MediaPipe's)")
                else:
                    check(False, f"frame {n}: a hand in the track and in the image ({frame['sample']}, {len(found)} found)")
            picture = server.request("GET", f"/v1/demos/{demo_id}/frames/20")
            check(picture.status == 200 and picture.headers.get("x-landmarks-drawn") == "true" and picture.body[:2] == b"\xff\xd8",
                  f"frame 20 as a JPEG with the hand drawn ({picture.status}, {len(picture.body)} bytes)")
            learn = server.wait_job(job["next_job"], timeout=300)
            check(learn["state"] == "done", f"learn job done: {learn}")
            # (In the camera robot's frame, beyond a Panda's reach: the raw DMP, limits=none.)
            t = server.request("GET", "/v1/libraries/real/skills/pick-toy/trajectory?start=0.45,-0.15,0.95&goal=0.40,0.20,1.05&limits=none")
            check(t.status == 200, f"trajectory served: {t.status} {t.body[:200]}")
            if t.status == 200:
                grip = t.json()["gripper"]
                check(grip[0] == 0 and grip[-1] == 1, f"the gripper is open at the start and closed at the end ({grip[0]} -> {grip[-1]})")
                # Defaults that work on a real demo: the new start and goal reached on time (within
                # the 1 mm tolerance by 1.05 tau; settling is cut at 1.1 tau anyway).
                doc = t.json()
                version = server.request("GET", "/v1/libraries/real/skills/pick-toy/versions/1?include_skill=true").json()
                tau = version["skill_document"]["tau"]
                check(doc["reached_goal"] and doc["t"][-1] <= 1.05 * tau,
                      f"the real demo's skill arrives on time: {doc['t'][-1]:.2f} s for tau {tau:.2f} s, {doc['goal_distance'] * 1e3:.2f} mm left")
                q = version["skill_document"]["quality"]
                # The DMP follows what it was fit to within 2 mm; against the raw track it is as far
                # as the mean filter moved it. The default window is the paper's third of a second,
                # 3 frames at this camera's 10 Hz (10 frames, a whole second, moved it 26 mm).
                window = version["skill_document"]["params"].get("filter_window")
                check(window == 3, f"the default filter spans a third of a second: {window} frames at 10 Hz")
                check(q["filtered_reproduction_rmse"] <= 2e-3 and q["filtered_reproduction_rmse"] < q["reproduction_rmse"] <= 10e-3,
                      f"reproduction of the real demo as given {q['reproduction_rmse'] * 1e3:.2f} mm (<= 10), of the filtered one "
                      f"{q['filtered_reproduction_rmse'] * 1e3:.2f} mm")
                print(f"     demo report: {json.dumps(demo.get('report'))}")
    finally:
        server.stop()
        server.close_log()

print("real recordings:", "ok" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
