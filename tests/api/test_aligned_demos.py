#!/usr/bin/python3
"""GET .../versions/{n}/aligned_demos (docs/promp.md#time-alignment, docs/api.md), each reply held to
the OpenAPI document: the demos of a version learned from several, aligned on one clock. Five
showings of the example (made here: three at the example's path with an uneven pace, two moved
sideways at mid-path) and one on another path: every demo comes back in the lineage's order with
the report's outlier and used flags, on the common clock; a showing that only differs in pace lies
on the reference once aligned (within 5 mm), where by its own clock it is centimetres off; an
excluded outlier is still served, used false; a number reused after the library is deleted and
learned again serves its own demos; a one-demo version is a 422 naming version. Exported and
imported, a version serves the same aligned demos (no local demo ids: null); an import whose report
or aligned demos are not what the routes read is a 422 naming the field and stores nothing.
Usage: test_aligned_demos.py MIMICD_BINARY EXAMPLE_CSV"""
import json
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mimicd_harness import ServerTestCase  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1], sys.argv[2]
ROWS = [[float(v) for v in line.split(",")] for line in open(EXAMPLE).read().splitlines() if line and line[0].isdigit()]
DURATION = ROWS[-1][0]


def showing(pace, bump=0.0, lift=0.0):
    """The example's samples at its own times, on a clock t' = T (u + pace sin(2 pi u) / (2 pi))
    (uneven, the same length), `bump` metres in y and `lift` in z over the middle half."""
    out = ["t,x,y,z,qw,qx,qy,qz,grip"]
    for r in ROWS:
        u = r[0] / DURATION
        w = 0.5 * (1 + math.cos(2 * math.pi * (u - 0.5) / 0.5)) if 0.25 <= u <= 0.75 else 0.0
        t = DURATION * (u + pace * math.sin(2 * math.pi * u) / (2 * math.pi))
        vals = [t, r[1], r[2] + bump * w, r[3] + lift * w, *r[4:8], r[8]]
        out.append(",".join(f"{v:.6f}" for v in vals))
    return ("\n".join(out) + "\n").encode()


def example_at(t):
    """The example's position at time t (linear between its samples)."""
    i = max(1, min(len(ROWS) - 1, next((j for j, r in enumerate(ROWS) if r[0] >= t), len(ROWS) - 1)))
    a, b = ROWS[i - 1], ROWS[i]
    w = min(1.0, max(0.0, (t - a[0]) / (b[0] - a[0])))
    return [a[k] + w * (b[k] - a[k]) for k in (1, 2, 3)]


def unaligned_gap(pace):
    """How far a showing of `pace` is from the example when both are compared at the same fraction
    of their own duration (what drawing them by phase, without alignment, would show)."""
    return max(math.dist(r[1:4], example_at(DURATION * (r[0] / DURATION + pace * math.sin(2 * math.pi * r[0] / DURATION) / (2 * math.pi))))
               for r in ROWS)


