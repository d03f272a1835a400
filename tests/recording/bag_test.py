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
    for name, args in {"none": [], "lz4": ["--compression", "lz4"], "bz2": ["--compression", "bz2"],
                       "bgr8": ["--encoding", "bgr8"], "old units topic": ["--old-units-topic"]}.items():
        r = track(bag(os.path.join(work, name.replace(" ", "_") + ".bag"), *args))
        check(r.returncode == 0, f"{name}: extraction succeeds {r.stderr.strip()}")
        if r.returncode:
            continue
        samples = json.loads(r.stdout)["samples"]
        check(len(samples) == len(reference), f"{name}: every colour frame paired with depth")
        worst = max(abs(a["wrist"][k] - b["wrist"][k]) for a, b in zip(samples, reference) for k in range(3))
        check(worst < 0.003, f"{name}: the same wrist as the Open3D folder within 3 mm (worst {worst * 1000:.2f} mm)")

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

print("bag:", "ok" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
