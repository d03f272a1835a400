#!/usr/bin/python3
"""A version learned from several demos over HTTP (docs/promp.md, docs/api.md), each reply held to the
OpenAPI document: five variations of the example (by construction: slower or faster, the start
moved, a sideways bump at mid-path) uploaded, then POST .../versions with demos: a learn job (202,
as for one demo) whose version's lineage names every demo and its recording's sha256 and whose
quality carries the distribution's report; the same request again returns it; spread=1 adds
per-sample standard deviations to JSON and CSV; via= passes the point, and with spread=1 its band
is the conditioned one (closed at the point); a one-demo version answers spread and via with a 422
naming them, and serves exactly what it served before; a sixth on another path is an outlier, left
out with exclude_outliers; a demo that does not exist is a 404 naming demos, nothing stored; the
library exported and imported elsewhere serves the same spread and via-points, its lineage kept
(deleted and imported again with another distribution, it serves the new one), and an export of before distributions were carried still imports. Usage:
test_versions_from_demos.py MIMICD_BINARY EXAMPLE_CSV"""
import copy
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mimicd_harness import ServerTestCase  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1], sys.argv[2]
ROWS = [[float(v) for v in line.split(",")] for line in open(EXAMPLE).read().splitlines() if line and line[0].isdigit()]
DURATION = ROWS[-1][0]
PAIR = "start=0.45,-0.3,0.2&goal=0.55,0.2,0.15"


def variant(speed, start_dx, bump, lift=0.0):
    """The example at `speed`, its start moved by start_dx in x (fading out), `bump` metres in y and
    `lift` in z at mid-path (a raised cosine over the middle half)."""
    out = ["t,x,y,z,qw,qx,qy,qz,grip"]
    for r in ROWS:
        u = r[0] / DURATION
        w = 0.5 * (1 + math.cos(2 * math.pi * (u - 0.5) / 0.5)) if 0.25 <= u <= 0.75 else 0.0
        vals = [r[0] / speed, r[1] + start_dx * (1 - u), r[2] + bump * w, r[3] + lift * w, *r[4:8], r[8]]
        out.append(",".join(f"{v:.6f}" for v in vals))
    return ("\n".join(out) + "\n").encode()


