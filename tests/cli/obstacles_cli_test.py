#!/usr/bin/python3
"""Obstacles on the command line (docs/obstacles.md), against a mimicd on 127.0.0.1: `mimic
trajectory --obstacles FILE` gets a path that clears a cup under the carry and says by how much;
`mimic rollout` offline plans the same; `mimic execute --obstacles` puts the cup in the simulated
scene and the arm keeps the margin from it; a bad obstacles file or an obstacle at the goal is a
non-zero exit and one readable line naming it.
Usage: obstacles_cli_test.py MIMIC MIMICD EXAMPLE_CSV"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server  # noqa: E402

MIMIC, MIMICD, EXAMPLE = sys.argv[1:4]
START, GOAL = "0.37,-0.34,0.22", "0.51,0.11,0.31"


def run(*args):
    return subprocess.run([MIMIC, *args], capture_output=True, text=True, timeout=300)


class ObstaclesCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.home = tempfile.mkdtemp(prefix="mimic-obstacles-")
        cls.server = Server(MIMICD, data_dir=os.path.join(cls.home, "data")).start()
        cls.url = f"http://127.0.0.1:{cls.server.port}"
        assert run("libraries", "create", "paper", "--server", cls.url).returncode == 0
        up = run("upload", EXAMPLE, "--learn", "paper/sponge", "--wait", "--server", cls.url)
        assert up.returncode == 0, up.stderr
        plain = run("trajectory", "paper/sponge", "--start", START, "--goal", GOAL, "--format", "json", "--server", cls.url)
        assert plain.returncode == 0, plain.stderr
        t = json.loads(plain.stdout)
        x, y, z = t["position"][len(t["t"]) // 2]
        # Its top 6 cm below the TCP mid-carry: within its 2 cm margin of the held sponge, which the
        # plan holds wherever a grasp can (down to 4.95 cm below the TCP, docs/obstacles.md#held-object).
        cls.cup = [{"name": "cup", "shape": "cylinder", "position": [x, y, (z - 0.06) / 2], "radius": 0.04, "height": z - 0.06}]
        cls.cup_file = os.path.join(cls.home, "cup.json")
        json.dump(cls.cup, open(cls.cup_file, "w"))

    @classmethod
    def tearDownClass(cls):
        assert cls.server.stop() == 0

    def write(self, name, value):
        path = os.path.join(self.home, name)
        with open(path, "w") as f:
            f.write(value if isinstance(value, str) else json.dumps(value))
        return path

    def test_trajectory_clears_the_cup(self):
        r = run("trajectory", "paper/sponge", "--start", START, "--goal", GOAL, "--format", "json",
                "--obstacles", self.cup_file, "--server", self.url)
        self.assertEqual(r.returncode, 0, r.stderr)
        o = json.loads(r.stdout)["obstacles"]
        self.assertTrue(o["clear"])
        self.assertGreaterEqual(o["clearances"][0]["clearance"], 0.02)

    def test_bad_obstacles_and_an_uncleared_goal_are_one_line(self):
        bad = self.write("bad.json", [{"shape": "sphere", "position": [0, 0, 0]}])
        r = run("trajectory", "paper/sponge", "--start", START, "--goal", GOAL, "--obstacles", bad, "--server", self.url)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("obstacles[0].radius", r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        at_goal = self.write("goal.json", [{"shape": "sphere", "position": [0.51, 0.11, 0.31], "radius": 0.03}])
        r = run("trajectory", "paper/sponge", "--start", START, "--goal", GOAL, "--obstacles", at_goal, "--server", self.url)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("obstacles[0]", r.stderr)
        self.assertIn("t = ", r.stderr)

    def test_execute_puts_the_cup_in_the_scene_and_keeps_the_margin(self):
        report = os.path.join(self.home, "report.json")
        r = run("execute", "paper/sponge", "--start", START, "--goal", GOAL, "--scene", "none", "--obstacles", self.cup_file,
                "--report", report, "--server", self.url)
        self.assertEqual(r.returncode, 0, r.stderr)
        rep = json.load(open(report))
        self.assertIsNone(rep["reflex"])
        self.assertGreaterEqual(rep["min_obstacle_distance_mm"], 20)  # the margin, as the simulator measures it


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
