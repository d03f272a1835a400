#!/usr/bin/python3
"""Peak memory of mimicd and of its job workers for each hostile upload or request of issue 35, and
for the largest legitimate ones, with default settings. Each case runs against a fresh mimicd on
127.0.0.1 (its data in a temporary folder): the server's peak RSS (VmHWM) after the case, and the
largest peak RSS any of its job workers reached (mimic_job_worker_peak_rss_bytes in /metrics).
Target: every figure under 1 GB. Not a test: the figures go to docs/performance.md.
Usage: bench/hostile_rss.py [BUILD_DIR] [CASE...]   (the crafted files: tests/reliability/hostile_files.py)"""
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "api"))
sys.path.insert(0, os.path.join(ROOT, "tests", "reliability"))
import hostile_files as hf  # noqa: E402
from mimicd_harness import Server  # noqa: E402

BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "release")
ONLY = set(sys.argv[2:])
MIMICD = os.path.join(BUILD, "server", "mimicd")
CSV = hf.file_bytes(os.path.join(ROOT, "examples", "pick-and-place.csv"))
PLAIN_BAG = hf.file_bytes(os.path.join(ROOT, "tests", "fuzz", "corpus", "bag", "plain.bag"))
REAL = os.path.join(ROOT, "..", "shared", "testdata", "real", "hrt1-pick-place", "task_1")
MB = 1e6


def hwm_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        return int(re.search(r"VmHWM:\s+(\d+)", f.read()).group(1))


def worker_peak(server):
    m = re.search(r"^mimic_job_worker_peak_rss_bytes (\d+)", server.request("GET", "/metrics").body.decode(), re.M)
    return int(m.group(1)) if m else 0


def upload(s, body, fmt, ctype, query=""):
    r = s.request("POST", f"/v1/demos?format={fmt}&reuse=false{query}", body, content_type=ctype)
    if r.status != 202:
        return f"HTTP {r.status}"
    job = s.wait_job(r.json()["job"]["id"], timeout=1800)
    if job["state"] == "done" and job.get("next_job"):
        job = s.wait_job(job["next_job"], timeout=1800)
    return job["state"] if job["state"] == "done" else f"failed: {job['error']['message'][:70]}"


def zip_folder(folder):
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for dirpath, _, files in os.walk(folder):
            for name in sorted(files):
                path = os.path.join(dirpath, name)
                z.write(path, os.path.relpath(path, os.path.dirname(folder)))
    return buf.getvalue()


def tar_zst_of_zeros(files, size):
    tar = hf.tar_gz_of_zeros(files, size)  # gzip, then recompressed: tarfile has no zstd
    raw = subprocess.run(["gzip", "-dc"], input=tar, capture_output=True, check=True).stdout
    return subprocess.run(["zstd", "-19", "-q", "-c"], input=raw, capture_output=True, check=True).stdout


def json_demonstration(samples):
    out = io.StringIO()
    out.write('{"kind":"demonstration","schema_version":1,"t":[')
    out.write(",".join(f"{k * 0.001:.17g}" for k in range(samples)))
    out.write('],"position":[')
    out.write(",".join(f"[{0.4 + 1e-7 * k:.17g},{0.1 + 2e-7 * k:.17g},{0.2 + 1e-7 * k:.17g}]" for k in range(samples)))
    out.write('],"orientation":[' + ",".join(["[1,0,0,0]"] * samples) + '],"grip":[' + ",".join(["0"] * samples) + "]}")
    return out.getvalue().encode()


def batch(pairs, duration):
    pair = {"start": [0.4, -0.2, 0.2], "goal": [0.5, 0.1, 0.3], "duration": duration, "dt": 0.001}
    return {"requests": [pair] * pairs, "precision": "full"}


def cases():
    yield "lying .bag (finding 1)", lambda s: upload(s, hf.bag_with_a_lying_message_in_a_bz2_chunk(PLAIN_BAG), "bag", "application/x-rosbag")
    yield "deep JSON import (finding 2)", lambda s: str(s.request("POST", "/v1/libraries/import", hf.deep_json(200000).encode(),
                                                                  content_type="application/json").status)
    for side in (16384, 32768):
        yield f"PNG bomb {side}^2 (finding 3)", lambda s, side=side: upload(
            s, hf.open3d_zip("000000.png", hf.png_bomb(side), hf.depth_png()), "archive", "application/zip")
    yield "batch 100 x 66 s at 1 ms (finding 4)", lambda s: str(s.request("POST", "/v1/libraries/lab/skills/pick/trajectories", batch(100, 66)).status)
    yield "batch at the budget: 10 x 66 s at 1 ms, full precision", lambda s: (
        lambda r: f"{r.status}, {len(r.body) / MB:.0f} MB")(s.request("POST", "/v1/libraries/lab/skills/pick/trajectories", batch(10, 66)))
    yield "tar.zst of 3 x 250 MiB zeros (finding 5)", lambda s: upload(s, tar_zst_of_zeros(3, 250 << 20), "archive", "application/zstd")
    yield "CSV of 10 M rows, 250 MB (finding 6)", lambda s: upload(s, hf.csv_rows(10_000_000), "csv", "text/csv")
    yield "CSV at the cap: 100,000 rows, learned", lambda s: upload(s, hf.csv_rows(100_000), "csv", "text/csv", "&learn=lab/long")
    yield "JSON demonstration at the cap: 100,000 samples, learned", lambda s: upload(
        s, json_demonstration(100_000), "json", "application/json", "&learn=lab/longjson")
    yield "JSON demonstration of 90 MB, 500,000 samples (finding 6)", lambda s: upload(
        s, json_demonstration(500_000), "json", "application/json")
    if os.path.isdir(REAL):
        yield "a real recording (task_1, 40 frames, MediaPipe), learned", lambda s: upload(
            s, zip_folder(REAL), "archive", "application/zip", "&learn=lab/real")


def main():
    print(f"{'case':60s} {'outcome':45s} {'mimicd MB':>9s} {'worker MB':>9s} {'s':>6s}")
    for name, run in cases():
        if ONLY and not any(o in name for o in ONLY):
            continue
        work = tempfile.mkdtemp(prefix="mimic-hostile-rss-")
        s = Server(MIMICD, data_dir=os.path.join(work, "data")).start()
        try:
            assert s.request("POST", "/v1/libraries", {"name": "lab"}).status == 201
            r = s.request("POST", "/v1/demos?format=csv&learn=lab/pick", CSV, content_type="text/csv")
            s.wait_job(s.wait_job(r.json()["job"]["id"])["next_job"])
            started = time.time()
            outcome = run(s)
            took = time.time() - started
            alive = s.proc.poll() is None
            print(f"{name:60s} {outcome[:45]:45s} {hwm_kb(s.proc.pid) / 1024 * 1.048576 if alive else float('nan'):9.0f} "
                  f"{worker_peak(s) / MB if alive else float('nan'):9.0f} {took:6.1f}" + ("" if alive else "  mimicd DIED"), flush=True)
        finally:
            s.stop()
            s.close_log()
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
