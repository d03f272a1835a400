#!/usr/bin/python3
"""A version learned from several demos over HTTP (docs/promp.md, docs/api.md), each reply held to the
OpenAPI document: five variations of the example (by construction: slower or faster, the start
moved, a sideways bump at mid-path) uploaded, then POST .../versions with demos: one version whose
lineage names every demo and its recording's sha256 and whose quality carries the distribution's
report; the same request again returns it; spread=1 adds per-sample standard deviations to JSON and
CSV; via= passes the point; a one-demo version answers spread and via with a 422 naming them, and
serves exactly what it served before; a sixth on another path is an outlier, left out with
exclude_outliers. Usage: test_versions_from_demos.py MIMICD_BINARY EXAMPLE_CSV"""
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

        r = self.call("POST", path, {"demos": demos}, 201)
        v = r.json()["version"]
        self.assertEqual(v["number"], 2)
        self.assertEqual(r.headers.get("location"), f"{path}/2")
        listed = v["lineage"]["demos"]
        self.assertEqual([d["demo_id"] for d in listed], demos)
        for d in listed:
            self.assertEqual(d["recording_sha256"], self.call("GET", f"/v1/demos/{d['demo_id']}", status=200).json()["recording"]["sha256"])
        dist = v["quality"]["distribution"]
        self.assertEqual((dist["demos"], dist["used"]), (5, 5))
        self.assertFalse(any(d["outlier"] for d in dist["per_demo"]))
        self.assertGreater(dist["spread"]["middle"]["position"], 0.005)
        # The same demos and params again: the same version.
        self.assertEqual(self.call("POST", path, {"demos": demos}, 200).json()["version"]["number"], 2)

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
        flagged = self.call("POST", path, {"demos": demos}, 201).json()["version"]["quality"]["distribution"]
        self.assertEqual([d["outlier"] for d in flagged["per_demo"]], [False] * 5 + [True])
        self.assertIn("spreads", flagged["per_demo"][5]["reason"])
        kept = self.call("POST", path, {"demos": demos, "exclude_outliers": True}, 201).json()["version"]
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
        self.call("POST", path, {"demos": [a, 999999]}, 404)
        self.call("GET", "/v1/libraries/bad/skills/x", status=404)  # nothing was stored


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