class AlignedDemos(ServerTestCase):
    MIMICD = MIMICD

    def upload(self, body, name):
        r = self.call("POST", f"/v1/demos?name={name}", body, 202, content_type="text/csv")
        self.assertEqual(self.server.wait_job(r.json()["job"]["id"])["state"], "done")
        return r.json()["demo"]["id"]

    def learned(self, path, body):
        """POST .../versions with demos: a job (202), followed to its end; the version it made."""
        r = self.call("POST", path, body, 202)
        done = self.server.wait_job(r.json()["job"]["id"])
        self.assertEqual(done["state"], "done", done)
        return self.call("GET", f"{path}/{done['result_version']}", status=200).json()

    def test_the_demos_of_a_version_aligned_on_one_clock(self):
        self.server.request("POST", "/v1/libraries", {"name": "al"})
        demos = [self.upload(showing(p, b), f"s{i}") for i, (p, b) in
                 enumerate([(0.0, 0.0), (0.3, 0.0), (-0.3, 0.0), (0.0, 0.02), (0.0, -0.02)])]
        demos.append(self.upload(showing(0.0, lift=0.2), "another-path"))
        path = "/v1/libraries/al/skills/pick/versions"
        v = self.learned(path, {"demos": demos})
        self.assertEqual(v["demos"], demos)  # the store's, in input order
        report = v["quality"]["distribution"]
        reply = self.call("GET", f"{path}/{v['number']}/aligned_demos", status=200)
        doc = reply.json()
        self.assertEqual([d["demo_id"] for d in doc["demos"]], demos)
        self.assertEqual([d["outlier"] for d in doc["demos"]], [d["outlier"] for d in report["per_demo"]])
        self.assertEqual([d["outlier"] for d in doc["demos"]], [False] * 5 + [True])
        self.assertEqual(doc["reference"], report["reference"])
        n = len(doc["t"])
        self.assertGreater(n, 10)
        self.assertTrue(all(b > a for a, b in zip(doc["t"], doc["t"][1:])), "the common clock increases")
        for d in doc["demos"]:
            self.assertEqual((len(d["position"]), len(d["grip"])), (n, n))
        # Showings 1 and 2 differ from 0 only in pace: aligned, they lie on it; by their own clocks
        # (the phase of their own samples) they do not.
        ref = doc["demos"][0]["position"]
        for k in (1, 2):
            aligned = max(math.dist(a, b) for a, b in zip(doc["demos"][k]["position"], ref))
            self.assertLess(aligned, 0.005, f"showing {k} aligned is {aligned * 1000:.1f} mm off")
            by_phase = unaligned_gap((0.3, -0.3)[k - 1])
            self.assertGreater(by_phase, 3 * aligned, f"by their own clocks they are {by_phase * 1000:.1f} mm apart")
        # The same again (read from the stored distribution): the same bytes, and its tag a 304.
        again = self.call("GET", f"{path}/{v['number']}/aligned_demos", status=200)
        self.assertEqual(again.body, reply.body)
        self.call("GET", f"{path}/{v['number']}/aligned_demos", status=304, headers={"If-None-Match": reply.headers["etag"]})

        # Learned without the outlier: it is still served, not used.
        kept = self.learned(path, {"demos": demos, "exclude_outliers": True})
        doc = self.call("GET", f"{path}/{kept['number']}/aligned_demos", status=200).json()
        self.assertEqual([d["used"] for d in doc["demos"]], [True] * 5 + [False])

        # The library deleted and learned again from other demos: its version 1 is another, and so
        # are its aligned demos (not what was served for the number before).
        self.call("DELETE", "/v1/libraries/al", status=204)
        self.server.request("POST", "/v1/libraries", {"name": "al"})
        again = self.learned(path, {"demos": demos[1:4]})
        self.assertEqual(again["number"], v["number"])
        redone = self.call("GET", f"{path}/{again['number']}/aligned_demos", status=200).json()
        self.assertEqual([d["demo_id"] for d in redone["demos"]], demos[1:4])

        # One demo: no distribution, no aligned demos; a version that is not there: 404.
        single = self.call("POST", path, {"demo": demos[0]}, 202).json()
        number = self.server.wait_job(single["job"]["id"])["result_version"]
        self.error(self.call("GET", f"{path}/{number}/aligned_demos", status=422), 422, "version", "no_distribution")
        self.call("GET", f"{path}/99/aligned_demos", status=404)
        listed = self.call("GET", path, status=200).json()["versions"]
        self.assertEqual([x["demos"] for x in listed], [demos[1:4], [demos[0]]])  # each version's own, a page in one query

    def test_exported_and_imported_it_serves_the_same_aligned_demos(self):
        self.server.request("POST", "/v1/libraries", {"name": "ex"})
        demos = [self.upload(showing(p, b), f"x{i}") for i, (p, b) in enumerate([(0.0, 0.0), (0.3, 0.01), (-0.3, -0.01)])]
        demos.append(self.upload(showing(0.0, lift=0.2), "x-another-path"))
        path = "/v1/libraries/ex/skills/pick/versions"
        v = self.learned(path, {"demos": demos, "exclude_outliers": True})
        here = self.call("GET", f"{path}/{v['number']}/aligned_demos", status=200).json()
        self.assertEqual([d["used"] for d in here["demos"]], [True] * 3 + [False])
        # The learned clock: the kept demos', the mean skill's duration.
        self.assertAlmostEqual(here["t"][-1], v["quality"]["tau"], places=9)
        doc = self.call("GET", "/v1/libraries/ex/export", status=200).json()
        doc["library"]["name"] = "im"
        self.call("POST", "/v1/libraries/import", doc, 201)
        there_version = self.call("GET", f"/v1/libraries/im/skills/pick/versions/{v['number']}", status=200).json()
        self.assertEqual((there_version["demo"], there_version["demos"]), (None, []))  # no local demos: the web face links none
        there = self.call("GET", f"/v1/libraries/im/skills/pick/versions/{v['number']}/aligned_demos", status=200).json()
        self.assertEqual([d["demo_id"] for d in there["demos"]], [None] * 4)  # the lineage's ids are the origin's
        for d in here["demos"]:
            d["demo_id"] = None
        self.assertEqual(there, here)

        # An export made before aligned demos were kept imports; it serves none (422 naming version).
        versions = doc["skills"][0]["versions"]
        good = versions[0]
        old = {**good, "distribution": {k: x for k, x in good["distribution"].items() if k != "aligned"}}
        doc["library"]["name"] = "old"
        doc["skills"][0]["versions"] = [old]
        self.call("POST", "/v1/libraries/import", doc, 201)
        self.error(self.call("GET", f"/v1/libraries/old/skills/pick/versions/{v['number']}/aligned_demos", status=422),
                   422, "version", "no_distribution")

        # Hostile documents: a 422 naming the field, nothing stored.
        def hostile(edit, field):
            bad = json.loads(json.dumps(good))
            edit(bad)
            doc["library"]["name"] = "hostile"
            doc["skills"][0]["versions"] = [bad]
            self.error(self.call("POST", "/v1/libraries/import", doc, 422), 422, field)
            self.call("GET", "/v1/libraries/hostile", status=404)

        vp = "skills[0].versions[0]"
        hostile(lambda b: b["quality"].__setitem__("distribution", {}), f"{vp}.quality.distribution")
        hostile(lambda b: b["lineage"].__setitem__("demos", 3), f"{vp}.lineage.demos")
        hostile(lambda b: b["lineage"]["demos"].pop(), f"{vp}.quality.distribution.per_demo")
        hostile(lambda b: b["distribution"]["aligned"]["t"].reverse(), f"{vp}.distribution")
        hostile(lambda b: b["distribution"]["aligned"]["demos"][1]["grip"].pop(), f"{vp}.distribution")
        hostile(lambda b: b["distribution"]["aligned"]["demos"].pop(), f"{vp}.distribution.aligned")

if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
