#!/usr/bin/python3
"""Three mimicd instances on one PostgreSQL database and one recordings folder: uploads spread
round-robin are each done exactly once, every instance serves byte-identical trajectories, and
an instance killed (kill -9) in the middle of an extraction leaves its job to another, which
finishes it within the lease + 10 s; nothing acknowledged before the kill is lost.
Needs the test PostgreSQL (MIMIC_TEST_POSTGRES_URL_FILE, tests/support/postgres.sh).
Usage: test_instances.py MIMICD EXAMPLE_CSV MAKE_TEST_RECORDING HANDS_DIR"""
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "recording"))
import archives  # noqa: E402
from mimicd_harness import Server, new_postgres_database  # noqa: E402

MIMICD, CSV_PATH, MAKER, HANDS = sys.argv[1:5]
LEASE = 3  # seconds: short, so that a takeover is quick to test


def read(path):
    with open(path, "rb") as f:
        return f.read()


class Instances(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="mimic-instances-")
        self.database = new_postgres_database(os.environ["MIMIC_TEST_POSTGRES_URL_FILE"])
        self.recordings = os.path.join(self.work, "recordings")
        self.servers = [self.instance() for _ in range(3)]

    def tearDown(self):
        for s in self.servers:
            s.stop()
            s.close_log()
            shutil.rmtree(s.data_dir, ignore_errors=True)
        shutil.rmtree(self.work, ignore_errors=True)

    def instance(self):
        return Server(MIMICD, args=["--database", self.database, "--recordings-dir", self.recordings,
                                    "--job-lease", str(LEASE)])

    def wait(self, server, job_id, timeout):
        return server.wait_job(job_id, timeout=timeout)

    def test_round_robin_uploads_are_done_once_and_served_alike(self):
        for s in self.servers:
            s.start()
        a, b, c = self.servers
        self.assertEqual(a.request("POST", "/v1/libraries", {"name": "lab"}).status, 201)
        csv = read(CSV_PATH)
        jobs = []
        for i in range(9):
            s = self.servers[i % 3]
            r = s.request("POST", f"/v1/demos?format=csv&learn=lab/pick&name=demo{i}", csv, content_type="text/csv")
            self.assertEqual(r.status, 202, repr(r))
            jobs.append(r.json()["job"]["id"])
        learn_jobs = []
        for i, job in enumerate(jobs):
            done = self.wait(self.servers[(i + 1) % 3], job, 60)  # asked of another instance
            self.assertEqual((done["state"], done["attempts"]), ("done", 1), done)
            learn_jobs.append(done["next_job"])
        numbers = []
        for job in learn_jobs:
            done = self.wait(c, job, 60)
            self.assertEqual((done["state"], done["attempts"]), ("done", 1), done)
            numbers.append(done["result_version"])
        # Nine demos, one recording (stored once), nine versions numbered 1..9 without a gap.
        self.assertEqual(sorted(numbers), list(range(1, 10)))
        self.assertEqual(len(os.listdir(self.recordings)), 1)
        query = "/v1/libraries/lab/skills/pick/trajectory?version=5&start=0.3,0.0,0.3&goal=0.4,0.1,0.2&dt=0.01"
        bodies = [s.request("GET", query) for s in self.servers]
        for r in bodies:
            self.assertEqual(r.status, 200, repr(r))
        self.assertTrue(bodies[0].body == bodies[1].body == bodies[2].body)
        # An alias set through one instance is what the others resolve.
        self.assertEqual(b.request("PUT", "/v1/libraries/lab/skills/pick/aliases/stable", {"version": 7}).status, 200)
        for s in self.servers:
            self.assertEqual(s.request("GET", "/v1/libraries/lab/skills/pick").json()["aliases"]["stable"], 7)

    def test_a_killed_instances_extraction_is_finished_by_another(self):
        a, b, c = self.servers
        a.start()
        self.assertEqual(a.request("POST", "/v1/libraries", {"name": "lab"}).status, 201)
        folder = os.path.join(self.work, "long")
        subprocess.run([MAKER, HANDS, folder, "--frames", "150"], check=True, capture_output=True)
        body = read(archives.make_zip(folder, os.path.join(self.work, "long.zip")))
        up = a.request("POST", "/v1/demos?name=long&learn=lab/pick", body, content_type="application/zip")
        self.assertEqual(up.status, 202, repr(up))
        demo, job = up.json()["demo"]["id"], up.json()["job"]["id"]
        # Only a runs: once frames are coming, the extraction is a's, halfway.
        deadline = time.time() + 60
        while time.time() < deadline:
            progress = a.request("GET", f"/v1/demos/{demo}").json()["progress"]
            if 0 < progress["frames_done"] < progress["frames_total"]:
                break
            time.sleep(0.05)
        else:
            self.fail("the extraction did not start on the first instance")
        lease = a.request("GET", f"/v1/jobs/{job}").json()["lease"]
        self.assertTrue(lease["owner"].split(":")[1] == str(a.proc.pid) and lease["until"], lease)
        a.kill()
        killed = time.time()
        b.start()
        c.start()
        # Claimed again (a second attempt) once a's lease has run out: within the lease + 10 s.
        claimed = None
        while time.time() < killed + LEASE + 10:
            state = b.request("GET", f"/v1/jobs/{job}").json()
            if state["attempts"] == 2:
                claimed = time.time() - killed
                break
            time.sleep(0.05)
        self.assertIsNotNone(claimed, f"not claimed again within {LEASE + 10} s of the kill")
        # ...and not before: b, starting while a's lease still ran, left the job alone. (a renewed
        # its lease at most a third of a lease before the kill.)
        self.assertGreater(claimed, LEASE / 2, "claimed while the dead instance's lease still ran")
        held = b.request("GET", f"/v1/jobs/{job}").json()["lease"]
        self.assertIsNotNone(held)
        self.assertNotEqual(held["owner"], lease["owner"])  # another instance's now
        done = self.wait(b, job, 300)  # the extraction itself, from the start (slower when sanitized)
        self.assertEqual((done["state"], done["attempts"]), ("done", 2), done)
        self.assertIsNone(done["lease"])
        learn = self.wait(c, done["next_job"], 60)
        self.assertEqual((learn["state"], learn["result_version"]), ("done", 1), learn)
        self.assertEqual(c.request("GET", "/v1/libraries").json()["libraries"][0]["name"], "lab")  # acknowledged before


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
