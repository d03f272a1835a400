#!/usr/bin/python3
"""mimic admin migrate: a library learned by mimicd on SQLite is copied into PostgreSQL and back
into a new data folder; a mimicd on the copy serves the same versions (same digests) and the same
trajectory bytes, a version learned from both demos its same spread and aligned demos (the
distribution copied too; no local demo ids). A copy onto a library that exists, or from nowhere, is refused in one line
with nothing written.
Needs the test PostgreSQL (MIMIC_TEST_POSTGRES_URL_FILE, tests/support/postgres.sh).
Usage: admin_migrate_test.py MIMIC MIMICD EXAMPLE_CSV"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server, new_postgres_database  # noqa: E402

MIMIC, MIMICD, CSV_PATH = sys.argv[1:4]
TRAJECTORY = "/v1/libraries/lab/skills/pick/trajectory?start=0.3,0.0,0.3&goal=0.4,0.1,0.2&dt=0.01"


def mimic(*args):
    return subprocess.run([MIMIC, *args], capture_output=True, text=True, timeout=120)


class AdminMigrate(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="mimic-migrate-")
        self.source = os.path.join(self.work, "source")
        self.copy = os.path.join(self.work, "copy")
        self.database = new_postgres_database(os.environ["MIMIC_TEST_POSTGRES_URL_FILE"])

    def tearDown(self):
        shutil.rmtree(self.work, ignore_errors=True)

    def served(self, data_dir):
        """Versions (number -> digest), aliases and a trajectory's bytes, as a mimicd on the folder serves them."""
        s = Server(MIMICD, data_dir=data_dir, args=["--database", ""]).start()
        try:
            versions = s.request("GET", "/v1/libraries/lab/skills/pick/versions").json()["versions"]
            skill = s.request("GET", "/v1/libraries/lab/skills/pick").json()
            spread = s.request("GET", TRAJECTORY + "&version=3&spread=1")
            self.assertEqual(spread.status, 200, spread.body)
            aligned = s.request("GET", "/v1/libraries/lab/skills/pick/versions/3/aligned_demos")
            self.assertEqual(aligned.status, 200, aligned.body)
            return ({v["number"]: v["digest"] for v in versions}, skill["aliases"], s.request("GET", TRAJECTORY + "&version=2").body,
                    spread.body, aligned.json())
        finally:
            s.stop()
            s.close_log()

    def test_a_library_goes_to_postgresql_and_back_unchanged(self):
        with open(CSV_PATH, "rb") as f:
            csv = f.read()
        s = Server(MIMICD, data_dir=self.source, args=["--database", ""]).start()
        try:
            self.assertEqual(s.request("POST", "/v1/libraries", {"name": "lab"}).status, 201)
            demos = []
            for i in range(2):
                up = s.request("POST", f"/v1/demos?format=csv&learn=lab/pick&name=d{i}", csv, content_type="text/csv").json()
                s.wait_job(s.wait_job(up["job"]["id"])["next_job"])
                demos.append(up["demo"]["id"])
            learned = s.request("POST", "/v1/libraries/lab/skills/pick/versions", {"demos": demos})
            self.assertEqual((learned.status, s.wait_job(learned.json()["job"]["id"])["result_version"]), (202, 3), learned.body)
            self.assertEqual(s.request("PUT", "/v1/libraries/lab/skills/pick/aliases/stable", {"version": 1}).status, 200)
        finally:
            s.stop()
            s.close_log()
        before = self.served(self.source)
        self.assertEqual(len(before[0]), 3)

        there = mimic("admin", "migrate", "--from", self.source, "--to", self.database)
        self.assertEqual(there.returncode, 0, there.stderr)
        self.assertIn("copied 1 library (1 skills, 3 versions); every version's digest verified", there.stdout)
        again = mimic("admin", "migrate", "--from", self.source, "--to", self.database)
        self.assertEqual(again.returncode, 1, again.stderr)
        self.assertEqual(len(again.stderr.strip().splitlines()), 1, again.stderr)
        self.assertIn("already has a library 'lab'", again.stderr)

        back = mimic("--json", "admin", "migrate", "--from", self.database, "--to", self.copy)
        self.assertEqual(back.returncode, 0, back.stderr)
        self.assertIn('"digests_verified":true', back.stdout.replace(" ", ""))
        after = self.served(self.copy)
        self.assertEqual(after[:4], before[:4])
        # The aligned demos as learning kept them; the copy has no local demos, so no demo ids.
        self.assertEqual([d.pop("demo_id") for d in after[4]["demos"]], [None, None])
        self.assertEqual([d.pop("demo_id") for d in before[4]["demos"]], demos)
        self.assertEqual(after[4], before[4])

        nowhere = mimic("admin", "migrate", "--from", os.path.join(self.work, "missing"), "--to", self.copy)
        self.assertEqual(nowhere.returncode, 1, nowhere.stderr)
        self.assertIn("--from", nowhere.stderr)
        unknown = mimic("admin", "migrate", "--from", self.source, "--to", self.copy, "--library", "other")
        self.assertEqual(unknown.returncode, 1, unknown.stderr)
        self.assertIn("no library 'other'", unknown.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
