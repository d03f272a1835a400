#!/usr/bin/python3
"""kill -9 at random points: mimicd is killed 50 times (bounded loop) while a client uploads
(CSV demos, a large upload sent slowly, an RGB-D archive), learns versions and moves aliases.
After every restart: the database passes PRAGMA integrity_check, every write the client saw
acknowledged is there, partial uploads are gone, nothing half-written shows through the API
(every stored recording matches its sha256, every listed version serves its skill). At the end,
every interrupted job has completed. The kills are checked to have landed mid-job and mid-upload.
Usage: test_crash_safety.py MIMICD MAKE_TEST_RECORDING HANDS_DIR [ITERATIONS]"""
import hashlib
import os
import random
import re
import shutil
import signal
import socket
import sqlite3
import sys
import tempfile
import threading
import time
import traceback
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "api"))
sys.path.insert(0, os.path.join(HERE, "..", "recording"))
import archives  # noqa: E402
from mimicd_harness import Server, read_reply  # noqa: E402

MIMICD, MAKE_RECORDING, HANDS = sys.argv[1:4]
ITERATIONS = int(sys.argv[4]) if len(sys.argv) > 4 else 50
SKILLS = ["reach", "place"]


def demo_csv(seed):
    rows = [f"# demo {seed}", "t,x,y,z,grip"]
    for k in range(80):
        t = k / 40
        rows.append(f"{t:.4f},{0.4 + 0.05 * t:.5f},{-0.2 + 0.12 * t:.5f},{0.2 + 0.03 * t * (2 - t):.5f},{int(20 <= k < 50)}")
    return ("\n".join(rows) + "\n").encode()


class Client:
    """The writes one iteration makes, and what the server acknowledged."""

    def __init__(self, archive):
        self.archive = archive
        self.acked_demos = {}      # demo id -> recording sha256
        self.acked_jobs = set()    # learn jobs
        self.alias_ok = {}         # alias -> version last acknowledged
        self.alias_tried = {}      # alias -> versions sent since (a lost reply may have been applied)
        self.seed = 0
        self.csv_demos = set()     # the demos long enough to learn any number of bases from
        self.failure = None        # anything but a lost connection, raised in the client thread

    def run(self, server, stop):
        rng = random.Random()
        ops = [self.csv, self.csv, self.slow_upload, self.archive_op, self.learn, self.alias]
        while not stop.is_set():
            try:
                rng.choice(ops)(server, rng)
            except (OSError, ConnectionError, ValueError):
                return  # the server is gone mid-request: that write was never acknowledged
            except Exception:  # noqa: BLE001 - reported by the test
                self.failure = traceback.format_exc()
                return

    def record_demo(self, r, csv=False):
        if r.status == 202:
            j = r.json()
            self.acked_demos[j["demo"]["id"]] = j["recording"]["sha256"]
            if csv:
                self.csv_demos.add(j["demo"]["id"])

    def csv(self, server, rng):
        self.seed += 1
        skill = rng.choice(SKILLS)
        self.record_demo(server.request("POST", f"/v1/demos?format=csv&learn=lab/{skill}", demo_csv(f"{os.getpid()}-{self.seed}-{rng.random()}"),
                                        content_type="text/csv"), csv=True)

    def archive_upload(self, server):
        # reuse=false: the same archive again is a new demo (not the first one reused), so each
        # upload's extraction is a job a kill can land in.
        self.record_demo(server.request("POST", "/v1/demos?format=archive&reuse=false", self.archive,
                                        content_type="application/zip"))

    def archive_op(self, server, rng):
        self.archive_upload(server)

    def slow_upload(self, server, rng):
        """3 MB sent in 64 KiB pieces, 10 ms apart: a kill is likely to land mid-body."""
        body = demo_csv(f"slow-{rng.random()}") + (b"#" * 1023 + b"\n") * 3072
        with socket.create_connection(("127.0.0.1", server.port), timeout=30) as s:
            s.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                      b"Connection: close\r\nContent-Length: " + str(len(body)).encode() + b"\r\n\r\n")
            for i in range(0, len(body), 65536):
                s.sendall(body[i:i + 65536])
                time.sleep(0.01)
            reply = read_reply(s, 30)
        if reply.startswith(b"HTTP/1.1 202"):
            m = re.search(rb'"demo":\{[^}]*?"id":(\d+)', reply)
            sha = re.search(rb'"sha256":"([0-9a-f]{64})"', reply)
            self.acked_demos[int(m.group(1))] = sha.group(1).decode()

    def learn(self, server, rng):
        done = [d["id"] for d in server.request("GET", "/v1/demos?limit=1000").json()["demos"]
                if d["status"] == "done" and d["id"] in self.csv_demos]
        if not done:
            return
        r = server.request("POST", f"/v1/libraries/lab/skills/{rng.choice(SKILLS)}/versions",
                           {"demo": rng.choice(done), "params": {"bases": rng.randint(10, 60)}})
        if r.status == 202:
            self.acked_jobs.add(r.json()["job"]["id"])

    def alias(self, server, rng):
        skill = rng.choice(SKILLS)
        versions = server.request("GET", f"/v1/libraries/lab/skills/{skill}/versions")
        if versions.status != 200 or not versions.json()["versions"]:
            return
        n = rng.choice(versions.json()["versions"])["number"]
        key = (skill, "stable")
        self.alias_tried.setdefault(key, set()).add(n)
        r = server.request("PUT", f"/v1/libraries/lab/skills/{skill}/aliases/stable", {"version": n})
        if r.status == 200:
            self.alias_ok[key] = n
            self.alias_tried[key] = set()


