#!/usr/bin/python3
"""RealSense .bag recordings, written by Debian's python3-rosbag (an independent writer) in
realsense-viewer's layout with unaligned depth (320x240, its own intrinsics, 1.5 cm baseline):
every compression (none, LZ4, BZ2), rgb8 and bgr8, both spellings of the depth-units topic give
the track of the same frames as an Open3D folder; corrupt bags and unsupported content fail with
one line. usage: bag_test.py MIMIC MAKE_TEST_RECORDING HANDS_DIR"""
import json
import os
import subprocess
import sys
import tempfile

mimic, maker, hands = sys.argv[1:4]
writer = os.path.join(os.path.dirname(os.path.abspath(__file__)), "write_bag.py")
failures = []


def check(cond, what):
    print(("ok  " if cond else "FAIL") + " " + what)
    if not cond:
        failures.append(what)


def track(path):
    return subprocess.run([mimic, "track", path, "--filter-window", "1"], capture_output=True, text=True, timeout=300)


def same_wrists(name, samples, reference):
    """The bag's frames are the folder's: each wrist within 10 mm, the median within 3 mm (the bag's
    depth is half resolution, registered from a viewpoint 1.5 cm away, so the depths at the
    silhouette's landmarks differ a little; a wrong frame, pairing or depth unit is centimetres off)."""
    kept = [(a, b) for a, b in zip(samples, reference) if a["valid"] and b["valid"]]
    d = sorted(max(abs(a["wrist"][k] - b["wrist"][k]) for k in range(3)) for a, b in kept) or [1.0]
    ok = len(kept) >= 0.9 * len(reference) and d[-1] < 0.010 and d[len(d) // 2] < 0.003
    check(ok, f"{name}: the same wrist as the Open3D folder ({len(kept)} frames, median {d[len(d) // 2] * 1000:.2f} mm, worst {d[-1] * 1000:.2f} mm)")


def bag(out, *args):
    subprocess.run(["/usr/bin/python3", writer, raw, out, *args], check=True)
    return out


with tempfile.TemporaryDirectory() as work:
    raw = os.path.join(work, "raw")
    subprocess.run([maker, hands, raw, "--raw", "--depth-half"], check=True)
    folder = os.path.join(work, "open3d")
    subprocess.run([maker, hands, folder], check=True)
    r = track(folder)
    reference = json.loads(r.stdout)["samples"]
    # Every compression and encoding, both spellings of the units topic; and bags as cameras
    # write them: a D435 at 6 fps with colour and depth stamped by two sensor clocks (102 ms
    # apart; the bag's time 54 ms), with and without StreamInfo giving the rate; the Depth Units
    # option honoured over the units appended to each frame.
    for name, args in {"none": [], "lz4": ["--compression", "lz4"], "bz2": ["--compression", "bz2"],
                       "bgr8": ["--encoding", "bgr8"], "old units topic": ["--old-units-topic"],
                       "6 fps, two clocks": ["--fps", "6", "--stream-info", "--two-clocks"],
                       "6 fps, two clocks, no stream info": ["--fps", "6", "--two-clocks"],
                       "depth units option": ["--units-option", "0.0001"]}.items():
        r = track(bag(os.path.join(work, name.replace(" ", "_").replace(",", "") + ".bag"), *args))
        check(r.returncode == 0, f"{name}: extraction succeeds {r.stderr.strip()}")
        if r.returncode:
            continue
        samples = json.loads(r.stdout)["samples"]
        check(len(samples) == len(reference), f"{name}: every colour frame paired with depth ({len(samples)} of {len(reference)})")
        same_wrists(name, samples, reference)
        if name.startswith("6 fps"):
            check(abs(samples[1]["t"] - 1 / 6) < 1e-6, f"{name}: frames timed at 6 fps (t1 = {samples[1]['t']:.4f} s)")

    def expect_error(path, fragment, what):
        r = track(path)
        lines = r.stderr.strip().splitlines()
        check(r.returncode != 0 and len(lines) == 1 and fragment in lines[0], f"{what}: one line with {fragment!r}: {r.stderr!r}")

    good = os.path.join(work, "none.bag")
    truncated = os.path.join(work, "truncated.bag")
    open(truncated, "wb").write(open(good, "rb").read()[: os.path.getsize(good) // 2])
    expect_error(truncated, "corrupt or truncated", "truncated bag")
    # A record claiming a length past the end of the file (rosbag_storage would allocate it):
    # the first record after the bag header gets a header length of 2^31 - 1.
    data = bytearray(open(good, "rb").read())
    first = 13
    header_len = int.from_bytes(data[first:first + 4], "little")
    data_len = int.from_bytes(data[first + 4 + header_len:first + 8 + header_len], "little")
    second = first + 8 + header_len + data_len
    data[second:second + 4] = (0x7FFFFFFF).to_bytes(4, "little")
    lying = os.path.join(work, "lying.bag")
    open(lying, "wb").write(bytes(data))
    expect_error(lying, "past the end", "a record length past the end of the file")
    expect_error(bag(os.path.join(work, "yuv.bag"), "--encoding", "yuv422"), "yuv422", "unknown colour encoding")
    expect_error(bag(os.path.join(work, "nodepth.bag"), "--no-depth"), "no depth stream", "no depth")
    expect_error(bag(os.path.join(work, "back.bag"), "--backwards-time"), "timestamps must increase", "time going back")
    # Depth recorded 10 s after colour in every clock: nothing pairs, and the error says what
    # was found (frames per stream, the nearest pair's gap).
    late = bag(os.path.join(work, "late.bag"), "--fps", "6", "--stream-info", "--depth-late", "10")
    expect_error(late, "no colour frame has a depth frame within 83 ms (", "nothing pairs")
    r = track(late)
    check(" colour, " in r.stderr and " depth frames; the nearest pair is " in r.stderr and " ms apart" in r.stderr, f"nothing pairs: counts and gap named: {r.stderr.strip()}")

print("bag:", "ok" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