class VersionsFromDemos(ServerTestCase):
    MIMICD = MIMICD

    def learned(self, path, body, status=202):
        """POST .../versions with demos: the job (202, followed to its end) or the existing version (200)."""
        r = self.call("POST", path, body, status)
        if status == 200:
            return r.json()["version"]
        job = r.json()["job"]
        self.assertEqual((r.json()["version"], r.headers.get("location")), (None, f"/v1/jobs/{job['id']}"))
        self.assertEqual((job["kind"], job["demos"], job["exclude_outliers"]), ("learn", body["demos"], body.get("exclude_outliers", False)))
        done = self.server.wait_job(job["id"])
        self.assertEqual(done["state"], "done", done)
        return self.call("GET", f"{path}/{done['result_version']}", status=200).json()

    def upload(self, body, name):
        r = self.call("POST", f"/v1/demos?name={name}", body, 202, content_type="text/csv")
        self.assertEqual(self.server.wait_job(r.json()["job"]["id"])["state"], "done")
        return r.json()["demo"]["id"]

    def test_several_demos_one_version_with_spread_and_via(self):
        self.server.request("POST", "/v1/libraries", {"name": "many"})
        demos = [self.upload(variant(s, dx, b), f"d{i}") for i, (s, dx, b) in
                 enumerate([(1.0, 0.0, 0.0), (0.9, 0.01, 0.02), (1.1, -0.01, -0.02), (0.95, 0.02, 0.01), (1.05, -0.02, -0.01)])]
        path = "/v1/libraries/many/skills/pick/versions"
        # One version from one demo first: what it serves must not change.
        single = self.call("POST", path, {"demo": demos[0]}, 202).json()
        self.assertEqual(self.server.wait_job(single["job"]["id"])["result_version"], 1)
        before = self.call("GET", f"/v1/libraries/many/skills/pick/trajectory?{PAIR}&version=1", status=200).body

        v = self.learned(path, {"demos": demos})
        self.assertEqual(v["number"], 2)
        listed = v["lineage"]["demos"]
        self.assertEqual([d["demo_id"] for d in listed], demos)
        for d in listed:
            self.assertEqual(d["recording_sha256"], self.call("GET", f"/v1/demos/{d['demo_id']}", status=200).json()["recording"]["sha256"])
        dist = v["quality"]["distribution"]
        self.assertEqual((dist["demos"], dist["used"]), (5, 5))
        self.assertFalse(any(d["outlier"] for d in dist["per_demo"]))
        self.assertGreater(dist["spread"]["middle"]["position"], 0.005)
        # The same demos and params again: the same version.
        self.assertEqual(self.learned(path, {"demos": demos}, 200)["number"], 2)

        traj = f"/v1/libraries/many/skills/pick/trajectory?{PAIR}&version=2"
        plain = self.call("GET", traj, status=200).json()
        self.assertNotIn("position_std", plain)
        spread = self.call("GET", traj + "&spread=1", status=200).json()
        n = len(spread["t"])
        self.assertEqual((len(spread["position_std"]), len(spread["orientation_std"])), (n, n))
        self.assertEqual(spread["position"], plain["position"])  # the same trajectory, its band beside it
        mid = max(math.hypot(*s) for s in spread["position_std"])
        self.assertGreater(mid, 0.003)
        csv = self.call("GET", traj + "&spread=1&format=csv", status=200).body.decode().splitlines()
        self.assertTrue(csv[0].endswith(",sx,sy,sz,srx,sry,srz"))
        self.assertEqual(len(csv[1].split(",")), 18 + 6)
        self.assertEqual(len(csv) - 1, n)

        # A via-point 1 cm off the mean at mid-movement, exact.
        k = n // 2
        t = spread["t"][k]
        p = spread["position"][k]
        point = [p[0], p[1] + 0.01, p[2]]
        via = self.call("GET", traj + f"&limits=none&via={t},{point[0]},{point[1]},{point[2]}", status=200).json()
        kv = min(range(len(via["t"])), key=lambda i: abs(via["t"][i] - t))
        self.assertLess(math.dist(via["position"][kv], point), 0.001)
        self.assertLess(math.dist(via["position"][0], [0.45, -0.3, 0.2]), 1e-6)
        # Its band is the conditioned distribution's: closed at the point, open away from it, within the prior's.
        band = self.call("GET", traj + f"&limits=none&spread=1&via={t},{point[0]},{point[1]},{point[2]}", status=200).json()
        self.assertEqual(band["position"], via["position"])
        at = min(range(len(band["t"])), key=lambda i: abs(band["t"][i] - t))
        width = [math.hypot(*s) for s in band["position_std"]]
        prior = [math.hypot(*s) for s in self.call("GET", traj + "&limits=none&spread=1", status=200).json()["position_std"]]
        self.assertLess(width[at], 0.05 * prior[at], (width[at], prior[at]))
        away = at + len(width) // 8
        self.assertGreater(width[away], 5 * width[at])
        self.assertTrue(all(w <= p + 1e-6 for w, p in zip(width, prior)))
        self.error(self.call("GET", traj + "&via=1,2,3", status=400), 400, "via")
        self.error(self.call("GET", traj + f"&via={DURATION * 5},0.4,0,0.3", status=422), 422, "via")
        self.error(self.call("GET", traj + "&spread=1&space=joint", status=400), 400, "spread")

        # The one-demo version: no distribution, and its trajectory as before.
        one = f"/v1/libraries/many/skills/pick/trajectory?{PAIR}&version=1"
        self.error(self.call("GET", one + "&via=1,0.5,0,0.3", status=422), 422, "via")
        self.error(self.call("GET", one + "&spread=1", status=422), 422, "spread")
        self.assertEqual(self.call("GET", one, status=200).body, before)

    def test_an_outlier_is_named_and_left_out(self):
        self.server.request("POST", "/v1/libraries", {"name": "odd"})
        demos = [self.upload(variant(s, dx, b), f"o{i}") for i, (s, dx, b) in
                 enumerate([(1.0, 0.0, 0.0), (0.9, 0.01, 0.02), (1.1, -0.01, -0.02), (0.95, 0.02, 0.01), (1.05, -0.02, -0.01)])]
        demos.append(self.upload(variant(1.0, 0.0, 0.0, lift=0.2), "another-path"))
        path = "/v1/libraries/odd/skills/pick/versions"
        flagged = self.learned(path, {"demos": demos})["quality"]["distribution"]
        self.assertEqual([d["outlier"] for d in flagged["per_demo"]], [False] * 5 + [True])
        self.assertIn("spreads", flagged["per_demo"][5]["reason"])
        kept = self.learned(path, {"demos": demos, "exclude_outliers": True})
        self.assertEqual(kept["number"], 2)
        self.assertEqual((kept["quality"]["distribution"]["used"], kept["quality"]["distribution"]["per_demo"][5]["used"]), (5, False))

    def test_bad_requests_name_the_field(self):
        self.server.request("POST", "/v1/libraries", {"name": "bad"})
        a, b = self.upload(variant(1.0, 0, 0), "a"), self.upload(variant(0.9, 0.01, 0.01), "b")
        path = "/v1/libraries/bad/skills/x/versions"
        self.error(self.call("POST", path, {"demos": [a]}, 400), 400, "demos")
        self.error(self.call("POST", path, {"demos": [a, a]}, 400), 400, "demos")
        self.error(self.call("POST", path, {"demos": [a, b], "demo": a}, 400), 400, "demos")
        self.error(self.call("POST", path, {"demos": [a, b], "exclude_outliers": "yes"}, 400), 400, "exclude_outliers")
        self.error(self.call("POST", path, {"demos": [a, b], "params": {"formulation": "original"}}, 422), 422, "formulation")
        self.error(self.call("POST", path, {"demos": [a, 999999]}, 404), 404, "demos")
        self.call("GET", "/v1/libraries/bad/skills/x", status=404)  # nothing was stored
        jobs = self.call("GET", "/v1/jobs?kind=learn&limit=1000", status=200).json()["jobs"]
        self.assertEqual([j for j in jobs if j["learn"]["library"] == "bad"], [])  # nor queued

    def test_exported_and_imported_it_serves_the_same_spread_and_via_points(self):
        self.server.request("POST", "/v1/libraries", {"name": "out"})
        demos = [self.upload(variant(s, dx, b), f"e{i}") for i, (s, dx, b) in
                 enumerate([(1.0, 0.0, 0.0), (0.9, 0.01, 0.02), (1.1, -0.01, -0.02)])]
        single = self.call("POST", "/v1/libraries/out/skills/pick/versions", {"demo": demos[0]}, 202).json()
        self.assertEqual(self.server.wait_job(single["job"]["id"])["result_version"], 1)
        self.assertEqual(self.learned("/v1/libraries/out/skills/pick/versions", {"demos": demos})["number"], 2)
        doc = self.call("GET", "/v1/libraries/out/export", status=200).json()
        versions = doc["skills"][0]["versions"]
        self.assertNotIn("distribution", versions[0])  # one demo: none
        self.assertEqual(len(versions[1]["distribution"]["samples"]), 3)
        doc["library"]["name"] = "back"
        self.call("POST", "/v1/libraries/import", doc, 201)
        query = f"trajectory?{PAIR}&version=2&precision=full&spread=1"
        mean = self.call("GET", f"/v1/libraries/out/skills/pick/{query}", status=200).json()
        n = len(mean["t"])
        near = lambda k, dz: f"{mean['t'][k]},{mean['position'][k][0]},{mean['position'][k][1]},{mean['position'][k][2] + dz}"  # noqa: E731
        for extra in ("", f"&via={near(n // 2, 0.005)}", f"&via={near(n // 3, 0.003)},0.002;{near(2 * n // 3, -0.004)}"):
            here = self.call("GET", f"/v1/libraries/out/skills/pick/{query}{extra}", status=200)
            there = self.call("GET", f"/v1/libraries/back/skills/pick/{query}{extra}", status=200)
            self.assertEqual(here.json(), there.json(), extra)
        lineage = self.call("GET", "/v1/libraries/back/skills/pick/versions/2", status=200).json()["lineage"]
        self.assertEqual([d["demo_id"] for d in lineage["demos"]], demos)
        self.assertEqual(lineage, self.call("GET", "/v1/libraries/out/skills/pick/versions/2", status=200).json()["lineage"])
        # Distributions are parsed once and kept (server/data/version_memo.hpp): a library deleted is not
        # served from them, nor one imported again under its name with the same skill documents (the
        # same digests) and another distribution, here twice the orientation's spread.
        self.call("DELETE", "/v1/libraries/back", status=204)
        self.call("GET", f"/v1/libraries/back/skills/pick/{query}", status=404)
        wider = copy.deepcopy(doc)
        stored = wider["skills"][0]["versions"][1]["distribution"]
        stored["orientation_std"] = [[2 * a for a in s] for s in stored["orientation_std"]]
        self.call("POST", "/v1/libraries/import", wider, 201)
        served = self.call("GET", f"/v1/libraries/back/skills/pick/{query}", status=200).json()
        self.assertEqual(served["position"], mean["position"])
        before, after = (math.hypot(*r["orientation_std"][n // 2]) for r in (mean, served))
        self.assertGreater(before, 0)
        self.assertAlmostEqual(after, 2 * before, delta=1e-6 * before)
        # An export made before distributions were carried imports; that version serves its mean only.
        for v in versions:
            v.pop("distribution", None)
        doc["library"]["name"] = "old"
        self.call("POST", "/v1/libraries/import", doc, 201)
        old = self.call("GET", f"/v1/libraries/old/skills/pick/trajectory?{PAIR}&version=2&precision=full", status=200).json()
        self.assertEqual(old["position"], mean["position"])
        self.error(self.call("GET", f"/v1/libraries/old/skills/pick/{query}", status=422), 422, "spread")
        # A distribution that is not one is refused, naming where it is, and nothing is stored.
        doc["library"]["name"] = "broken"
        versions[1]["distribution"] = {"samples": [[1, 2]]}
        self.error(self.call("POST", "/v1/libraries/import", doc, 422), 422, "skills[0].versions[1].distribution")
        self.call("GET", "/v1/libraries/broken", status=404)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
