#!/usr/bin/python3
"""mimicd's API end to end over HTTP on 127.0.0.1: every route, happy paths and errors, each
response held to the OpenAPI document; restart with pending and interrupted jobs; the data-folder
lock; a newer database refused; auth; upload limits; export -> import -> identical trajectories.
Usage: test_api.py MIMICD_BINARY EXAMPLE_CSV"""
import io
import json
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest
import zipfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mimicd_harness import Server, ServerTestCase, read_reply  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1], sys.argv[2]
CSV = open(EXAMPLE, "rb").read()
PAIRS = [((0.37, -0.34, 0.22), (0.51, 0.11, 0.31)), ((0.50, -0.25, 0.21), (0.50, 0.19, 0.30)),
         ((0.55, -0.34, 0.28), (0.50, 0.28, 0.32))]


def q(p):
    return ",".join(repr(v) for v in p)


class Api(ServerTestCase):
    MIMICD = MIMICD
    tests_run = 0

    def setUp(self):
        type(self).tests_run += 1

    @classmethod
    def tearDownClass(cls):
        # After every test of the class, whatever order they ran in (not when only some ran).
        missing = cls.contract.operations() - cls.contract.seen
        everything = cls.tests_run == len(unittest.TestLoader().getTestCaseNames(cls))
        super().tearDownClass()
        assert not (everything and missing), f"operations in the OpenAPI document that no test called: {sorted(missing)}"

    def learned_skill(self, lib="paper", skill="sponge-to-box"):
        """Creates the library if needed, uploads the example with learn=, waits, returns (demo, version)."""
        self.server.request("POST", "/v1/libraries", {"name": lib})
        r = self.call("POST", f"/v1/demos?learn={lib}/{skill}&name=example", CSV, 202, content_type="text/csv")
        demo = r.json()["demo"]["id"]
        extract = self.server.wait_job(r.json()["job"]["id"])
        self.assertEqual(extract["state"], "done", extract)
        job = self.server.wait_job(extract["next_job"])
        self.assertEqual(job["state"], "done", job)
        return demo, job["result_version"]

    # --- operations ------------------------------------------------------------------------------

    def test_ops_routes(self):
        self.assertEqual(self.call("GET", "/healthz", status=200).json(), {"status": "ok"})
        self.call("GET", "/readyz", status=200)
        metrics = self.call("GET", "/metrics", status=200).body.decode()
        self.assertIn("mimic_http_requests_total{", metrics)
        self.assertIn("mimic_http_request_duration_seconds_bucket{", metrics)
        self.assertIn('mimic_jobs{state="queued"}', metrics)
        self.assertIn("mimic_database_bytes ", metrics)
        # The build, the same in GET /v1/version, mimicd --version and the build_info metric.
        version = self.call("GET", "/v1/version", status=200).json()
        printed = subprocess.run([MIMICD, "--version"], capture_output=True, text=True, check=True).stdout.split()
        self.assertEqual(printed, ["mimicd", version["version"]])
        self.assertIn(f'mimic_build_info{{version="{version["version"]}",build_type="{version["build_type"]}"}} 1', metrics)
        self.assertEqual(version["skill_schema_version"], 1)
        spec = self.call("GET", "/v1/openapi.json", status=200).json()
        self.assertEqual(spec["openapi"], "3.1.0")
        self.assertIn("trajectory", spec["components"]["schemas"])
        self.assertEqual(self.server.request("GET", "/v1/nothing").status, 404)
        r = self.server.request("PUT", "/v1/demos")
        self.assertEqual(r.status, 405)
        self.assertIn("GET", r.headers["allow"])

    def test_libraries_skills_and_versions_are_paged_and_filtered(self):
        for name in ("page-a", "page-b", "page-c", "other"):
            self.server.request("POST", "/v1/libraries", {"name": name})
        first = self.call("GET", "/v1/libraries?prefix=page-&limit=2", status=200).json()
        self.assertEqual([l["name"] for l in first["libraries"]], ["page-a", "page-b"])
        self.assertEqual(first["next_after"], "page-b")
        rest = self.call("GET", "/v1/libraries?prefix=page-&limit=2&after=page-b", status=200).json()
        self.assertEqual(([l["name"] for l in rest["libraries"]], rest["next_after"]), (["page-c"], None))
        self.assertEqual(self.call("GET", "/v1/libraries?prefix=%25", status=200).json()["libraries"], [])  # data, not a pattern
        self.call("GET", "/v1/libraries?limit=0", status=400)
        demo, _ = self.learned_skill(lib="page-a", skill="one")
        self.learned_skill(lib="page-a", skill="two")
        self.call("PATCH", "/v1/libraries/page-a/skills/two", {"tags": {"robot": "panda"}}, 200)
        tagged = self.call("GET", "/v1/libraries/page-a/skills?tag=robot:panda", status=200).json()
        self.assertEqual([s["name"] for s in tagged["skills"]], ["two"])
        page = self.call("GET", "/v1/libraries/page-a/skills?limit=1", status=200).json()
        self.assertEqual(([s["name"] for s in page["skills"]], page["next_after"]), (["one"], "one"))
        after = self.call("GET", "/v1/libraries/page-a/skills?limit=1&after=one", status=200).json()
        self.assertEqual([s["name"] for s in after["skills"]], ["two"])
        self.error(self.call("GET", "/v1/libraries/page-a/skills?tag=robot"), 400, "tag")
        r = self.call("POST", "/v1/libraries/page-a/skills/one/versions", {"demo": demo, "params": {"bases": 40}}, 202)
        self.server.wait_job(r.json()["job"]["id"])
        v = self.call("GET", "/v1/libraries/page-a/skills/one/versions?limit=1", status=200).json()
        self.assertEqual(([x["number"] for x in v["versions"]], v["next_after"]), ([1], 1))
        v = self.call("GET", "/v1/libraries/page-a/skills/one/versions?limit=1&after=1", status=200).json()
        self.assertEqual([x["number"] for x in v["versions"]], [2])
        self.error(self.call("GET", "/v1/libraries/page-a/skills/one/versions?after=x"), 400, "after")

    def test_a_versions_description_and_tags(self):
        self.learned_skill(lib="described", skill="pick")
        path = "/v1/libraries/described/skills/pick/versions/1"
        before = self.call("GET", path, status=200)
        v = self.call("PATCH", path, {"description": "passed the bin test", "tags": {"cell": "3"}}, 200).json()
        self.assertEqual((v["description"], v["tags"]), ("passed the bin test", {"cell": "3"}))
        after = self.call("GET", path, status=200)
        self.assertEqual(after.json()["digest"], before.json()["digest"])
        self.assertNotEqual(after.headers["etag"], before.headers["etag"])  # the document changed
        self.error(self.call("PATCH", path, {"params": {}}), 400, "params")  # the content is immutable
        self.error(self.call("PATCH", path, {"tags": {"cell": 3}}), 400, "tags.cell")
        self.error(self.call("PATCH", "/v1/libraries/described/skills/pick/versions/9", {"description": "x"}), 404)
        exported = self.call("GET", "/v1/libraries/described/export", status=200).json()
        self.assertEqual(exported["skills"][0]["versions"][0]["tags"], {"cell": "3"})

    def test_a_one_demo_version_has_no_aligned_demos(self):
        # Versions learned from several demos: tests/api/test_aligned_demos.py.
        self.learned_skill(lib="single", skill="pick")
        self.error(self.call("GET", "/v1/libraries/single/skills/pick/versions/1/aligned_demos", status=422), 422, "version", "no_distribution")

    def test_unpinned_requests_follow_the_default_alias(self):
        demo, v1 = self.learned_skill(lib="defaults", skill="pick")
        base = "/v1/libraries/defaults/skills/pick"
        r = self.call("POST", f"{base}/versions", {"demo": demo, "params": {"bases": 40}}, 202)
        v2 = self.server.wait_job(r.json()["job"]["id"])["result_version"]
        query = f"{base}/trajectory?start={q(PAIRS[0][0])}&goal={q(PAIRS[0][1])}"
        served = lambda: int(self.call("GET", query, status=200).headers["x-mimic-skill-version"])  # noqa: E731
        self.assertEqual(served(), v2)  # no default alias: the latest
        self.error(self.call("PATCH", base, {"default_alias": "stable"}), 422, "default_alias", "unknown_alias")
        self.call("PUT", f"{base}/aliases/stable", {"version": v1}, 200)
        skill = self.call("PATCH", base, {"default_alias": "stable"}, 200).json()
        self.assertEqual(skill["default_alias"], "stable")
        self.assertEqual(served(), v1)
        r = self.call("POST", f"{base}/trajectories", {"requests": [{"start": list(PAIRS[0][0]), "goal": list(PAIRS[0][1])}]}, 200)
        self.assertEqual(r.json()["version"], v1)
        # Learning another version changes nothing a robot gets until the alias moves.
        r = self.call("POST", f"{base}/versions", {"demo": demo, "params": {"bases": 35}}, 202)
        self.server.wait_job(r.json()["job"]["id"])
        self.assertEqual(served(), v1)
        self.call("PUT", f"{base}/aliases/stable", {"version": v2}, 200)
        self.assertEqual(served(), v2)
        self.assertEqual(int(self.call("GET", query + f"&version={v1}", status=200).headers["x-mimic-skill-version"]), v1)
        self.error(self.call("DELETE", f"{base}/aliases/stable"), 409)  # the default stays resolvable
        exported = self.call("GET", "/v1/libraries/defaults/export", status=200).json()
        self.assertEqual(exported["skills"][0]["default_alias"], "stable")
        self.error(self.call("PATCH", base, {"default_alias": 3}), 400, "default_alias")
        self.assertIsNone(self.call("PATCH", base, {"default_alias": None}, 200).json()["default_alias"])
        self.call("DELETE", f"{base}/aliases/stable", status=204)

    def test_metrics_count_jobs_and_the_process(self):
        self.learned_skill(lib="metrics", skill="jobs-counted")
        text = self.call("GET", "/metrics", status=200).body.decode()
        samples = {}
        for line in text.splitlines():  # the text exposition format, line by line
            if line.startswith("# "):
                self.assertRegex(line, r"^# (HELP|TYPE) [a-z_]+ .+$")
                continue
            m = re.match(r'^([a-z_]+)(\{[a-z_]+="[^"]*"(?:,[a-z_]+="[^"]*")*\})? (\S+)$', line)
            self.assertIsNotNone(m, line)
            samples[m.group(1) + (m.group(2) or "")] = float(m.group(3))
        self.assertGreaterEqual(samples['mimic_jobs_finished_total{kind="extract",outcome="done"}'], 1)
        self.assertGreaterEqual(samples['mimic_jobs_finished_total{kind="learn",outcome="done"}'], 1)
        self.assertGreaterEqual(samples['mimic_job_duration_seconds_count{kind="learn"}'], 1)
        # Cumulative buckets that rise to the count; a learning from a CSV takes well under 5 s.
        bounds = ["0.1", "0.25", "0.5", "1", "2.5", "5", "10", "30", "60", "120", "300", "900", "+Inf"]
        counts = [samples[f'mimic_job_duration_seconds_bucket{{kind="learn",le="{b}"}}'] for b in bounds]
        self.assertEqual(counts, sorted(counts))
        self.assertEqual(counts[-1], samples['mimic_job_duration_seconds_count{kind="learn"}'])
        self.assertGreaterEqual(samples['mimic_job_duration_seconds_bucket{kind="learn",le="5"}'], 1)
        self.assertGreater(samples['mimic_job_duration_seconds_sum{kind="learn"}'], 0)
        self.assertGreater(samples["process_cpu_seconds_total"], 0)
        self.assertGreater(samples["process_resident_memory_bytes"], 1e6)
        self.assertGreater(samples["process_open_fds"], 3)
        self.assertLessEqual(samples["process_open_fds"], samples["process_max_fds"])
        self.assertLess(abs(samples["process_start_time_seconds"] - time.time()), 3600)

    # --- libraries -------------------------------------------------------------------------------

    def test_libraries(self):
        r = self.call("POST", "/v1/libraries", {"name": "lib-a", "description": "first"}, 201)
        self.assertEqual(r.headers["location"], "/v1/libraries/lib-a")
        self.call("POST", "/v1/libraries", {"name": "lib-a"}, 409)
        bad = self.call("POST", "/v1/libraries", {"name": "../etc"}, 400).json()
        self.assertEqual(bad["field"], "name")
        self.call("POST", "/v1/libraries", {"name": ""}, 400)
        self.call("POST", "/v1/libraries", {}, 400)
        self.call("POST", "/v1/libraries", b"{not json", 400, content_type="application/json")
        self.call("POST", "/v1/libraries", b"name=x", 415, content_type="application/x-www-form-urlencoded")
        names = [lib["name"] for lib in self.call("GET", "/v1/libraries", status=200).json()["libraries"]]
        self.assertIn("lib-a", names)
        got = self.call("GET", "/v1/libraries/lib-a", status=200).json()
        self.assertEqual(got["description"], "first")
        self.assertEqual(got["skills"], [])
        self.call("GET", "/v1/libraries/nope", status=404)
        self.call("GET", "/v1/libraries/bad%20name", status=400)
        self.call("DELETE", "/v1/libraries/lib-a", status=204)
        self.call("DELETE", "/v1/libraries/lib-a", status=404)

    # --- demos, jobs, versions, aliases ------------------------------------------------------------

    def test_upload_learn_version_alias_and_trajectories(self):
        demo, v1 = self.learned_skill()
        self.assertEqual(v1, 1)
        d = self.call("GET", f"/v1/demos/{demo}", status=200).json()
        self.assertEqual(d["status"], "done")
        self.assertEqual(d["report"]["frames_total"], 121)
        self.assertEqual(d["progress"], {"frames_done": 121, "frames_total": 121})
        listing = self.call("GET", "/v1/demos?limit=1000", status=200).json()
        self.assertIn(demo, [x["id"] for x in listing["demos"]])
        track = self.call("GET", f"/v1/demos/{demo}/track", status=200).json()
        self.assertEqual(track["kind"], "demonstration")
        self.assertEqual(len(track["t"]), 121)
        csv = self.call("GET", f"/v1/demos/{demo}/track?format=csv", status=200).body.decode()
        self.assertTrue(csv.startswith("t,x,y,z,qw,qx,qy,qz,grip\n"))
        self.call("GET", f"/v1/demos/{demo}/track?format=xml", status=400)
        # Fig. 4 is a hand track's; this demo is a trajectory (CSV).
        self.assertEqual(self.call("GET", f"/v1/demos/{demo}/track?format=svg", status=400).json()["field"], "format")

        # Identical demo + params: the existing version, at once.
        same = self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/versions", {"demo": demo}, 200).json()
        self.assertEqual(same["version"]["number"], 1)
        # Other params: version 2, through a job.
        r = self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/versions",
                      {"demo": demo, "params": {"bases": 40, "orientation": "dmp"}}, 202)
        job = self.server.wait_job(r.json()["job"]["id"])
        self.assertEqual(job["result_version"], 2)
        self.call("GET", f"/v1/jobs/{job['id']}", status=200)
        # Jobs listed by demo, kind and state, paged.
        mine = self.call("GET", f"/v1/jobs?demo={demo}", status=200).json()["jobs"]
        self.assertEqual([j["kind"] for j in mine], ["extract", "learn", "learn"])
        learns = self.call("GET", f"/v1/jobs?demo={demo}&kind=learn&state=done", status=200).json()["jobs"]
        self.assertEqual([j["id"] for j in learns], [j["id"] for j in mine[1:]])
        page = self.call("GET", f"/v1/jobs?demo={demo}&limit=1", status=200).json()
        self.assertEqual((len(page["jobs"]), page["next_after"]), (1, mine[0]["id"]))
        rest = self.call("GET", f"/v1/jobs?demo={demo}&after={page['next_after']}", status=200).json()
        # Only a queued job can be cancelled (tests/api/test_recordings_api.py cancels one).
        self.error(self.call("DELETE", f"/v1/jobs/{job['id']}"), 409)
        self.error(self.call("DELETE", "/v1/jobs/999999"), 404)
        self.assertEqual(([j["id"] for j in rest["jobs"]], rest["next_after"]), ([j["id"] for j in mine[1:]], None))
        self.assertEqual(self.call("GET", "/v1/jobs?state=sleeping", status=400).json()["field"], "state")
        self.assertEqual(self.call("GET", "/v1/jobs?kind=train", status=400).json()["field"], "kind")
        self.assertEqual(self.call("GET", "/v1/jobs?status=failed", status=400).json()["field"], "status")
        bad = self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/versions",
                        {"demo": demo, "params": {"bases": 1}}, 422).json()
        self.assertEqual(bad["field"], "params.bases")
        self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/versions", {"demo": 99999}, 404)
        self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/versions", {"params": {}}, 400)

        versions = self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/versions", status=200).json()["versions"]
        self.assertEqual([v["number"] for v in versions], [1, 2])
        self.assertEqual(versions[0]["lineage"]["demo_id"], demo)
        one = self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/versions/2?include_skill=true", status=200).json()
        self.assertEqual(one["params"]["bases"], 40)
        self.assertEqual(one["skill_document"]["kind"], "skill")
        self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/versions/7", status=404)
        self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/versions/x", status=404)

        self.call("PUT", "/v1/libraries/paper/skills/sponge-to-box/aliases/stable", {"version": 1}, 200)
        self.assertEqual(self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/aliases/stable", status=200).json(),
                         {"alias": "stable", "version": 1})
        self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/aliases/nope", status=404)
        self.call("PUT", "/v1/libraries/paper/skills/sponge-to-box/aliases/stable", {"version": 9}, 404)
        self.call("PUT", "/v1/libraries/paper/skills/sponge-to-box/aliases/stable", {"version": "1"}, 400)
        skill = self.call("GET", "/v1/libraries/paper/skills/sponge-to-box", status=200).json()
        self.assertEqual(skill["aliases"], {"stable": 1})
        self.assertEqual(skill["latest_version"], 2)
        self.call("PATCH", "/v1/libraries/paper/skills/sponge-to-box",
                  {"description": "the paper's task", "tags": {"robot": "panda"}}, 200)
        self.call("PATCH", "/v1/libraries/paper/skills/sponge-to-box", {"name": "x"}, 400)
        skills = self.call("GET", "/v1/libraries/paper/skills", status=200).json()["skills"]
        self.assertEqual(skills[0]["tags"], {"robot": "panda"})
        self.call("GET", "/v1/libraries/nope/skills", status=404)
        self.call("GET", "/v1/libraries/paper/skills/nope", status=404)

        # Trajectories: the three new start/goal pairs of the paper, each ending within 1 mm.
        for start, goal in PAIRS:
            for selector in ("", "&alias=stable", "&version=1"):
                r = self.call("GET", f"/v1/libraries/paper/skills/sponge-to-box/trajectory?start={q(start)}&goal={q(goal)}{selector}", status=200)
                t = r.json()
                end = t["position"][-1]
                self.assertLess(sum((a - b) ** 2 for a, b in zip(end, goal)) ** 0.5, 1e-3)
                self.assertEqual(t["position"][0], list(start))
                self.assertEqual(r.headers["x-mimic-skill-version"], "1" if selector else "2")
        base = f"/v1/libraries/paper/skills/sponge-to-box/trajectory?start={q(PAIRS[0][0])}&goal={q(PAIRS[0][1])}"
        csv = self.call("GET", base + "&format=csv&dt=0.02", status=200)
        self.assertTrue(csv.body.startswith(b"t,x,y,z,vx"))
        self.assertEqual(self.call("GET", base, headers={"Accept": "text/csv"}, status=200).headers["content-type"], "text/csv")
        # Accept: the preferred format the route serves, else 406 naming Accept.
        self.assertEqual(self.call("GET", base, headers={"Accept": "application/msgpack"}, status=200).headers["content-type"],
                         "application/msgpack")
        self.assertEqual(self.call("GET", base, headers={"Accept": "text/csv;q=0.5, application/json"}, status=200)
                         .headers["content-type"], "application/json")
        self.assertEqual(self.call("GET", base, headers={"Accept": "image/png"}, status=406).json()["field"], "Accept")
        self.assertEqual(self.call("GET", f"/v1/demos/{demo}/track", headers={"Accept": "image/png"}, status=406).json()["field"],
                         "Accept")
        only_json = self.server.request("GET", "/v1/libraries", headers={"Accept": "text/csv"})
        self.assertEqual((only_json.status, only_json.json()["code"]), (406, "not_acceptable"))
        self.call("GET", "/v1/libraries", headers={"Accept": "application/*"}, status=200)
        # ?format= wins over Accept; a write is done and answered whatever Accept says.
        self.call("GET", f"/v1/demos/{demo}/track?format=csv", headers={"Accept": "image/png"}, status=200)
        self.call("GET", base + "&format=csv", headers={"Accept": "image/png"}, status=200)
        self.call("POST", "/v1/libraries", {"name": "accept-csv"}, 201, headers={"Accept": "text/csv"})
        # ROS dmp's knobs: tau for duration, a start velocity.
        self.assertEqual(self.call("GET", base + "&tau=5", status=200).body, self.call("GET", base + "&duration=5", status=200).body)
        self.assertEqual(self.call("GET", base + "&tau=5&duration=5", status=400).json()["field"], "tau")
        moving = self.call("GET", base + "&start_velocity=0.1,0,-0.05", status=200).json()
        self.assertEqual(moving["velocity"][0], [0.1, 0, -0.05])
        self.assertEqual(self.call("GET", base + "&start_velocity=30,0,0", status=422).json()["field"], "start_velocity")
        # ...and a start time and segment (t_0, seg_length): samples timed from it, that long (the
        # raw DMP: limits=none). Within the Panda's limits a window from rest mid-movement is slowed
        # by the factor it needs, start time and segment with it (the same phase).
        window = self.call("GET", base + "&start_time=1.5&segment=0.5&dt=0.01&limits=none", status=200).json()
        self.assertEqual((window["t"][0], len(window["t"])), (1.5, 51))
        self.assertAlmostEqual(window["t"][-1], 2.0, places=9)
        self.assertEqual(window["limits"], "none")
        self.assertNotIn("feasibility", window)
        limited = self.call("GET", base + "&start_time=1.5&segment=0.5&dt=0.01", status=200).json()
        factor = limited["time_scaling"]["factor"]
        self.assertGreaterEqual(factor, 1)
        self.assertAlmostEqual(limited["t"][0], 1.5 * factor, delta=0.011)
        self.assertGreaterEqual(limited["t"][-1] - limited["t"][0], 0.5 - 1e-9)  # never shorter than asked
        self.assertTrue(limited["feasibility"]["within_limits"])
        self.assertEqual(self.call("GET", base + "&start_time=99", status=422).json()["field"], "start_time")
        self.assertEqual(self.call("GET", base + "&segment=0", status=400).json()["field"], "segment")
        mp = self.call("GET", base + "&format=msgpack", status=200)
        self.assertEqual(mp.headers["content-type"], "application/msgpack")
        self.call("GET", base + "&duration=8&dt=0.004&continue_past_tau=false", status=200)
        # On time by default: at most 1.1 tau (settling bounded), the distance left reported in the
        # document and, for CSV, in a header; the learned quality is against the CSV as given.
        on_time = self.call("GET", base, status=200)
        doc = on_time.json()
        version = self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/versions/2?include_skill=true", status=200).json()
        tau = version["skill_document"]["tau"]
        # (Settling is cut at 1.1 tau anyway; the eased ends, robot limits, add their own seconds.)
        eased = doc["time_scaling"]["eased_start"] + doc["time_scaling"]["eased_end"]
        self.assertEqual(doc["time_scaling"]["factor"], 1)
        self.assertLessEqual(doc["t"][-1], 1.05 * tau + eased)
        self.assertLessEqual(doc["goal_distance"], 1e-3)
        self.assertTrue(doc["reached_goal"])
        self.assertAlmostEqual(float(on_time.headers["x-mimic-goal-distance"]), doc["goal_distance"], delta=1e-9)
        self.assertEqual(version["skill_document"]["params"]["filter_window"], 1)
        self.assertEqual(version["skill_document"]["params"]["formulation"], "scaled")
        self.assertNotIn("filtered_reproduction_rmse", version["skill_document"]["quality"])
        creep = self.call("GET", base + "&goal_tolerance=0.000001&max_overtime=0.05", status=200).json()
        self.assertLessEqual(creep["t"][-1], 1.05 * tau + eased + 1e-9)
        # Numbers: 9 decimals by default, exact doubles with precision=full, fewer on request.
        default = self.call("GET", base, status=200).json()
        full = self.call("GET", base + "&precision=full", status=200).json()
        coarse = self.call("GET", base + "&precision=3", status=200).json()
        for i in range(0, len(full["t"]), 37):
            for a, b, c in zip(default["position"][i], full["position"][i], coarse["position"][i]):
                self.assertLessEqual(abs(a - b), 0.5e-9 + 1e-15)
                self.assertLessEqual(abs(c - b), 0.5e-3 + 1e-15)
        self.call("GET", base + "&precision=16", status=400)
        # Bad values, each naming its parameter.
        for query, field, status in [
            ("start=0.4,0.1&goal=0.5,0.1,0.3", "start", 400),
            ("start=0.4,0.1,nan&goal=0.5,0.1,0.3", "start", 400),
            ("start=0.4,0.1,inf&goal=0.5,0.1,0.3", "start", 400),
            ("start=0.4,0.1,1e400&goal=0.5,0.1,0.3", "start", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,1e6", "goal", 400),
            ("goal=0.5,0.1,0.3", "start", 400),
            ("start=0.4,0.1,0.2", "goal", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&dt=0", "dt", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&dt=0.0001&duration=3600", "dt", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&duration=-1", "duration", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&format=xml", "format", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&bogus=1", "bogus", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&version=1&alias=stable", "alias", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&start=1,1,1", "start", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&start_orientation=0,0,0,0", "start_orientation", 400),
            ("start=0.4,0.1,0.2&goal=0.5,0.1,0.3&goal_orientation=1,0,0,0&version=1", "goal_orientation", 422),
        ]:
            err = self.call("GET", f"/v1/libraries/paper/skills/sponge-to-box/trajectory?{query}", status=status).json()
            self.assertEqual(err["field"], field, query)
        self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/trajectory?start=0,0,0&goal=1,1,1&version=9", status=404)
        self.call("GET", "/v1/libraries/paper/skills/sponge-to-box/trajectory?start=0,0,0&goal=1,1,1&alias=nope", status=404)
        self.call("GET", "/v1/libraries/paper/skills/nope/trajectory?start=0,0,0&goal=1,1,1", status=404)
        # A goal orientation with the quaternion DMP version.
        self.call("GET", base + "&version=2&goal_orientation=0.5,0.5,0.5,0.5", status=200)

        # Batch.
        batch = {"alias": "stable", "requests": [{"start": list(s), "goal": list(g)} for s, g in PAIRS]}
        out = self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/trajectories", batch, 200).json()
        self.assertEqual(out["version"], 1)
        self.assertEqual(len(out["trajectories"]), 3)
        single = self.call("GET", f"/v1/libraries/paper/skills/sponge-to-box/trajectory?start={q(PAIRS[1][0])}&goal={q(PAIRS[1][1])}&alias=stable", status=200).json()
        self.assertEqual(out["trajectories"][1], single)
        knobs = {"alias": "stable", "requests": [{"start": list(PAIRS[0][0]), "goal": list(PAIRS[0][1]), "tau": 5,
                                                  "start_velocity": [0.1, 0, -0.05]},
                                                 {"start": list(PAIRS[0][0]), "goal": list(PAIRS[0][1]), "start_time": 1,
                                                  "segment": 0.2}]}
        moving, window = self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/trajectories", knobs, 200).json()["trajectories"]
        self.assertEqual((moving["velocity"][0], moving["t"][-1] >= 5), ([0.1, 0, -0.05], True))
        # (A window from rest: its start eased, the factor applied to its start time and length.)
        scaling = window["time_scaling"]
        self.assertAlmostEqual(window["t"][0], scaling["factor"], delta=1e-9)
        self.assertEqual(len(window["t"]), round((0.2 * scaling["factor"] + scaling["eased_start"]) / 0.01) + 1)
        self.assertEqual(scaling["eased_end"], 0)  # a segment is not the movement's end
        self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/trajectories", {"requests": []}, 400)
        err = self.call("POST", "/v1/libraries/paper/skills/sponge-to-box/trajectories",
                        {"requests": [{"start": [0, 0, 0]}]}, 422).json()
        self.assertEqual(err["field"], "requests[0].goal")

        # Deleting a demo a version depends on is refused, and nothing is lost.
        self.call("DELETE", f"/v1/demos/{demo}", status=409)
        self.call("GET", f"/v1/demos/{demo}", status=200)
        self.call("DELETE", "/v1/libraries/paper/skills/sponge-to-box/aliases/stable", status=204)
        self.call("DELETE", "/v1/libraries/paper/skills/sponge-to-box/aliases/stable", status=404)

    def test_trajectories_within_the_robots_limits(self):
        """Every trajectory within the Panda's limits by default, time-scaled where the duration
        asked for breaks one, the reply saying how; time_scaling=off refuses naming the limit and
        its peak; limits=none serves the raw DMP; space=joint a ROS-shaped joint trajectory; out
        of reach a 422 naming the first unreachable time (docs/robot.md)."""
        robot = self.call("GET", "/v1/robot", status=200).json()
        self.assertEqual((robot["name"], robot["joints"]["velocity"][4], robot["cartesian"]["rotation"]["velocity"]), ("panda", 2.61, 2.5))
        self.learned_skill("limits", "pick")
        path = "/v1/libraries/limits/skills/pick/trajectory"
        start, goal = PAIRS[0]
        base = f"{path}?start={q(start)}&goal={q(goal)}"
        # As asked: within every limit, the peaks and margins of each in the reply.
        doc = self.call("GET", base, status=200).json()
        self.assertEqual(doc["limits"], "panda")
        self.assertEqual(doc["time_scaling"]["factor"], 1)
        self.assertIsNone(doc["time_scaling"]["binding_limit"])
        f = doc["feasibility"]
        self.assertTrue(f["within_limits"] and f["joints_checked"])
        self.assertEqual(len(f["start_q"]), 7)
        self.assertEqual(len(f["peaks"]), 12)
        for name, p in f["peaks"].items():
            self.assertTrue(p["within"], name)
            if name != "joint_position":
                self.assertAlmostEqual(p["margin"], p["limit"] - p["peak"], delta=1e-4 * p["limit"])
        self.assertEqual(f["peaks"]["rotational_velocity"]["limit"], 2.5)
        self.assertEqual(f["peaks"]["joint_torque_rate"]["limit"], 1000)
        self.assertGreaterEqual(f["peaks"]["joint_position"]["margin"], f["peaks"]["joint_position"]["required_margin"])
        # The movement starts and ends at rest (the eased ends).
        self.assertEqual(doc["velocity"][0], [0, 0, 0])
        self.assertEqual(doc["acceleration"][0], [0, 0, 0])
        self.assertEqual(doc["velocity"][-1], [0, 0, 0])
        # Asked for in 0.8 s: too fast; served slower by the least factor that fits, never shorter.
        fast = self.call("GET", base + "&duration=0.8", status=200)
        d = fast.json()
        s = d["time_scaling"]
        self.assertGreater(s["factor"], 1.2)
        self.assertIn(s["binding_limit"], f["peaks"])
        self.assertAlmostEqual(s["duration"], 0.8 * s["factor"], delta=1e-4)
        self.assertGreaterEqual(d["t"][-1] - d["t"][0], s["duration"] - 1e-9)
        self.assertTrue(d["feasibility"]["within_limits"])
        binding = d["feasibility"]["peaks"][s["binding_limit"]]
        self.assertGreater(binding["peak"] / binding["limit"], 0.9)  # the factor is the least that fits
        self.assertAlmostEqual(float(fast.headers["x-mimic-time-scale"]), s["factor"], delta=1e-5)
        self.assertEqual(fast.headers["x-mimic-binding-limit"], s["binding_limit"])
        self.assertEqual(fast.headers["x-mimic-within-limits"], "true")
        # Asked again: the same bytes (the plan is remembered, not computed again).
        self.assertEqual(self.call("GET", base + "&duration=0.8", status=200).body, fast.body)
        # time_scaling=off: refused, naming the limit and its peak.
        off = self.call("GET", base + "&duration=0.8&time_scaling=off", status=422).json()
        self.assertEqual((off["code"], off["field"]), ("limit_exceeded", "duration"))
        self.assertIn("peaks at", off["detail"])
        self.assertTrue(any(name in off["detail"] for name in f["peaks"]), off["detail"])
        # limits=none: the raw DMP, as fast as asked.
        raw = self.call("GET", base + "&duration=0.8&limits=none", status=200).json()
        self.assertEqual(raw["limits"], "none")
        self.assertNotIn("time_scaling", raw)
        self.assertLessEqual(raw["t"][-1], 0.8 * 1.1 + 1e-9)
        self.assertEqual(self.call("GET", base + "&limits=ur5", status=400).json()["field"], "limits")
        self.assertEqual(self.call("GET", base + "&time_scaling=maybe", status=400).json()["field"], "time_scaling")
        self.assertEqual(self.call("GET", base + "&limits=none&time_scaling=off", status=400).json()["field"], "time_scaling")
        # Out of reach: 422 naming the first unreachable time.
        far = self.call("GET", f"{path}?start={q(start)}&goal=1.4,0,0.3", status=422).json()
        self.assertEqual((far["code"], far["field"]), ("unreachable", "goal"))
        self.assertRegex(far["detail"], r"at t = \d+\.\d{3} s")
        self.assertEqual(self.call("GET", f"{path}?start=1.5,0,0.3&goal={q(goal)}", status=422).json()["code"], "unreachable")
        # space=joint: a ROS JointTrajectory (joint names, points with time_from_start).
        joint = self.call("GET", base + "&space=joint&dt=0.01", status=200).json()
        self.assertEqual(joint["kind"], "joint_trajectory")
        self.assertEqual(joint["joint_names"], [f"panda_joint{i}" for i in range(1, 8)])
        self.assertEqual(len(joint["points"]), len(doc["t"]))
        self.assertEqual(len(joint["gripper"]), len(doc["t"]))
        p0, p1 = joint["points"][0], joint["points"][1]
        self.assertEqual(p0["time_from_start"], {"sec": 0, "nanosec": 0})
        self.assertEqual(p1["time_from_start"], {"sec": 0, "nanosec": 10000000})
        for a, b in zip(p0["positions"], f["start_q"]):
            self.assertAlmostEqual(a, b, delta=1e-5)
        self.assertEqual(joint["time_scaling"], doc["time_scaling"])
        csv = self.call("GET", base + "&space=joint&format=csv", status=200).body.decode().splitlines()
        self.assertEqual(csv[0].split(",")[:2] + csv[0].split(",")[-2:], ["t", "q1", "qdd7", "gripper"])
        self.assertEqual(len(csv) - 1, len(doc["t"]))
        self.assertEqual(self.call("GET", base + "&space=joint&format=svg", status=400).json()["field"], "format")
        self.assertEqual(self.call("GET", base + "&space=polar", status=400).json()["field"], "space")
        far_joint = self.call("GET", f"{path}?start={q(start)}&goal=1.4,0,0.3&space=joint&limits=none", status=422).json()
        self.assertEqual(far_joint["code"], "unreachable")
        # The batch: the same limits, per request, its failures naming the request.
        batch = self.call("POST", "/v1/libraries/limits/skills/pick/trajectories",
                          {"requests": [{"start": list(start), "goal": list(goal)},
                                        {"start": list(start), "goal": list(goal), "duration": 0.8}]}, 200).json()
        self.assertEqual(batch["trajectories"][0]["time_scaling"]["factor"], 1)
        self.assertAlmostEqual(batch["trajectories"][1]["time_scaling"]["factor"], s["factor"], delta=1e-9)
        refused = self.call("POST", "/v1/libraries/limits/skills/pick/trajectories",
                            {"requests": [{"start": list(start), "goal": list(goal), "duration": 0.8}], "time_scaling": "off"}, 422).json()
        self.assertEqual((refused["code"], refused["field"]), ("limit_exceeded", "requests[0].duration"))
        raw_batch = self.call("POST", "/v1/libraries/limits/skills/pick/trajectories",
                              {"requests": [{"start": list(start), "goal": list(goal)}], "limits": "none"}, 200).json()
        self.assertEqual(raw_batch["trajectories"][0]["limits"], "none")

    def test_etags_not_modified_and_head(self):
        demo, _ = self.learned_skill("cache", "skill")
        base = f"/v1/libraries/cache/skills/skill/trajectory?start={q(PAIRS[0][0])}&goal={q(PAIRS[0][1])}"
        pinned = self.call("GET", base + "&version=1", status=200)
        etag = pinned.headers["etag"]
        # Revalidated, never immutable: a library deleted and learned again reuses version numbers.
        self.assertEqual((pinned.headers["cache-control"], pinned.headers["vary"]), ("no-cache", "Accept"))
        again = self.call("GET", base + "&version=1", status=200)
        self.assertEqual((again.headers["etag"], again.body), (etag, pinned.body))  # the same bytes
        for header in (etag, f"W/{etag}", f'"other", {etag}', "*"):
            r = self.call("GET", base + "&version=1", headers={"If-None-Match": header}, status=304)
            self.assertEqual((r.body, r.headers["etag"]), (b"", etag))
            self.assertNotIn("content-length", r.headers)
        self.call("GET", base + "&version=1", headers={"If-None-Match": '"other"'}, status=200)
        # Another format (by Accept, on the same URL) or query is another tag.
        by_accept = self.call("GET", base + "&version=1", headers={"Accept": "text/csv"}, status=200)
        self.assertNotEqual(by_accept.headers["etag"], etag)
        self.call("GET", base + "&version=1", headers={"Accept": "text/csv", "If-None-Match": etag}, status=200)
        self.assertNotIn("vary", self.call("GET", base + "&version=1&format=csv", status=200).headers)
        self.assertNotEqual(self.call("GET", base + "&version=1&dt=0.02", status=200).headers["etag"], etag)
        latest = self.call("GET", base, status=200)
        # A new latest version changes the unpinned reply, and its tag.
        r = self.call("POST", "/v1/libraries/cache/skills/skill/versions", {"demo": demo, "params": {"bases": 20}}, 202)
        self.server.wait_job(r.json()["job"]["id"])
        self.call("GET", base, headers={"If-None-Match": latest.headers["etag"]}, status=200)
        # A version's document: tagged by its bytes, 304 on its tag.
        v = self.call("GET", "/v1/libraries/cache/skills/skill/versions/1", status=200)
        self.assertEqual(v.headers["cache-control"], "no-cache")
        self.call("GET", "/v1/libraries/cache/skills/skill/versions/1", headers={"If-None-Match": v.headers["etag"]}, status=304)
        with_skill = self.call("GET", "/v1/libraries/cache/skills/skill/versions/1?include_skill=true", status=200)
        self.assertNotEqual(with_skill.headers["etag"], v.headers["etag"])
        # HEAD: the GET's status and headers, no body.
        head = self.server.request("HEAD", base + "&version=1")
        self.assertEqual((head.status, head.body), (200, b""))
        self.assertEqual(int(head.headers["content-length"]), len(pinned.body))
        self.assertEqual(head.headers["etag"], etag)
        self.assertEqual(self.server.request("HEAD", base + "&version=1", headers={"If-None-Match": etag}).status, 304)
        self.assertEqual(self.server.request("HEAD", "/v1/libraries/cache/skills/nope").status, 404)
        self.assertEqual(self.server.request("HEAD", "/healthz").status, 200)

    def test_euler_orientation_version_reaches_a_goal_orientation(self):
        demo, _ = self.learned_skill("euler", "skill")
        r = self.call("POST", "/v1/libraries/euler/skills/skill/versions",
                      {"demo": demo, "params": {"orientation": "euler"}}, 202)
        version = self.server.wait_job(r.json()["job"]["id"])["result_version"]
        doc = self.call("GET", f"/v1/libraries/euler/skills/skill/versions/{version}?include_skill=true", status=200).json()
        self.assertEqual(doc["params"]["orientation"], "euler")
        self.assertEqual(len(doc["skill_document"]["orientation"]["euler_weights"]), 3)
        # A goal orientation 109 deg from the demo's: the paper's modified form arrives late, 2.6 deg
        # short (docs/dmp.md#orientation-orientation), where the demo's own goal would leave all 109.
        goal = (0.5, 0.5, 0.5, 0.5)
        base = f"/v1/libraries/euler/skills/skill/trajectory?start={q(PAIRS[0][0])}&goal={q(PAIRS[0][1])}&version={version}"

        def degrees_left(t):
            dot = abs(sum(a * b for a, b in zip(t["orientation"][-1], goal)))
            return 2 * math.degrees(math.acos(min(1.0, dot)))
        self.assertGreater(degrees_left(self.call("GET", base, status=200).json()), 100)
        self.assertLess(degrees_left(self.call("GET", base + f"&goal_orientation={q(goal)}", status=200).json()), 3.5)

    def test_orientation_follows_the_heading_when_asked(self):
        """orientation_follows (docs/dmp.md "Scaled, exactly"): by default the served orientation
        is the demo's (the paper's); heading, asked on the upload's query or in a version's params,
        turns it with the path's heading; the skill document records it; a bad value is a 400
        naming it."""
        self.server.request("POST", "/v1/libraries", {"name": "follows"})
        r = self.call("POST", "/v1/demos?learn=follows/pick&name=example&orientation_follows=heading", CSV, 202, content_type="text/csv")
        demo = r.json()["demo"]["id"]
        job = self.server.wait_job(self.server.wait_job(r.json()["job"]["id"])["next_job"])
        turned = job["result_version"]
        r = self.call("POST", "/v1/libraries/follows/skills/pick/versions", {"demo": demo}, 202)
        kept = self.server.wait_job(r.json()["job"]["id"])["result_version"]
        docs = {v: self.call("GET", f"/v1/libraries/follows/skills/pick/versions/{v}?include_skill=true", status=200).json()
                for v in (kept, turned)}
        self.assertEqual(docs[kept]["params"]["orientation_follows"], "demo")
        self.assertEqual(docs[turned]["params"]["orientation_follows"], "heading")
        sk = docs[turned]["skill_document"]["position"]
        start, goal = PAIRS[0]
        heading = lambda a, b: math.degrees(math.atan2(b[1] - a[1], b[0] - a[0]))  # noqa: E731
        turn = heading(start, goal) - heading(sk["start"], sk["goal"])
        first = {}
        for v in (kept, turned):
            t = self.call("GET", f"/v1/libraries/follows/skills/pick/trajectory?start={q(start)}&goal={q(goal)}&version={v}",
                          status=200).json()
            first[v] = t["orientation"][0]
        dot = abs(sum(a * b for a, b in zip(first[kept], first[turned])))
        between = 2 * math.degrees(math.acos(min(1.0, dot)))
        self.assertGreater(abs(turn), 5)  # the pair turns the path: the test would hold for no turn otherwise
        self.assertAlmostEqual(between, abs(turn), delta=0.3 * abs(turn))
        bad = self.call("POST", "/v1/libraries/follows/skills/pick/versions", {"demo": demo, "params": {"orientation_follows": "sideways"}})
        self.assertIn(bad.status, (400, 422))
        self.assertIn("orientation_follows", bad.json()["field"])

    def test_grip_approach_is_a_learning_parameter(self):
        """grip_approach (docs/dmp.md#grip-approach): hand by default, path when asked on the
        upload's query; the skill document records it; a bad value is a 4xx naming it, and the
        library keeps what it had."""
        self.server.request("POST", "/v1/libraries", {"name": "grip"})
        r = self.call("POST", "/v1/demos?learn=grip/pick&name=example", CSV, 202, content_type="text/csv")
        demo = r.json()["demo"]["id"]
        hand = self.server.wait_job(self.server.wait_job(r.json()["job"]["id"])["next_job"])["result_version"]
        r = self.call("POST", "/v1/libraries/grip/skills/pick/versions", {"demo": demo, "params": {"grip_approach": "path"}}, 202)
        path = self.server.wait_job(r.json()["job"]["id"])["result_version"]
        for v, want in ((hand, "hand"), (path, "path")):
            doc = self.call("GET", f"/v1/libraries/grip/skills/pick/versions/{v}?include_skill=true", status=200).json()
            self.assertEqual(doc["params"]["grip_approach"], want)
            self.assertEqual(doc["skill_document"]["params"]["grip_approach"], want)
        bad = self.call("POST", "/v1/demos?learn=grip/pick&name=example&grip_approach=sideways", CSV, content_type="text/csv")
        self.assertIn(bad.status, (400, 422))
        self.assertIn("grip_approach", bad.json()["field"])
        versions = self.call("GET", "/v1/libraries/grip/skills/pick/versions", status=200).json()
        self.assertEqual(len(versions["versions"]), 2)

    def test_export_import_gives_identical_trajectories(self):
        demo, _ = self.learned_skill("exp", "skill")
        self.call("PUT", "/v1/libraries/exp/skills/skill/aliases/stable", {"version": 1}, 200)
        doc = self.call("GET", "/v1/libraries/exp/export", status=200)
        other = Server(MIMICD).start()
        try:
            self.call("POST", "/v1/libraries/import", doc.body, 201, server=other, content_type="application/json")
            self.call("POST", "/v1/libraries/import", doc.body, 409, server=other, content_type="application/json")
            for start, goal in PAIRS:
                path = f"/v1/libraries/exp/skills/skill/trajectory?start={q(start)}&goal={q(goal)}&alias=stable"
                self.assertEqual(self.server.request("GET", path).body, other.request("GET", path).body)
            tampered = json.loads(doc.body)
            tampered["library"]["name"] = "exp2"
            tampered["skills"][0]["versions"][0]["skill"]["tau"] = 99.0
            err = self.call("POST", "/v1/libraries/import", tampered, 422, server=other).json()
            self.assertIn("digest", err["field"])
            self.call("GET", "/v1/libraries/exp2", status=404, server=other)
        finally:
            self.assertEqual(other.stop(), 0)
            shutil.rmtree(other.data_dir, ignore_errors=True)

    def test_upload_errors_and_content_addressing(self):
        self.call("POST", "/v1/demos", CSV, 415)  # no format, no Content-Type
        self.call("POST", "/v1/demos?format=bag", CSV, 415, content_type="application/x-rosbag")
        self.call("POST", "/v1/demos", CSV, 415, content_type="application/zip")
        # A declared CSV or JSON whose bytes are an archive or a bag: refused before any job, with
        # the media type to send it as (the zip once failed later, "unknown column 'PK...'").
        before = len(self.call("GET", "/v1/jobs?limit=1000", status=200).json()["jobs"])
        zipped = io.BytesIO()
        with zipfile.ZipFile(zipped, "w") as z:
            z.writestr("demo.csv", CSV)
        for ctype, body, media in (("text/csv", zipped.getvalue(), "application/zip"),
                                   ("application/json", b"#ROSBAG V2.0\n" + bytes(64), "application/x-rosbag")):
            err = self.call("POST", "/v1/demos", body, 415, content_type=ctype).json()
            self.assertEqual((err["code"], err["field"]), ("unsupported_format", "body"))
            self.assertIn(media, err["detail"])
        self.assertEqual(len(self.call("GET", "/v1/jobs?limit=1000", status=200).json()["jobs"]), before)
        self.call("POST", "/v1/demos?format=csv", b"", 400, content_type="text/csv")
        self.call("POST", "/v1/demos?format=csv&learn=nolib/skill", CSV, 404, content_type="text/csv")
        self.call("POST", "/v1/demos?format=csv&learn=noslash", CSV, 400, content_type="text/csv")
        self.call("POST", "/v1/demos?format=csv&bases=10", CSV, 400, content_type="text/csv")  # params without learn=
        self.server.request("POST", "/v1/libraries", {"name": "uplib"})
        err = self.call("POST", "/v1/demos?format=csv&learn=uplib/s&bases=1", CSV, 422, content_type="text/csv").json()
        self.assertEqual(err["field"], "bases")  # as the query names it
        first = self.call("POST", "/v1/demos?format=csv&name=twice", CSV, 202, content_type="text/csv").json()
        # The same upload again (a retry): the same demo and job, 200, nothing queued.
        again = self.call("POST", "/v1/demos?format=csv&name=twice", CSV, 200, content_type="text/csv").json()
        self.assertEqual((again["demo"]["id"], again["job"]["id"], again["reused"]), (first["demo"]["id"], first["job"]["id"], True))
        self.assertTrue(again["recording"]["already_stored"])
        # Asked otherwise, or another name: a new demo of the same stored recording.
        fresh = self.call("POST", "/v1/demos?format=csv&name=twice&reuse=false", CSV, 202, content_type="text/csv").json()
        other = self.call("POST", "/v1/demos?format=csv&name=thrice", CSV, 202, content_type="text/csv").json()
        self.assertEqual(len({first["demo"]["id"], fresh["demo"]["id"], other["demo"]["id"]}), 3)
        self.assertEqual(first["recording"]["sha256"], other["recording"]["sha256"])
        # With a learn target: the same target and parameters reuse, others do not.
        taught = self.call("POST", "/v1/demos?format=csv&name=t&learn=uplib/s&bases=12", CSV, 202, content_type="text/csv").json()
        self.assertEqual(self.call("POST", "/v1/demos?format=csv&name=t&learn=uplib/s&bases=12", CSV, 200, content_type="text/csv").json()["demo"]["id"],
                         taught["demo"]["id"])
        self.assertNotEqual(self.call("POST", "/v1/demos?format=csv&name=t&learn=uplib/s&bases=13", CSV, 202, content_type="text/csv").json()["demo"]["id"],
                            taught["demo"]["id"])
        # A chunked upload is taken as one with a Content-Length: the same recording, stored once.
        chunks = [CSV[i:i + 700] for i in range(0, len(CSV), 700)]
        with socket.create_connection(("127.0.0.1", self.server.port), timeout=30) as sock:
            sock.sendall(b"POST /v1/demos?format=csv&name=chunked HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                         b"Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n")
            for c in chunks:
                sock.sendall(b"%x\r\n" % len(c) + c + b"\r\n")
            sock.sendall(b"0\r\n\r\n")
            reply = sock.makefile("rb").read()
        self.assertTrue(reply.startswith(b"HTTP/1.1 202"), reply[:300])
        chunked = json.loads(reply.split(b"\r\n\r\n", 1)[1])
        self.assertEqual(chunked["recording"]["sha256"], first["recording"]["sha256"])
        self.assertEqual(chunked["recording"]["size"], len(CSV))
        self.assertEqual(self.server.wait_job(chunked["job"]["id"])["state"], "done")
        # Malformed chunks: 400, nothing stored. No body at all (neither framing): 411.
        for framing, status in [(b"Transfer-Encoding: chunked\r\n\r\nzz\r\nabc\r\n", b"400"), (b"\r\n", b"411")]:
            with socket.create_connection(("127.0.0.1", self.server.port), timeout=30) as sock:
                sock.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n" + framing)
                reply = read_reply(sock, 5)
            self.assertTrue(reply.startswith(b"HTTP/1.1 " + status), reply[:300])
        rec_dir = os.path.join(self.server.data_dir, "recordings")
        self.assertEqual(len([f for f in os.listdir(rec_dir) if f.startswith(first["recording"]["sha256"])]), 1)
        self.assertEqual(os.listdir(os.path.join(self.server.data_dir, "uploads")), [])
        # A malformed recording: the job and the demo fail with the line at fault.
        bad = self.call("POST", "/v1/demos?format=csv", b"t,x,y,z\n0,0.1,0.2,0.3\n0.1,0.1,oops,0.3\n", 202, content_type="text/csv").json()
        job = self.server.wait_job(bad["job"]["id"])
        self.assertEqual(job["state"], "failed")
        self.assertIn("line 3", job["error"]["message"])
        d = self.call("GET", f"/v1/demos/{bad['demo']['id']}", status=200).json()
        self.assertEqual(d["status"], "failed")
        self.call("GET", f"/v1/demos/{bad['demo']['id']}/track", status=409)
        self.call("POST", "/v1/libraries/uplib/skills/s/versions", {"demo": bad["demo"]["id"]}, 409)
        bad_file = os.path.join(rec_dir, bad["demo"]["recording"]["sha256"] + ".csv")
        self.assertTrue(os.path.exists(bad_file))
        self.call("DELETE", f"/v1/demos/{bad['demo']['id']}", status=204)
        self.assertFalse(os.path.exists(bad_file))  # no other demo used these bytes
        self.call("GET", f"/v1/demos/{bad['demo']['id']}", status=404)
        self.call("GET", "/v1/demos/abc", status=404)
        self.call("GET", "/v1/jobs/0", status=404)
        self.call("GET", "/v1/demos?limit=0", status=400)
        # Bytes that are not UTF-8, echoed in an error or given as a name, never break a reply.
        err = self.call("GET", "/v1/libraries/uplib/skills/s/trajectory?start=%FF%FE,1,2&goal=1,1,1", status=400).json()
        self.assertEqual(err["field"], "start")
        self.call("POST", "/v1/demos?format=csv&name=%C3%28", CSV, 400, content_type="text/csv")
        junk = self.call("POST", "/v1/demos?format=csv", bytes(range(256)) * 8, 202, content_type="text/csv").json()
        self.assertEqual(self.server.wait_job(junk["job"]["id"])["state"], "failed")
        self.call("GET", f"/v1/demos/{junk['demo']['id']}", status=200)
        # A JSON demonstration document uploads too.
        doc = {"kind": "demonstration", "schema_version": 1, "t": [i / 30 for i in range(40)],
               "position": [[0.3 + 0.005 * i, 0.0, 0.2] for i in range(40)],
               "orientation": [[1, 0, 0, 0]] * 40, "grip": [0] * 40}
        up = self.call("POST", "/v1/demos", json.dumps(doc).encode(), 202, content_type="application/json").json()
        self.assertEqual(self.server.wait_job(up["job"]["id"])["state"], "done")

    def test_web_face_is_served_with_its_policy_and_needs_no_token(self):
        page = self.call("GET", "/", status=200)
        self.assertTrue(page.headers["content-type"].startswith("text/html"))
        self.assertIn(b'<script type="module" src="/ui/app.js">', page.body)
        csp = page.headers["content-security-policy"]
        self.assertIn("script-src 'self'", csp)
        self.assertNotIn("unsafe-inline", csp)
        self.assertIn("frame-ancestors 'none'", csp)
        self.assertEqual(page.headers["x-content-type-options"], "nosniff")
        script = self.call("GET", "/ui/app.js", status=200)
        self.assertTrue(script.headers["content-type"].startswith("text/javascript"))
        self.assertEqual(self.call("GET", "/ui/style.css", status=200).headers["content-type"], "text/css; charset=utf-8")
        # A strong ETag: the same bytes are answered 304.
        again = self.call("GET", "/ui/app.js", headers={"If-None-Match": script.headers["etag"]}, status=304)
        self.assertEqual(again.body, b"")
        self.assertEqual(self.error(self.call("GET", "/ui/no-such.js"), 404)["field"], "file")
        # Frames: a trajectory demo has none, a frame past nothing is refused by its name.
        demo, _ = self.learned_skill("webface", "frames")
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{demo}/frames/0"), 404)["code"], "no_frames")
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{demo}/frames/x"), 404)["field"], "n")
        # With reads behind the token, the page still loads (it then asks for the token).
        s = Server(MIMICD, args=["--token", "s3cret", "--token-for-reads"]).start()
        try:
            self.assertEqual(s.request("GET", "/").status, 200)
            self.assertEqual(s.request("GET", "/ui/api.js").status, 200)
            self.assertEqual(s.request("GET", "/v1/demos").status, 401)
        finally:
            s.stop()
            shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_archived_versions_and_deleted_skills(self):
        self.server.request("POST", "/v1/libraries", {"name": "arch"})
        for i in (1, 2):
            r = self.call("POST", f"/v1/demos?learn=arch/pick&name=a{i}&bases={20 + i}", CSV, 202, content_type="text/csv").json()
            self.assertEqual(self.server.wait_job(self.server.wait_job(r["job"]["id"])["next_job"])["state"], "done")
        base = "/v1/libraries/arch/skills/pick"
        query = "/trajectory?start=0.4,-0.3,0.2&goal=0.5,0.2,0.3"
        self.assertEqual(self.call("GET", base + query, status=200).headers["x-mimic-skill-version"], "2")
        v2 = self.call("PATCH", base + "/versions/2", {"archived": True}, 200).json()
        self.assertTrue(v2["archived"])
        self.assertEqual(self.call("GET", base + query, status=200).headers["x-mimic-skill-version"], "1")
        self.call("GET", base + query + "&version=2", status=200)  # by number: still served
        self.assertEqual(self.call("PUT", base + "/aliases/stable", {"version": 2}, 409).json()["code"], "conflict")
        self.call("PUT", base + "/aliases/stable", {"version": 1}, 200)
        err = self.call("PATCH", base + "/versions/1", {"archived": True, "description": "x"}, 409).json()
        self.assertIn("alias 'stable'", err["detail"])
        self.assertEqual(self.call("GET", base + "/versions/1", status=200).json()["description"], "")  # nothing changed
        self.call("PATCH", base + "/versions/1", {"archived": "yes"}, 400)
        self.assertEqual([v["archived"] for v in self.call("GET", base + "/versions", status=200).json()["versions"]], [False, True])
        self.call("PATCH", base + "/versions/2", {"archived": False}, 200)
        self.assertEqual(self.call("GET", base + query, status=200).headers["x-mimic-skill-version"], "2")
        # The skill deleted: its versions and aliases with it; then 404.
        self.call("DELETE", base, status=204)
        self.call("GET", base, status=404)
        self.call("GET", base + query + "&alias=stable", status=404)
        self.call("DELETE", base, status=404)

    def test_scoped_tokens(self):
        # Without --token no request needs one, so none is issued.
        self.error(self.call("POST", "/v1/tokens", {"name": "robot", "scope": "read"}), 409, code="auth_disabled")
        s = Server(MIMICD, args=["--token", "s3cret", "--token-for-reads"]).start()
        admin = {"Authorization": "Bearer s3cret"}
        try:
            issued = {}
            for scope in ("read", "write", "admin"):
                r = self.call("POST", "/v1/tokens", {"name": f"robot-{scope}", "scope": scope}, 201, server=s, headers=admin)
                self.assertRegex(r.json()["token"], r"^mimic_[0-9a-f]{12}_[0-9a-f]{64}$")
                self.assertEqual(r.headers["cache-control"], "no-store")
                issued[scope] = r.json()
            bearer = {k: {"Authorization": "Bearer " + v["token"]} for k, v in issued.items()}
            # What each scope may do: read < write < admin.
            self.call("GET", "/v1/libraries", status=200, server=s, headers=bearer["read"])
            r = self.call("POST", "/v1/libraries", {"name": "lab"}, 403, server=s, headers=bearer["read"])
            self.assertEqual((r.json()["code"], r.json()["field"]), ("insufficient_scope", "Authorization"))
            self.assertEqual(r.headers["www-authenticate"], 'Bearer error="insufficient_scope", scope="write"')
            self.call("POST", "/v1/libraries", {"name": "lab"}, 201, server=s, headers=bearer["write"])
            self.call("GET", "/v1/tokens", status=403, server=s, headers=bearer["write"])
            listed = self.call("GET", "/v1/tokens", status=200, server=s, headers=bearer["admin"]).json()["tokens"]
            self.assertEqual([t["scope"] for t in listed], ["read", "write", "admin"])
            self.assertFalse(any("token" in t or "secret" in str(t) for t in listed))  # no secret is ever listed
            # Stored hashed: the database holds no token's secret.
            if s.database:
                stored = subprocess.run(["psql", s.database, "-At", "-c", "SELECT * FROM tokens"], check=True,
                                        capture_output=True, timeout=60).stdout
                self.assertIn(issued["read"]["id"].encode(), stored)
            else:  # the database and its write-ahead log, where fresh rows are
                stored = b""
                for name in ("mimic.db", "mimic.db-wal"):
                    if os.path.exists(os.path.join(s.data_dir, name)):
                        with open(os.path.join(s.data_dir, name), "rb") as f:
                            stored += f.read()
                self.assertIn(issued["read"]["id"].encode(), stored)
            for t in issued.values():
                self.assertNotIn(t["token"].rsplit("_", 1)[1].encode(), stored)
            # A guessed secret for a real id, and a malformed token: 401.
            forged = "Bearer mimic_" + issued["admin"]["id"] + "_" + "0" * 64
            self.call("GET", "/v1/libraries", status=401, server=s, headers={"Authorization": forged})
            self.call("GET", "/v1/libraries", status=401, server=s, headers={"Authorization": "Bearer mimic_zz"})
            # Revoked: refused at once; revoking again changes nothing; an unknown id is 404.
            self.call("DELETE", f"/v1/tokens/{issued['write']['id']}", status=204, server=s, headers=bearer["admin"])
            self.call("POST", "/v1/libraries", {"name": "lab2"}, 401, server=s, headers=bearer["write"])
            first = self.call("GET", "/v1/tokens", status=200, server=s, headers=admin).json()["tokens"][1]["revoked_at"]
            time.sleep(0.01)
            self.call("DELETE", f"/v1/tokens/{issued['write']['id']}", status=204, server=s, headers=admin)
            self.call("DELETE", "/v1/tokens/000000000000", status=404, server=s, headers=admin)
            after = self.call("GET", "/v1/tokens", status=200, server=s, headers=admin).json()["tokens"]
            self.assertEqual((after[1]["id"], after[1]["revoked_at"]), (issued["write"]["id"], first))
            self.assertIsNotNone(first)
            self.error(self.call("POST", "/v1/tokens", {"name": "x", "scope": "root"}, server=s, headers=admin), 400, field="scope")
            self.error(self.call("POST", "/v1/tokens", {"scope": "read"}, server=s, headers=admin), 400, field="name")
            self.error(self.call("POST", "/v1/tokens", {"name": "x", "scope": "read", "ttl": 5}, server=s, headers=admin), 400, field="ttl")
            # Tokens outlive a restart (they are in the database).
            s.stop()
            s.start()
            self.call("GET", "/v1/libraries", status=200, server=s, headers=bearer["read"])
            self.call("POST", "/v1/libraries", {"name": "lab3"}, 401, server=s, headers=bearer["write"])
        finally:
            s.stop()
            s.close_log()
            shutil.rmtree(s.data_dir, ignore_errors=True)


class Lifecycle(unittest.TestCase):
    """Restarts, crashes, locks, limits and auth, each on its own server."""

    def test_restart_runs_pending_and_interrupted_jobs(self):
        s = Server(MIMICD).start()
        s.request("POST", "/v1/libraries", {"name": "lib"})
        up = s.request("POST", "/v1/demos?format=csv&learn=lib/skill", CSV, content_type="text/csv").json()
        s.wait_job(up["job"]["id"])
        self.assertEqual(s.stop(), 0)
        # As if the server had died mid-job: the extract job running, a learn job still queued.
        s.sql("UPDATE jobs SET state='running' WHERE kind='extract'", "UPDATE demos SET status='running'",
              "DELETE FROM versions", "UPDATE jobs SET state='queued', result_version=NULL WHERE kind='learn'")
        s.start()
        try:
            self.assertIn("1 interrupted job(s) requeued", s.output())
            job = s.wait_job(up["job"]["id"])
            self.assertEqual(job["state"], "done")
            self.assertEqual(job["attempts"], 2)
            deadline = __import__("time").time() + 20
            versions = []
            while __import__("time").time() < deadline and not versions:
                versions = s.request("GET", "/v1/libraries/lib/skills/skill/versions").json().get("versions", [])
            self.assertTrue(versions)
            self.assertTrue(s.database_sound())
        finally:
            self.assertEqual(s.stop(), 0)
            shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_two_servers_cannot_share_a_data_folder(self):
        a = Server(MIMICD).start()
        b = Server(MIMICD, data_dir=a.data_dir).start(expect_failure=True)
        try:
            self.assertNotEqual(b.proc.wait(timeout=15), 0)
            self.assertIn("in use by another mimicd", b.output())
            self.assertEqual(a.request("GET", "/readyz").status, 200)
        finally:
            a.stop()
            shutil.rmtree(a.data_dir, ignore_errors=True)

    def test_a_stop_sent_as_soon_as_the_port_is_known_is_graceful(self):
        # The signals are taken before the port file is written: a SIGTERM sent the moment it
        # appears drains and exits 0 (it once met the signal's default death, -15, now and then).
        s = Server(MIMICD)
        try:
            for _ in range(10):
                s.start()
                self.assertEqual(s.stop(), 0, s.output()[-500:])
        finally:
            s.kill()
            shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_a_newer_database_is_refused(self):
        s = Server(MIMICD).start()
        self.assertEqual(s.stop(), 0)
        s.set_schema_version(999)
        s.start(expect_failure=True)
        self.assertNotEqual(s.proc.wait(timeout=15), 0)
        self.assertIn("newer than this build", s.output())
        shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_upload_limit_and_partial_uploads(self):
        s = Server(MIMICD, args=["--upload-limit", "1000"]).start()
        try:
            r = s.request("POST", "/v1/demos?format=csv", CSV, content_type="text/csv")
            self.assertEqual(r.status, 413)
            self.assertEqual(r.json()["code"], "too_large")
            self.assertEqual(os.listdir(os.path.join(s.data_dir, "uploads")), [])
        finally:
            s.stop()
        # A partial upload left by a crash is removed at start.
        open(os.path.join(s.data_dir, "uploads", "crashed.part"), "w").write("half")
        s.start()
        try:
            self.assertEqual(os.listdir(os.path.join(s.data_dir, "uploads")), [])
            self.assertIn("1 partial upload(s) removed", s.output())
        finally:
            s.stop()
            shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_environment_settings_are_checked_as_the_flags_are(self):
        # A MIMIC_* variable goes through its flag's parser and range check; a flag given wins.
        for name, value, flag in [("MIMIC_MAX_UPLOADS", "0", "--max-uploads"), ("MIMIC_PORT", "70000", "--port"),
                                  ("MIMIC_THREADS", "many", "--threads"), ("MIMIC_REQUEST_TIMEOUT", "-1", "--request-timeout"),
                                  ("MIMIC_DATABASE", "mysql://db/mimic", "--database")]:
            data = tempfile.mkdtemp(prefix="mimicd-env-")
            try:
                p = subprocess.run([MIMICD, "--data-dir", data], env=dict(os.environ, **{name: value}),
                                   capture_output=True, text=True, timeout=15)
            finally:
                shutil.rmtree(data, ignore_errors=True)
            self.assertEqual(p.returncode, 2, (name, p.stderr))
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertIn(flag, p.stderr)
        s = Server(MIMICD, env={"MIMIC_UPLOAD_LIMIT": "1000"}).start()
        try:
            self.assertEqual(s.request("POST", "/v1/demos?format=csv", CSV, content_type="text/csv").status, 413)
        finally:
            s.stop()
        s = Server(MIMICD, data_dir=s.data_dir, env={"MIMIC_UPLOAD_LIMIT": "1000"}, args=["--upload-limit", "100000000"]).start()
        try:
            self.assertEqual(s.request("POST", "/v1/demos?format=csv", CSV, content_type="text/csv").status, 202)
        finally:
            s.stop()
            shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_an_unreachable_database_is_said_in_one_line_without_its_password(self):
        data = tempfile.mkdtemp(prefix="mimicd-db-")
        try:
            p = subprocess.run([MIMICD, "--data-dir", data, "--port", "0", "--database",
                                "postgresql://mimic:hunter2@127.0.0.1:1/mimic?connect_timeout=2"],
                               capture_output=True, text=True, timeout=30)
        finally:
            shutil.rmtree(data, ignore_errors=True)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIn("cannot connect to PostgreSQL", p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertNotIn("hunter2", p.stderr)

    def test_token_protects_writes(self):
        s = Server(MIMICD, args=["--token", "s3cret"]).start()
        try:
            r = s.request("POST", "/v1/libraries", {"name": "x"})
            self.assertEqual(r.status, 401)
            self.assertEqual(r.json()["field"], "Authorization")
            self.assertEqual(s.request("POST", "/v1/libraries", {"name": "x"}, headers={"Authorization": "Bearer wrong"}).status, 401)
            self.assertEqual(s.request("POST", "/v1/demos?format=csv", CSV, content_type="text/csv").status, 401)
            self.assertEqual(s.request("POST", "/v1/libraries", {"name": "x"}, headers={"Authorization": "Bearer s3cret"}).status, 201)
            # The scheme is case-insensitive; the token is not, and nothing but the token counts.
            self.assertEqual(s.request("POST", "/v1/libraries", {"name": "y"}, headers={"Authorization": "bearer s3cret"}).status, 201)
            for bad in ("bearer S3CRET", "Basic s3cret", "Bearer s3cret2", "Bearer", "s3cret", "Bearers3cret"):
                self.assertEqual(s.request("POST", "/v1/libraries", {"name": "z"}, headers={"Authorization": bad}).status, 401, bad)
            self.assertEqual(s.request("GET", "/v1/libraries").status, 200)  # reads stay open
            # The batch of trajectories is a read sent as a POST: open too (404: no such skill).
            batch = {"requests": [{"start": [0, 0, 0], "goal": [0.1, 0, 0]}]}
            self.assertEqual(s.request("POST", "/v1/libraries/x/skills/none/trajectories", batch).status, 404)
        finally:
            s.stop()
            shutil.rmtree(s.data_dir, ignore_errors=True)
        r = Server(MIMICD, args=["--token", "s3cret", "--token-for-reads"]).start()
        try:
            self.assertEqual(r.request("GET", "/v1/libraries").status, 401)
            self.assertEqual(r.request("GET", "/healthz").status, 200)
            batch = {"requests": [{"start": [0, 0, 0], "goal": [0.1, 0, 0]}]}
            self.assertEqual(r.request("POST", "/v1/libraries/x/skills/none/trajectories", batch).status, 401)
            self.assertEqual(r.request("GET", "/v1/libraries", headers={"Authorization": "Bearer s3cret"}).status, 200)
        finally:
            r.stop()
            shutil.rmtree(r.data_dir, ignore_errors=True)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
