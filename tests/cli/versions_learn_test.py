#!/usr/bin/python3
"""The client's commands for a version learned from several demos, against a mimicd on 127.0.0.1
(docs/promp.md, docs/cli.md): `mimic upload a.csv b.csv c.csv --learn LIB/SKILL` uploads each,
waits for its extraction and learns one version from all; `mimic versions learn LIB/SKILL --demo A
--demo B ...` learns one from demos already uploaded, and names an outlier; --exclude-outliers with
one --demo is refused in one line. The demos: variations of the example (slower, faster, moved,
bumped sideways at mid-path), and one on another path (20 cm higher at mid-path).

Usage: versions_learn_test.py MIMIC MIMICD EXAMPLE_CSV"""
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server  # noqa: E402

mimic, mimicd, example = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


rows = [[float(v) for v in line.split(",")] for line in example.read_text().splitlines() if line and line[0].isdigit()]
duration = rows[-1][0]


def variant(path, speed, dx, bump, lift=0.0):
    out = ["t,x,y,z,qw,qx,qy,qz,grip"]
    for r in rows:
        u = r[0] / duration
        w = 0.5 * (1 + math.cos(2 * math.pi * (u - 0.5) / 0.5)) if 0.25 <= u <= 0.75 else 0.0
        out.append(",".join(f"{v:.6f}" for v in [r[0] / speed, r[1] + dx * (1 - u), r[2] + bump * w, r[3] + lift * w, *r[4:8], r[8]]))
    path.write_text("\n".join(out) + "\n")


server = Server(mimicd).start()
try:
    url = f"http://127.0.0.1:{server.port}"

    def run(*args):
        return subprocess.run([mimic, *map(str, args), "--server", url], capture_output=True, text=True, timeout=300)

    with tempfile.TemporaryDirectory(prefix="mimic-versions-learn-") as tmp:
        tmp = pathlib.Path(tmp)
        files = []
        for i, (s, dx, b) in enumerate([(1.0, 0.0, 0.0), (0.9, 0.01, 0.02), (1.1, -0.01, -0.02), (0.95, 0.02, 0.01)]):
            files.append(tmp / f"d{i + 1}.csv")
            variant(files[-1], s, dx, b)
        r = run("--json", "upload", *files, "--learn", "many/pick")
        out = json.loads(r.stdout) if r.returncode == 0 else {}
        check(r.returncode == 0 and out.get("learned", {}).get("version") == 1 and len(out.get("uploads", [])) == 4,
              f"upload of four files with --learn: one version from all ({r.stderr.strip()[-300:]})")
        ids = [u["upload"]["demo"]["id"] for u in out.get("uploads", [])]
        v = json.loads(run("--json", "versions", "show", "many/pick:1").stdout or "{}")
        check([d["demo_id"] for d in v.get("lineage", {}).get("demos", [])] == ids, f"its lineage names the four demos ({v.get('lineage')})")

        odd = tmp / "odd.csv"
        variant(odd, 1.0, 0.0, 0.0, lift=0.2)
        r = run("--json", "upload", odd, "--wait")
        odd_id = json.loads(r.stdout)["upload"]["demo"]["id"] if r.returncode == 0 else 0
        demo_args = [a for i in ids + [odd_id] for a in ("--demo", i)]
        r = run("versions", "learn", "many/pick", *demo_args)
        check(r.returncode == 0 and "v2 from 5 demos (5 used)" in r.stdout and f"outlier: demo {odd_id}" in r.stdout,
              f"versions learn with five --demo names the outlier ({r.stdout.strip()} {r.stderr.strip()})")
        r = run("versions", "learn", "many/pick", *demo_args, "--exclude-outliers")
        check(r.returncode == 0 and "v3 from 5 demos (4 used)" in r.stdout and "(left out)" in r.stdout,
              f"--exclude-outliers leaves it out ({r.stdout.strip()} {r.stderr.strip()})")
        r = run("versions", "learn", "many/pick", "--demo", ids[0], "--exclude-outliers")
        lines = r.stderr.strip().splitlines()
        check(r.returncode != 0 and len(lines) == 1 and "--exclude-outliers" in lines[0], f"--exclude-outliers with one demo is refused ({r.stderr.strip()})")
finally:
    stopped = server.stop()
    check(stopped == 0, "mimicd stopped cleanly")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
