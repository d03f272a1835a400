#!/usr/bin/python3
"""Recordings in, hand tracks out, as a user runs `mimic track`: every archive format and both
folder layouts give the same track; the geometry is right (a hand moving 3 px per frame at 0.8 m
with fx 600 moves 4 mm per frame); and every bad input is one line, a non-zero exit and nothing
written. usage: track_cli_test.py MIMIC MAKE_TEST_RECORDING HANDS_DIR"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import archives  # noqa: E402

mimic, maker, hands = sys.argv[1:4]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def make(folder, *args):
    subprocess.run([maker, hands, folder, *args], check=True)
    return folder


def track(recording, *args):
    return subprocess.run([mimic, "track", recording, *args], capture_output=True, text=True, timeout=300)


def expect_error(recording, fragment, what, *args):
    out = os.path.join(work, "never.json")
    r = track(recording, "-o", out, *args)
    lines = r.stderr.strip().splitlines()
    check(r.returncode != 0, f"{what}: non-zero exit")
    check(len(lines) == 1 and lines[0].startswith("mimic: ") and fragment in lines[0],
          f"{what}: one line with {fragment!r}, got {r.stderr!r}")
    check(not os.path.exists(out), f"{what}: nothing written")


with tempfile.TemporaryDirectory() as work:
    folder = make(os.path.join(work, "open3d"))
    r = track(folder, "--filter-window", "1")
    check(r.returncode == 0, f"folder: {r.stderr}")
    reference = json.loads(r.stdout)
    samples = reference["samples"]
    check(reference["kind"] == "hand_track" and len(samples) == 12, "12 samples from 12 frames")
    steps = [samples[i + 1]["wrist"][0] - samples[i]["wrist"][0] for i in range(1, len(samples) - 1)]
    mean_step = sum(steps) / len(steps)
    check(abs(mean_step - 0.004) < 0.0008, f"wrist moves 4 mm per frame: {mean_step * 1000:.2f} mm")
    check(all(abs(s["wrist"][2] - 0.8) < 0.01 for s in samples), "wrist at the plane's depth, 0.8 m")

    for fmt, path in archives.all_formats(folder, work).items():
        r = track(path, "--filter-window", "1")
        check(r.returncode == 0, f"{fmt}: {r.stderr}")
        check(r.returncode == 0 and json.loads(r.stdout) == reference, f"{fmt}: the same track as the folder")

    # The report, and the default filter (k = 10) smoothing the jitter.
    out = os.path.join(work, "track.json")
    r = track(archives.all_formats(folder, work)["tar.gz"], "-o", out, "--report")
    check(r.returncode == 0, f"report run: {r.stderr}")
    report = json.loads(r.stdout)
    check(report["frames_total"] == 12 and report["frames_with_hand"] == 12, f"report counts: {report}")
    check(report["frames_with_depth"] == 12 and report["frames_kept"] == 12, "a hand with depth kept in every frame despite 5 % holes")
    check(report["landmarks_agreed"]["min"] >= 10, f"most landmarks' depths agree on a hand over a plane: {report['landmarks_agreed']}")
    check(report["grasp"]["threshold"] == "auto" and report["grasp"]["measure"] == "closure", f"grasp defaults: {report['grasp']}")
    track_doc = json.load(open(out))
    first = track_doc["samples"][0]
    check(track_doc["schema_version"] == 2 and len(first["landmarks"]) == 21 and all(len(p) == 3 for p in first["landmarks"]),
          "the track carries the 21 3D landmarks")
    check(report["jitter_mm"]["filtered"] < report["jitter_mm"]["raw"], "the filter reduces jitter")
    check(json.load(open(out))["filter_window"] == 10, "track written with the filter window")
    # --json: one document, the report and the track (or the file it went to).
    r = track(folder, "--json")
    doc = json.loads(r.stdout) if r.returncode == 0 else {}
    check(doc.get("report", {}).get("frames_total") == 12 and len(doc.get("track", {}).get("samples", [])) == 12,
          f"--json: report and track in one document: {r.stderr}")
    r = track(folder, "--json", "-o", os.path.join(work, "j.json"))
    check(r.returncode == 0 and json.loads(r.stdout)["track"] == os.path.join(work, "j.json"), "--json with -o names the file")

    tum = make(os.path.join(work, "tum"), "--layout", "tum")
    r = track(tum, "--filter-window", "1")
    check(r.returncode == 0, f"tum: {r.stderr}")
    if r.returncode == 0:
        t = json.loads(r.stdout)
        check(len(t["samples"]) == 12 and abs(t["samples"][3]["wrist"][2] - 0.8) < 0.01, "TUM: frames paired, depth / 5000")

    # No hand: non-zero exit, and the report says what was seen.
    empty = make(os.path.join(work, "nohand"), "--no-hand")
    r = track(empty, "--report")
    check(r.returncode != 0 and "no usable hand" in r.stderr, f"no hand fails: {r.stderr}")
    check(r.stdout and json.loads(r.stdout)["frames_with_hand"] == 0, "no hand: the report is printed")

    # Landmarks given in mimic.json: no network runs, and they are what is tracked. A made-up
    # hand (a hand's proportions at 0.8 m: knuckles 60 px above the wrist, fingers up, the thumb
    # out to the side) over the gray no-hand frames, moving 3 px per frame.
    given = make(os.path.join(work, "given"), "--no-hand")
    base = [(300, 260), (288, 252), (276, 240), (266, 228), (258, 218)]
    for k, (x, y) in enumerate([(282, 200), (300, 196), (318, 199), (336, 205)]):
        base += [(x, y - 14 * j) for j in range(4)]
    frames = [[[x + 3 * f, y] for x, y in base] for f in range(12)]
    frames[5] = None  # no hand in this frame
    with open(os.path.join(given, "mimic.json"), "w") as out:
        json.dump({"landmarks": frames}, out)
    r = track(given, "--filter-window", "1", "--report")
    check(r.returncode == 0, f"given landmarks: {r.stderr}")
    if r.returncode == 0:
        rep = json.loads(r.stdout)
        check(rep["palm_detector_runs"] == 0 and rep["frames_with_hand"] == 11, f"given landmarks: no network, 11 hands: {rep}")
        t = json.loads(track(given, "--filter-window", "1").stdout)["samples"]
        step = (t[11]["wrist"][0] - t[0]["wrist"][0]) / 11
        check(abs(step - 0.004) < 1e-4, f"given landmarks: the wrist follows them (4 mm/frame): {step * 1000:.3f}")
        check(t[5]["interpolated"], "the frame without landmarks is a filled gap")
    with open(os.path.join(given, "mimic.json"), "w") as out:
        json.dump({"landmarks": frames[:3]}, out)
    expect_error(given, "mimic.json.landmarks", "landmarks for the wrong number of frames")

    # Grasp options: a fixed threshold reported as such; bad values name their flag.
    r = track(folder, "--grasp-threshold", "0.5", "--report", "-o", os.path.join(work, "fixed.json"))
    check(r.returncode == 0 and json.loads(r.stdout)["grasp"]["threshold"] == 0.5 and
          all(s["grasp"] for s in json.load(open(os.path.join(work, "fixed.json")))["samples"]),
          "--grasp-threshold 0.5: a fixed threshold, every frame closed")
    expect_error(folder, "--grasp-threshold", "a threshold that is not a number", "--grasp-threshold", "wide")
    expect_error(folder, "--grasp-threshold", "a threshold out of range", "--grasp-threshold", "5")
    expect_error(folder, "--grasp-measure", "an unknown grasp measure", "--grasp-measure", "tips")
    expect_error(folder, "--max-hand-speed", "a hand speed of zero", "--max-hand-speed", "0")
    expect_error(folder, "--grasp-dwell", "a negative dwell", "--grasp-dwell", "-1")

    # Bad input.
    expect_error(make(os.path.join(work, "d8"), "--depth-8bit"), "not a 16-bit", "8-bit depth")
    expect_error(make(os.path.join(work, "mm"), "--size-mismatch"), "depth must be aligned", "size mismatch")
    expect_error(make(os.path.join(work, "ni"), "--no-intrinsics"), "no intrinsics", "no intrinsics")
    expect_error(make(os.path.join(work, "bt"), "--layout", "tum", "--backwards-time"), "timestamps must increase", "time going back")
    # A TUM list may only name files inside the recording: not an absolute path, not "..", and a
    # name too long for the file system is a missing file, not a crash.
    for label, name in [("absolute", "/etc/hostname"), ("dotdot", "../rgb.txt"), ("too long", "x" * 5000 + ".png")]:
        tum = make(os.path.join(work, "tum-" + label.replace(" ", "-")), "--layout", "tum", "--frames", "3")
        with open(os.path.join(tum, "rgb.txt")) as f:
            lines = f.read().splitlines()
        last = [i for i, l in enumerate(lines) if l and not l.startswith("#")][-1]
        lines[last] = lines[last].split()[0] + " " + name
        with open(os.path.join(tum, "rgb.txt"), "w") as f:
            f.write("\n".join(lines) + "\n")
        expect_error(tum, "in the recording", f"TUM list naming a file outside ({label})")
    nodepth = make(os.path.join(work, "nodepth"))
    for f in os.listdir(os.path.join(nodepth, "depth")):
        os.remove(os.path.join(nodepth, "depth", f))
    expect_error(nodepth, "no depth frames", "missing depth")
    nocolor = make(os.path.join(work, "nocolor"))
    for f in os.listdir(os.path.join(nocolor, "color")):
        os.remove(os.path.join(nocolor, "color", f))
    expect_error(nocolor, "no color frames", "missing color")
    gz = archives.all_formats(folder, work)["tar.gz"]
    truncated = os.path.join(work, "truncated.tar.gz")
    open(truncated, "wb").write(open(gz, "rb").read()[: os.path.getsize(gz) // 2])
    expect_error(truncated, "corrupt", "truncated archive")
    expect_error(archives.tar_with(os.path.join(work, "dotdot.tar"), [("../evil.txt", b"x")]), "leaves the archive", "..")
    expect_error(archives.tar_with(os.path.join(work, "abs.tar"), [("/etc/evil", b"x")]), "absolute", "absolute path")
    expect_error(archives.tar_with(os.path.join(work, "link.tar"), [("color/a.png", ("symlink", "/etc/passwd"))]), "link", "symlink")
    expect_error(archives.zip_bomb(os.path.join(work, "bomb.zip"), 300 << 20), "256 MiB", "zip bomb")
    junk = os.path.join(work, "junk.bin")
    open(junk, "wb").write(b"\x00junk" * 100)
    expect_error(junk, "not a recording", "not an archive")
    expect_error(os.path.join(work, "missing.zip"), "no such file", "missing file")

print("track CLI:", "ok" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
