#!/usr/bin/python3
"""Synthesized demonstrations against their exact ground truth (the issue's accuracy targets):
mimic synth renders the paper's pick-and-place (a pinch), a whole-hand power grasp and a random
motion, with D435-like depth noise and holes and a hand tremor, in several layouts; the real
pipeline (mimic track: MediaPipe Hands in C++, depth, features, gaps, filter) must find the hand
in >= 95 % of frames, put the wrist within 1 cm mean and 2 cm max per axis of the camera-visible
wrist, orient the hand within 3 deg mean of its true rotation (after one constant offset, the
palm frame's axes against the skeleton's), and match the true grasp (ground_truth.json: from
the end of each closing to halfway through each opening) except within one frame of a
transition, with default settings (the grasp read by the whole hand's closure: the power grasp
barely moves the true thumb-index distance). The ground-truth trajectory CSV is a learnable demo.
usage: synth_test.py MIMIC [--sanitized]
--sanitized (the ASan/UBSan build, ~10x slower): a short random demo through every layout and the
.bag, checked for a clean run and the hand found; the accuracy targets are the release build's."""
import json
import os
import subprocess
import sys
import tarfile
import tempfile
import zipfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import synth_accuracy  # noqa: E402

mimic = sys.argv[1]
sanitized = "--sanitized" in sys.argv[2:]
failures = []


def check(cond, what):
    print(("ok  " if cond else "FAIL") + " " + what)
    if not cond:
        failures.append(what)


def run(*args):
    r = subprocess.run([mimic, *args], capture_output=True, text=True, timeout=900)
    if r.returncode:
        print(r.stderr)
    return r


def ground_truth(archive):
    if archive.endswith(".zip"):
        with zipfile.ZipFile(archive) as z:
            return json.loads(z.read("ground_truth.json"))
    with tarfile.open(archive) as t:
        return json.load(t.extractfile("ground_truth.json"))


def evaluate(name, archive, feature, fps, filter_window, *extra):
    out = archive + f".{feature}.json"
    r = run("track", archive, "--orientation-feature", feature, "--filter-window", str(filter_window), "-o", out, "--report", *extra)
    check(r.returncode == 0, f"{name}: extraction succeeds")
    if r.returncode:
        return None, None
    report = json.loads(r.stdout)
    m = synth_accuracy.evaluate(json.load(open(out)), ground_truth(archive))
    print(f"     {name} [{feature}]: {json.dumps(m)}")
    check(report["frames_with_hand"] >= 0.95 * report["frames_total"], f"{name}: hand in >= 95 % of frames")
    check(all(e <= 1.0 for e in m["wrist_mean_cm"]), f"{name}: wrist mean error <= 1 cm per axis")
    check(all(e <= 2.0 for e in m["wrist_max_cm"]), f"{name}: wrist max error <= 2 cm per axis")
    check(m["grasp_mismatches_away_from_transitions"] == 0, f"{name}: grasp equal but within a frame of transitions")
    return m, report


def sanitized_run(work):
    noise = ["--depth-noise", "2", "--holes", "0.05", "--tremor", "1"]
    short = ["--duration", "3", "--fps", "5", "--seed", "5", *noise]
    for name, out, extra in (("open3d zip", "r.zip", []), ("tum tar.gz", "r.tar.gz", ["--layout", "tum"])):
        path = os.path.join(work, out)
        check(run("synth", "random", path, *short, *extra).returncode == 0, f"sanitized: synth {name}")
        r = run("track", path, "--report", "--filter-window", "1")
        rep = json.loads(r.stdout) if r.returncode == 0 else {}
        check(r.returncode == 0 and rep["frames_with_hand"] >= 0.9 * rep["frames_total"] >= 5, f"sanitized: track {name} {rep}")
    raw = os.path.join(work, "raw")
    check(run("synth", "paper", raw, "--layout", "raw", "--fps", "4").returncode == 0, "sanitized: synth paper, raw")
    bag = os.path.join(work, "r.bag")
    subprocess.run(["/usr/bin/python3", os.path.join(os.path.dirname(os.path.abspath(__file__)), "write_bag.py"), raw, bag], check=True)
    r = run("track", bag, "--report", "--filter-window", "1")
    rep = json.loads(r.stdout) if r.returncode == 0 else {}
    check(r.returncode == 0 and rep["frames_with_hand"] >= 0.9 * rep["frames_total"] >= 5, f"sanitized: track the .bag {rep}")