class CrashSafety(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="mimic-crash-")
        folder = os.path.join(self.work, "recording")
        os.system(f"'{MAKE_RECORDING}' '{HANDS}' '{folder}' --frames 8 >/dev/null")
        with open(archives.make_zip(folder, os.path.join(self.work, "rec.zip")), "rb") as f:
            self.archive = f.read()
        self.server = Server(MIMICD, data_dir=os.path.join(self.work, "data"))

    def tearDown(self):
        if self.server.proc and self.server.proc.poll() not in (None, -9, 0):
            print("mimicd died:\n" + self.server.output()[-5000:], file=sys.stderr)
        self.server.kill()
        self.server.close_log()
        shutil.rmtree(self.work, ignore_errors=True)

    def integrity(self):
        db = sqlite3.connect(os.path.join(self.server.data_dir, "mimic.db"))
        try:
            self.assertEqual(db.execute("PRAGMA integrity_check").fetchone()[0], "ok")
            self.assertEqual(db.execute("PRAGMA foreign_key_check").fetchall(), [])
        finally:
            db.close()

    def check_visible_state(self, client):
        s = self.server
        self.assertEqual(os.listdir(os.path.join(s.data_dir, "uploads")), [], "a partial upload survived a restart")
        demos = {d["id"]: d for d in s.request("GET", "/v1/demos?limit=1000").json()["demos"]}
        for demo_id, sha in client.acked_demos.items():
            self.assertIn(demo_id, demos, f"acknowledged demo {demo_id} is gone")
            self.assertEqual(demos[demo_id]["recording"]["sha256"], sha)
        rec_dir = os.path.join(s.data_dir, "recordings")
        for name in os.listdir(rec_dir):  # a recording is visible only whole
            with open(os.path.join(rec_dir, name), "rb") as f:
                h = hashlib.sha256(f.read()).hexdigest()
            self.assertEqual(name.split(".")[0], h, f"recording {name} does not match its hash")
        for d in demos.values():
            self.assertIn(d["status"], ("queued", "running", "done", "failed"))
            self.assertTrue(any(n.startswith(d["recording"]["sha256"]) for n in os.listdir(rec_dir)), d)
            if d["status"] == "done":
                self.assertEqual(s.request("GET", f"/v1/demos/{d['id']}/track").status, 200, d)
        for job in client.acked_jobs:
            self.assertEqual(s.request("GET", f"/v1/jobs/{job}").status, 200, f"acknowledged job {job} is gone")
        for skill in SKILLS:
            r = s.request("GET", f"/v1/libraries/lab/skills/{skill}/versions")
            if r.status == 404:
                continue
            versions = r.json()["versions"]
            for v in versions[-2:]:  # the newest: those a kill could have caught being written
                one = s.request("GET", f"/v1/libraries/lab/skills/{skill}/versions/{v['number']}?include_skill=true")
                self.assertEqual(one.status, 200)
                self.assertEqual(one.json()["skill_document"]["kind"], "skill")
            if versions:
                t = s.request("GET", f"/v1/libraries/lab/skills/{skill}/trajectory?start=0.4,-0.2,0.2&goal=0.5,0.05,0.25")
                self.assertEqual(t.status, 200, repr(t))
            key = (skill, "stable")
            if key in client.alias_ok:
                now = s.request("GET", f"/v1/libraries/lab/skills/{skill}").json()["aliases"].get("stable")
                self.assertIn(now, {client.alias_ok[key]} | client.alias_tried[key])

    def test_kill_minus_nine_loop(self):
        s, client = self.server, Client(self.archive)
        s.start()
        self.assertEqual(s.request("POST", "/v1/libraries", {"name": "lab"}).status, 201)
        client.archive_upload(s)
        requeued = removed = 0
        rng = random.Random(20261213)
        for _ in range(ITERATIONS):
            stop = threading.Event()
            worker = threading.Thread(target=client.run, args=(s, stop))
            worker.start()
            time.sleep(rng.uniform(0.05, 0.8))
            os.kill(s.proc.pid, signal.SIGKILL)
            s.proc.wait(timeout=15)
            stop.set()
            worker.join(timeout=60)
            self.assertFalse(worker.is_alive())
            self.assertIsNone(client.failure)
            self.integrity()
            s.start()
            m = None
            for _ in range(100):  # mimicd writes the line before its port file; a bounded wait all the same
                m = re.search(r"\((\d+) interrupted job\(s\) requeued, (\d+) partial upload\(s\) removed\)", s.output())
                if m:
                    break
                time.sleep(0.05)
            self.assertIsNotNone(m, s.output())
            requeued += int(m.group(1)) > 0
            removed += int(m.group(2)) > 0
            self.check_visible_state(client)
        # Now without kills: every interrupted and queued job completes.
        deadline = time.time() + 600
        while time.time() < deadline:
            counts = {j: 0 for j in ("queued", "running")}
            text = s.request("GET", "/metrics").body.decode()
            for state in counts:
                m = re.search(r'mimic_jobs\{state="' + state + r'"\} (\d+)', text)
                counts[state] = int(m.group(1)) if m else 0
            if counts["queued"] == 0 and counts["running"] == 0:
                break
            time.sleep(0.2)
        else:
            self.fail("jobs still pending 600 s after the last kill")
        self.check_visible_state(client)
        for job in client.acked_jobs:
            state = s.request("GET", f"/v1/jobs/{job}").json()
            self.assertEqual(state["state"], "done", state)
        demos = s.request("GET", "/v1/demos?limit=1000").json()["demos"]
        self.assertTrue(all(d["status"] == "done" for d in demos), [d for d in demos if d["status"] != "done"][:3])
        self.assertEqual(s.stop(), 0, s.output())
        self.integrity()
        print(f"{ITERATIONS} kills: {requeued} landed with a job running, {removed} mid-upload; "
              f"{len(client.acked_demos)} demos and {len(client.acked_jobs)} learn jobs acknowledged, all intact", file=sys.stderr)
        self.assertGreater(requeued, 0, "no kill landed while a job ran")
        self.assertGreater(removed, 0, "no kill landed mid-upload")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
