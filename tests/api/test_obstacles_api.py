#!/usr/bin/python3
"""Obstacles in trajectory requests over HTTP on 127.0.0.1 (docs/obstacles.md), every reply held
to the OpenAPI document: without obstacles the same bytes as before; a cup under the carry is
cleared by its margin and the reply says by how much; an obstacle at the goal is a 422 naming it
and the time of closest approach, or under best_effort the best path, marked not clear; bad
obstacles are a 400 naming the field; the batch body takes the same.
Usage: test_obstacles_api.py MIMICD_BINARY EXAMPLE_CSV"""
import json
import os
import sys
import unittest
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mimicd_harness import ServerTestCase  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1], sys.argv[2]
CSV = open(EXAMPLE, "rb").read()
START, GOAL = (0.37, -0.34, 0.22), (0.51, 0.11, 0.31)
BASE = "/v1/libraries/paper/skills/sponge-to-box"


def q(p):
    return ",".join(repr(v) for v in p)


def enc(obstacles):
    return urllib.parse.quote(json.dumps(obstacles))


class Obstacles(ServerTestCase):
    MIMICD = MIMICD

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        s = cls.server
        s.request("POST", "/v1/libraries", {"name": "paper"})
        r = s.request("POST", "/v1/demos?learn=paper/sponge-to-box&name=example", CSV, content_type="text/csv")
        extract = s.wait_job(r.json()["job"]["id"])
        assert extract["state"] == "done", extract
        assert s.wait_job(extract["next_job"])["state"] == "done"

    def trajectory(self, extra="", status=200):
        return self.call("GET", f"{BASE}/trajectory?start={q(START)}&goal={q(GOAL)}{extra}", status=status)

    def cup_under_the_carry(self):
        """A cup (8 cm across) under the middle of the plain path, its top 6 cm below the TCP there:
        within its 2 cm margin of the held sponge, which the plan holds wherever a grasp can (its
        bottom down to 4.95 cm below the TCP: 4 cm high, hanging from the pads' bottom edge,
        docs/obstacles.md#the-gripper)."""
        plain = self.trajectory().json()
        mid = len(plain["t"]) // 2
        x, y, z = plain["position"][mid]
        top = z - 0.06
        return {"name": "cup", "shape": "cylinder", "position": [x, y, top / 2], "radius": 0.04, "height": top, "margin": 0.02}

    def test_without_obstacles_the_same_bytes(self):
        plain = self.trajectory()
        self.assertNotIn("obstacles", plain.json())
        self.assertNotIn("x-mimic-obstacles-clear", plain.headers)
        self.assertEqual(self.trajectory("&obstacles=%5B%5D").body, plain.body)
        # A far-off obstacle: the path is the plain one, sample for sample.
        far = self.trajectory("&obstacles=" + enc([{"shape": "sphere", "position": [-0.5, 0, 0.3], "radius": 0.05}])).json()
        self.assertEqual(far["position"], plain.json()["position"])
        self.assertEqual(far["obstacles"]["coupling_strength"], 0)
        self.assertTrue(far["obstacles"]["clear"])

    def test_a_cup_under_the_carry_is_cleared_by_its_margin(self):
        cup = self.cup_under_the_carry()
        r = self.trajectory("&obstacles=" + enc([cup]))
        j = r.json()
        o = j["obstacles"]
        self.assertEqual((o["policy"], o["clear"]), ("strict", True), o)
        # Lifted over it by a detour (docs/obstacles.md#detours), or steered by the coupling.
        self.assertTrue(o.get("detours") or o["coupling_strength"] > 0, o)
        for d in o.get("detours", []):
            self.assertEqual(d["obstacle"], "cup")
            self.assertEqual(len(d["offset"]), 3)
        (c,) = o["clearances"]
        self.assertEqual(c["obstacle"], "cup")
        self.assertGreaterEqual(c["clearance"], 0.02)
        self.assertTrue(c["kept"])
        self.assertEqual(r.headers["x-mimic-obstacles-clear"], "true")
        self.assertTrue(j["feasibility"]["within_limits"])
        self.assertTrue(j["reached_goal"], j["goal_distance"])
        # The path went over or around it: every sample at least the cup's radius + margin from its axis, or above its top.
        x, y, _ = cup["position"]
        for p in j["position"]:
            self.assertTrue(((p[0] - x) ** 2 + (p[1] - y) ** 2) ** 0.5 >= 0.04 or p[2] >= cup["height"] + 0.02 + 0.02)

    def test_an_obstacle_at_the_goal_is_refused_or_served_as_best_effort(self):
        at_goal = [{"shape": "sphere", "position": list(GOAL), "radius": 0.03}]
        err = self.error(self.trajectory("&obstacles=" + enc(at_goal), status=422), 422, "obstacles[0]", "obstacle_not_cleared")
        self.assertIn("obstacles[0]", err["detail"])
        self.assertIn("t = ", err["detail"])
        r = self.trajectory("&obstacles_policy=best_effort&obstacles=" + enc(at_goal))
        o = r.json()["obstacles"]
        self.assertEqual((o["policy"], o["clear"]), ("best_effort", False))
        self.assertFalse(o["clearances"][0]["kept"])
        self.assertEqual(r.headers["x-mimic-obstacles-clear"], "false")
        # Asked again (the plan memo answers): the same refusal.
        self.error(self.trajectory("&obstacles=" + enc(at_goal), status=422), 422, "obstacles[0]", "obstacle_not_cleared")

    def test_bad_obstacles_name_the_field(self):
        for extra, field in [("&obstacles=notjson", "obstacles"),
                             ("&obstacles=" + enc({"shape": "sphere"}), "obstacles"),
                             ("&obstacles=" + enc([{"shape": "cone", "position": [0, 0, 0]}]), "obstacles[0].shape"),
                             ("&obstacles=" + enc([{"shape": "sphere", "position": [0, 0, 0], "radius": -1}]), "obstacles[0].radius"),
                             ("&obstacles=" + enc([{"shape": "box", "position": [0, 0, 0]}]), "obstacles[0].size"),
                             ("&obstacles=" + enc([{"shape": "sphere", "position": [0, 0, 0], "radius": 0.1, "margin": 5}]), "obstacles[0].margin"),
                             ("&obstacles_policy=maybe", "obstacles_policy"),
                             ("&held_size=0.1,0.1", "held_size")]:
            self.error(self.trajectory(extra, status=400), 400, field)

    def test_the_batch_body_takes_obstacles(self):
        cup = self.cup_under_the_carry()
        body = {"requests": [{"start": list(START), "goal": list(GOAL)}], "obstacles": [cup]}
        r = self.call("POST", f"{BASE}/trajectories", body, 200).json()
        self.assertTrue(r["trajectories"][0]["obstacles"]["clear"])
        self.assertGreaterEqual(r["trajectories"][0]["obstacles"]["clearances"][0]["clearance"], 0.02)
        body["obstacles"] = [{"shape": "sphere", "position": [0, 0, 0]}]
        self.error(self.call("POST", f"{BASE}/trajectories", body, 400), 400, "obstacles[0].radius")
        body["obstacles"] = [{"shape": "sphere", "position": list(GOAL), "radius": 0.03}]
        self.error(self.call("POST", f"{BASE}/trajectories", body, 422), 422, "requests[0].obstacles[0]", "obstacle_not_cleared")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