if sanitized:
    with tempfile.TemporaryDirectory() as work:
        sanitized_run(work)
    print("synth (sanitized):", "ok" if not failures else f"{len(failures)} failures")
    sys.exit(1 if failures else 0)

with tempfile.TemporaryDirectory() as work:
    noise = ["--depth-noise", "2", "--holes", "0.05", "--tremor", "1"]
    paper = os.path.join(work, "paper.zip")
    check(run("synth", "paper", paper, "--fps", "10", *noise).returncode == 0, "synth paper (zip, Open3D layout)")
    m, _ = evaluate("paper", paper, "palm", 10, 3)
    if m:
        # (orientation_mean_deg, against the palm frame of the true joints 0, 5 and 17 with no
        # offset, is printed only: the track's palm frame is that of the demonstration's own
        # rigid palm, a constant rotation away from the skeleton's; docs/hand-3d.md.)
        check(m["orientation_vs_true_rotation_mean_deg"] <= 3,
              f"paper: palm orientation against the true hand rotation {m['orientation_vs_true_rotation_mean_deg']:.1f} <= 3 deg")
        check(m["grasp_transitions"] >= 2, "paper: a pinch and a release")
    # The paper's own orientation formula: exact on an open hand; ill-conditioned in a pinch (the
    # thumb and index tips nearly coincide, so its atan2 arguments vanish): held on open frames.
    out = paper + ".paper.json"
    if run("track", paper, "--orientation-feature", "paper", "--filter-window", "3", "-o", out).returncode == 0:
        track, truth = json.load(open(out)), ground_truth(paper)
        errors, open_frames = [], []
        frames = truth["frames"]
        # Away from the pinch and the release: the 3-frame filter there averages open and closed
        # frames (46 deg on the last open frame before this demo's 0.2 s pinch).
        changes = [i for i in range(1, len(frames)) if frames[i]["grasp"] != frames[i - 1]["grasp"]]
        for k, (s, f) in enumerate(zip(track["samples"], frames)):
            near_change = any(abs(k - c) <= 2 or abs(k - (c - 1)) <= 2 for c in changes)
            if not f["grasp"] and not near_change and abs(s["t"] - f["t"]) < 1e-6:
                want = synth_accuracy.quat_from_euler(*synth_accuracy.paper_orientation(f["landmarks"]))
                errors.append(synth_accuracy.quat_angle_deg(s["hand"], want))
                open_frames.append((s["hand"], f["hand"]))
        mean = sum(errors) / len(errors)
        check(mean <= 6, f"paper formula on open-hand frames: mean error {mean:.1f} <= 6 deg (measured 4.5)")
        # For the record, against the true hand rotation (best constant offset): the three angles
        # are exact only for rotations about one axis from the pose they assume (the tips across
        # the hand, level), which a real hand is not in; the palm frame above is held to 3 deg.
        print(f"     paper formula on open-hand frames against the true rotation: "
              f"{synth_accuracy.against_truth_deg(open_frames):.1f} deg mean")

    # A whole-hand grasp of a large box: the fingers wrap it, the thumb-index distance changes by
    # 1.4 cm. The default measure, the whole hand's closure, reads it within a frame of the truth.
    power = os.path.join(work, "power.zip")
    check(run("synth", "power", power, "--fps", "10", *noise).returncode == 0, "synth power (zip)")
    m, report = evaluate("power", power, "palm", 10, 1)
    if m:
        check(m["orientation_vs_true_rotation_mean_deg"] <= 3,
              f"power: palm orientation against the true hand rotation {m['orientation_vs_true_rotation_mean_deg']:.1f} <= 3 deg")
        check(m["grasp_transitions"] == 2 and report["grasp"]["measure"] == "closure" and report["grasp"]["closes"] == 1,
              f"power: one grasp and one release, read by the hand's closure ({report['grasp']})")
        frames = ground_truth(power)["frames"]
        spread = max(f["thumb_index"] for f in frames) - min(f["thumb_index"] for f in frames)
        check(spread < 0.02, f"power: the true thumb-index distance changes by {spread * 100:.1f} cm (< 2)")
        # For the record: MediaPipe's metric thumb and index on this hand (the shape measure).
        r = run("track", power, "--grasp-measure", "shape", "--filter-window", "1", "--report")
        print(f"     power by the thumb-index distance in the metric hand: {json.loads(r.stdout)['grasp'] if r.returncode == 0 else r.stderr}")

    rand = os.path.join(work, "random.tar.gz")
    check(run("synth", "random", rand, "--layout", "tum", "--duration", "6", "--fps", "10", "--seed", "3", *noise).returncode == 0,
          "synth random (tar.gz, TUM layout)")
    m, _ = evaluate("random", rand, "palm", 10, 3)
    if m:
        check(m["orientation_vs_true_rotation_mean_deg"] <= 3,
              f"random: palm orientation against the true hand rotation {m['orientation_vs_true_rotation_mean_deg']:.1f} <= 3 deg")

    # The same demonstration as a RealSense .bag (raw pixels -> python3-rosbag): the bag has no
    # camera-to-base transform, so its track is in the colour camera's frame; moved into the base
    # frame (camera 1 m above (0.45, 0), looking down) it must meet the same targets.
    raw = os.path.join(work, "raw")
    check(run("synth", "paper", raw, "--layout", "raw", "--fps", "10", *noise).returncode == 0, "synth paper (raw pixels)")
    bag = os.path.join(work, "paper.bag")
    subprocess.run(["/usr/bin/python3", os.path.join(os.path.dirname(os.path.abspath(__file__)), "write_bag.py"), raw, bag,
                    "--compression", "lz4"], check=True)
    out = bag + ".json"
    r = run("track", bag, "--orientation-feature", "palm", "--filter-window", "3", "-o", out)
    check(r.returncode == 0, "bag: extraction succeeds")
    if r.returncode == 0:
        track = json.load(open(out))
        flip = lambda v: [v[0] + 0.45, -v[1], 1.0 - v[2]]  # camera -> base: x, -y, -z, then the offset
        for smp in track["samples"]:
            if "wrist" in smp:
                smp["wrist"] = flip(smp["wrist"])
                w, x, y, z = smp["hand"]  # rotation diag(1, -1, -1) = 180 deg about x: q_base = (0, 1, 0, 0) * q
                smp["hand"] = [-x, w, -z, y]
        m = synth_accuracy.evaluate(track, json.load(open(os.path.join(raw, "ground_truth.json"))))
        print(f"     bag [palm]: {json.dumps(m)}")
        check(all(e <= 1.0 for e in m["wrist_mean_cm"]) and all(e <= 2.0 for e in m["wrist_max_cm"]), "bag: wrist within 1 cm mean, 2 cm max")
        check(m["orientation_vs_true_rotation_mean_deg"] <= 3,
              f"bag: palm orientation against the true hand rotation {m['orientation_vs_true_rotation_mean_deg']:.1f} <= 3 deg")

    # The ground-truth trajectory is a demo of its own.
    folder = os.path.join(work, "folder")
    check(run("synth", "paper", folder, "--fps", "5").returncode == 0, "synth into a folder")
    skill = os.path.join(work, "skill.json")
    check(run("learn", os.path.join(folder, "trajectory.csv"), "-o", skill, "--filter-window", "1").returncode == 0,
          "trajectory.csv learns a skill")
    check(run("synth", "paper", folder).returncode != 0, "an existing output is refused")
    # The recording's mimic.json is valid against its JSON Schema.
    import jsonschema
    schema_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "schema")
    store = {}
    for f in os.listdir(schema_dir):
        if f.endswith(".schema.json"):
            doc = json.load(open(os.path.join(schema_dir, f)))
            store[doc["$id"]] = doc
    schema = store["https://mimic.invalid/schema/recording.schema.json"]
    resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
    errors = list(jsonschema.Draft202012Validator(schema, resolver=resolver).iter_errors(json.load(open(os.path.join(folder, "mimic.json")))))
    check(not errors, f"mimic.json matches schema/recording.schema.json: {[e.message for e in errors][:2]}")

print("synth:", "ok" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
