#!/usr/bin/python3
"""RGB-D recordings through mimicd: an archive of frames uploaded with curl's Content-Types is
extracted by MediaPipe Hands into a hand track (with progress and a quality report), a skill is
learned from it and serves trajectories; a hostile archive and a recording without a hand fail
their job with a clear error (the report included), and nothing stored before is lost. Every
response is held to the served OpenAPI document.
Usage: test_recordings_api.py MIMICD MAKE_TEST_RECORDING HANDS_DIR"""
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
from mimicd_harness import ServerTestCase  # noqa: E402

MIMICD, MAKER, HANDS = sys.argv[1:4]


def read(path):
    with open(path, "rb") as f:
        return f.read()


class Recordings(ServerTestCase):
    MIMICD = MIMICD

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="mimic-rec-")
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        super().tearDownClass()
        shutil.rmtree(cls.work, ignore_errors=True)

    def recording(self, name, *args, frames=20):
        folder = os.path.join(self.work, name)
        if not os.path.exists(folder):
            subprocess.run([MAKER, HANDS, folder, "--frames", str(frames), *args], check=True)
        return folder

    def test_a_queued_job_is_cancelled_a_running_one_is_not(self):
        # One worker: a long extraction runs while an upload behind it waits in the queue.
        long = read(archives.make_zip(self.recording("long", frames=150), os.path.join(self.work, "long.zip")))
        running = self.call("POST", "/v1/demos?name=long", long, 202, content_type="application/zip").json()
        waiting = self.call("POST", "/v1/demos?name=waits&reuse=false", read(archives.make_zip(self.recording("good"),
                            os.path.join(self.work, "waits.zip"))), 202, content_type="application/zip").json()
        self.assertEqual(waiting["job"]["state"], "queued")
        cancelled = self.call("DELETE", f"/v1/jobs/{waiting['job']['id']}", status=200).json()
        self.assertEqual((cancelled["state"], cancelled["error"]["code"]), ("failed", "cancelled"))
        demo = self.call("GET", f"/v1/demos/{waiting['demo']['id']}", status=200).json()
        self.assertEqual((demo["status"], demo["error"]["code"]), ("failed", "cancelled"))
        self.error(self.call("DELETE", f"/v1/jobs/{waiting['job']['id']}"), 409)  # it has ended
        job = running["job"]["id"]
        deadline = time.monotonic() + 60  # until the worker has it (bounded)
        while self.call("GET", f"/v1/jobs/{job}", status=200).json()["state"] == "queued":
            self.assertLess(time.monotonic(), deadline, "the worker never took the job")
            time.sleep(0.02)
        # Running (or, on a fast machine, done already): never cut short.
        self.assertRegex(self.error(self.call("DELETE", f"/v1/jobs/{job}"), 409)["detail"], "is (running|done)")
        self.assertEqual(self.server.wait_job(job, timeout=120)["state"], "done")

    def test_archive_upload_extracts_learns_and_serves(self):
        self.call("POST", "/v1/libraries", {"name": "rec"}, 201)
        body = read(archives.make_zip(self.recording("good"), os.path.join(self.work, "good.zip")))
        r = self.call("POST", "/v1/demos?name=moving-hand&learn=rec/slide&bases=10", body, 202, content_type="application/zip")
        demo_id = r.json()["demo"]["id"]
        extract = self.server.wait_job(r.json()["job"]["id"], timeout=120)
        self.assertEqual(extract["state"], "done", extract)
        demo = self.call("GET", f"/v1/demos/{demo_id}", status=200).json()
        self.assertEqual(demo["format"], "archive")
        self.assertEqual(demo["content_kind"], "hand_track")
        self.assertEqual(demo["progress"], {"frames_done": 20, "frames_total": 20})
        report = demo["report"]
        self.assertEqual((report["source"], report["frames_total"], report["frames_with_hand"]), ("open3d", 20, 20))
        track = self.call("GET", f"/v1/demos/{demo_id}/track", status=200).json()
        self.assertEqual(track["kind"], "hand_track")
        self.assertEqual(track["filter_window"], 1, "the server stores the raw track; each version filters it")
        self.assertEqual(len(track["samples"]), 20)
        learn = self.server.wait_job(extract["next_job"], timeout=60)
        self.assertEqual(learn["state"], "done", learn)
        t = self.call("GET", "/v1/libraries/rec/skills/slide/trajectory?start=0.1,0.1,0.8&goal=0.2,0.1,0.8", status=200).json()
        self.assertEqual(t["kind"], "trajectory")
        self.assertGreater(len(t["t"]), 10)

        # The paper's figures, for a web face: Fig. 4 of the track (raw against filtered, by
        # default a third of a second of its 30 fps: k = 10), and Fig. 5 of a trajectory beside
        # the demonstration it learned from, with the demonstration's thumb-index distance.
        fig4 = self.call("GET", f"/v1/demos/{demo_id}/track?format=svg", status=200)
        self.assertEqual(fig4.headers["content-type"], "image/svg+xml")
        svg = fig4.body.decode()
        # The grasp measure by default is the whole hand's closure, shown as the hand's opening;
        # the hand's rotation from frame to frame is its orientation's jitter.
        for label in ("yaw [deg]", "pitch [deg]", "roll [deg]", "mean filter, k = 10", "hand opening",
                      "rotation from the frame before [deg]", "time [s]"):
            self.assertIn(label, svg)
        by_accept = self.call("GET", f"/v1/demos/{demo_id}/track?filter_window=5", headers={"Accept": "image/svg+xml"}, status=200)
        self.assertIn("mean filter, k = 5", by_accept.body.decode())
        err = self.call("GET", f"/v1/demos/{demo_id}/track?format=svg&filter_window=0", status=400).json()
        self.assertEqual(err["field"], "filter_window")
        fig5 = self.call("GET", "/v1/libraries/rec/skills/slide/trajectory?start=0.1,0.1,0.8&goal=0.2,0.1,0.8&format=svg", status=200)
        self.assertEqual(fig5.headers["content-type"], "image/svg+xml")
        svg = fig5.body.decode()
        for label in ("X [m]", "yaw [deg]", "gripper [1 closed]", "generated", "demonstration",
                      "thumb-index distance [m] (demonstration)", "time [s]", "rec/slide version 1"):
            self.assertIn(label, svg)
        # Seven panels of the generated trajectory and the demonstration, and the distance.
        self.assertEqual(svg.count("<polyline"), 7 * 2 + 1)

    def test_frames_show_the_track_where_the_camera_saw_the_hand(self):
        # make_test_recording moves the hand 3 px right per frame at a constant depth: the track's
        # 3D landmarks, projected back through the recording's camera, must move the same.
        # Bytes of its own (21 frames), so that deleting its demo leaves no other demo on them.
        body = read(archives.make_zip(self.recording("frames", frames=21), os.path.join(self.work, "frames.zip")))
        r = self.call("POST", "/v1/demos?name=frames&reuse=false", body, 202, content_type="application/zip").json()
        self.assertEqual(self.server.wait_job(r["job"]["id"], timeout=120)["state"], "done")
        demo = r["demo"]["id"]
        first = self.call("GET", f"/v1/demos/{demo}/frames/0?format=json", status=200).json()
        later = self.call("GET", f"/v1/demos/{demo}/frames/10?format=json", status=200).json()
        self.assertEqual((first["width"], first["height"]), (640, 480))
        self.assertEqual(len(first["landmarks"]), 21)
        self.assertTrue(first["sample"]["valid"])
        # The hand as a whole 30 px right at the same height; each landmark within the few pixels
        # MediaPipe's landmarks move by on a shifted image.
        dx = [later["landmarks"][k][0] - first["landmarks"][k][0] for k in range(21)]
        dy = [later["landmarks"][k][1] - first["landmarks"][k][1] for k in range(21)]
        self.assertAlmostEqual(sum(dx) / 21, 30, delta=1.5, msg=dx)
        self.assertAlmostEqual(sum(dy) / 21, 0, delta=1.5, msg=dy)
        for k in range(21):
            self.assertAlmostEqual(dx[k], 30, delta=6, msg=dx)
            self.assertAlmostEqual(dy[k], 0, delta=6, msg=dy)
        for x, y in first["landmarks"]:
            self.assertTrue(0 <= x < 640 and 0 <= y < 480, (x, y))
        self.assertAlmostEqual(later["t"] - first["t"], 10 / 30, places=6)
        # The picture: a JPEG of the asked width (its SOF0 marker), the hand drawn unless asked not to.
        jpeg = self.call("GET", f"/v1/demos/{demo}/frames/10?width=200", status=200)
        self.assertEqual(jpeg.headers["content-type"], "image/jpeg")
        self.assertEqual(jpeg.headers["x-landmarks-drawn"], "true")
        sof = jpeg.body.index(b"\xff\xc0")
        self.assertEqual(int.from_bytes(jpeg.body[sof + 7:sof + 9], "big"), 200)
        self.assertEqual(int.from_bytes(jpeg.body[sof + 5:sof + 7], "big"), 150)
        bare = self.call("GET", f"/v1/demos/{demo}/frames/10?width=200&landmarks=false", status=200)
        self.assertEqual(bare.headers["x-landmarks-drawn"], "false")
        self.assertNotEqual(bare.body, jpeg.body)
        # Bad input names its field; a trajectory demo has no frames.
        # Past the end: the data layer's FrameNotFound, answered by the App as this 404.
        past = self.error(self.call("GET", f"/v1/demos/{demo}/frames/21"), 404, field="n", code="frame_not_found")
        self.assertIn("(0 to 20)", past["detail"])
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{demo}/frames/-1"), 404)["field"], "n")
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{demo}/frames/0?width=5"), 400)["field"], "width")
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{demo}/frames/0?format=png"), 400)["field"], "format")
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{demo}/frames/0?size=1"), 400)["field"], "size")
        csv = self.call("POST", "/v1/demos?name=traj", b"t,x,y,z,qw,qx,qy,qz,grip\n0,0,0,0,1,0,0,0,0\n1,0.1,0,0,1,0,0,0,0\n",
                        202, content_type="text/csv").json()
        self.server.wait_job(csv["job"]["id"], timeout=60)
        self.assertEqual(self.error(self.call("GET", f"/v1/demos/{csv['demo']['id']}/frames/0"), 404)["code"], "no_frames")
        # Deleting the demo (the last one of these bytes) drops the cached frames with the recording.
        self.call("DELETE", f"/v1/demos/{demo}", status=204)
        cache = os.path.join(self.server.data_dir, "cache", "frames")
        self.assertEqual([d for d in os.listdir(cache) if not d.startswith(".")] if os.path.isdir(cache) else [], [])

    def test_extraction_uses_the_orientation_feature_it_is_asked_to_learn_with(self):
        self.call("POST", "/v1/libraries", {"name": "feat"}, 201)
        body = read(archives.make_tar(self.recording("good"), os.path.join(self.work, "feat.tar"), "w"))
        r = self.call("POST", "/v1/demos?learn=feat/palm&bases=10&orientation_feature=palm", body, 202,
                      content_type="application/x-tar")
        extract = self.server.wait_job(r.json()["job"]["id"], timeout=120)
        self.assertEqual(extract["state"], "done", extract)
        track = self.call("GET", f"/v1/demos/{r.json()['demo']['id']}/track", status=200).json()
        self.assertEqual(track["orientation_feature"], "palm")
        learn = self.server.wait_job(extract["next_job"], timeout=60)
        self.assertEqual(learn["state"], "done", learn)
        # A version asking for the other feature fails its job, naming the field.
        r = self.call("POST", "/v1/libraries/feat/skills/palm/versions",
                      {"demo": r.json()["demo"]["id"], "params": {"orientation_feature": "paper"}}, 202)
        other = self.server.wait_job(r.json()["job"]["id"], timeout=60)
        self.assertEqual(other["state"], "failed", other)
        self.assertEqual(other["error"]["field"], "orientation_feature")

    def test_grasp_parameters_by_query_reach_the_extraction(self):
        self.call("POST", "/v1/libraries", {"name": "grip"}, 201)
        body = read(archives.make_zip(self.recording("good"), os.path.join(self.work, "grip.zip")))
        r = self.call("POST", "/v1/demos?learn=grip/depth&grasp_threshold=auto&grasp_measure=depth&grasp_dwell=0.5"
                      "&max_hand_speed=2", body, 202, content_type="application/zip")
        extract = self.server.wait_job(r.json()["job"]["id"], timeout=120)
        self.assertEqual(extract["state"], "done", extract)
        self.assertEqual((extract["params"]["grasp_threshold"], extract["params"]["grasp_measure"],
                          extract["params"]["grasp_dwell"], extract["params"]["max_hand_speed"]), ("auto", "depth", 0.5, 2))
        track = self.call("GET", f"/v1/demos/{r.json()['demo']['id']}/track", status=200).json()
        self.assertEqual((track["grasp_measure"], track["grasp_threshold"]), ("depth", "auto"))
        r = self.call("POST", "/v1/demos?learn=grip/fixed&grasp_threshold=0.07", body, 202, content_type="application/zip")
        extract = self.server.wait_job(r.json()["job"]["id"], timeout=120)
        track = self.call("GET", f"/v1/demos/{r.json()['demo']['id']}/track", status=200).json()
        self.assertEqual((track["grasp_measure"], track["grasp_threshold"]), ("shape", 0.07))
        # Not a number: 400 naming the query parameter; a value the parameters refuse: 422.
        for query, status, field in (("grasp_threshold=wide", 400, "grasp_threshold"),
                                     ("grasp_measure=tips", 422, "grasp_measure"),
                                     ("grasp_threshold=auto&grasp_release_threshold=0.1", 422, "grasp_release_threshold"),
                                     ("max_hand_speed=0", 422, "max_hand_speed")):
            bad = self.call("POST", f"/v1/demos?learn=grip/bad&{query}", body, status, content_type="application/zip")
            self.assertEqual(bad.json()["field"], field, bad.json())

    def test_tar_gz_by_content_type_and_format_parameter(self):
        folder = self.recording("good")
        gz = read(archives.make_tar(folder, os.path.join(self.work, "good.tar.gz"), "w:gz"))
        r = self.call("POST", "/v1/demos", gz, 202, content_type="application/gzip")
        self.assertEqual(self.server.wait_job(r.json()["job"]["id"], timeout=120)["state"], "done")
        zst = read(archives.make_tar_zst(folder, os.path.join(self.work, "good.tar.zst")))
        r = self.call("POST", "/v1/demos?format=archive", zst, 202, content_type="application/octet-stream")
        self.assertEqual(self.server.wait_job(r.json()["job"]["id"], timeout=120)["state"], "done")

    def test_realsense_bag_upload(self):
        raw = os.path.join(self.work, "raw")
        if not os.path.exists(raw):
            subprocess.run([MAKER, HANDS, raw, "--raw", "--depth-half"], check=True)
        out = os.path.join(self.work, "rec.bag")
        writer = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "recording", "write_bag.py")
        subprocess.run(["/usr/bin/python3", writer, raw, out, "--compression", "lz4"], check=True)
        r = self.call("POST", "/v1/demos", read(out), 202, content_type="application/x-rosbag")
        job = self.server.wait_job(r.json()["job"]["id"], timeout=120)
        self.assertEqual(job["state"], "done", job)
        demo = self.call("GET", f"/v1/demos/{r.json()['demo']['id']}", status=200).json()
        self.assertEqual((demo["format"], demo["report"]["source"]), ("bag", "realsense_bag"))
        err = self.call("POST", "/v1/demos?format=bag", b"not a bag at all", 415, content_type="application/octet-stream").json()
        self.assertEqual(err["field"], "body")

    def test_bad_archives_fail_their_job_and_lose_nothing(self):
        before = self.call("GET", "/v1/demos", status=200).json()
        evil = read(archives.tar_with(os.path.join(self.work, "evil.tar"), [("../../etc/x", b"1")]))
        r = self.call("POST", "/v1/demos", evil, 202, content_type="application/x-tar")
        job = self.server.wait_job(r.json()["job"]["id"], timeout=60)
        self.assertEqual(job["state"], "failed")
        self.assertEqual((job["error"]["code"], job["error"]["field"]), ("unusable_recording", "recording"))
        self.assertIn("leaves the archive", job["error"]["message"])
        self.assertFalse(os.path.exists(os.path.join(self.home, "etc", "x")))
        self.assertEqual(os.listdir(os.path.join(self.server.data_dir, "scratch")), [], "unpacked files are removed")
        # A recording without a hand: the report says what was seen.
        body = read(archives.make_zip(self.recording("empty", "--no-hand"), os.path.join(self.work, "empty.zip")))
        r = self.call("POST", "/v1/demos", body, 202, content_type="application/zip")
        job = self.server.wait_job(r.json()["job"]["id"], timeout=120)
        self.assertEqual(job["state"], "failed")
        self.assertIn("no usable hand", job["error"]["message"])
        self.assertEqual(job["error"]["report"]["frames_with_hand"], 0)
        self.assertEqual(job["error"]["report"]["frames_total"], 20)
        demo = self.call("GET", f"/v1/demos/{r.json()['demo']['id']}", status=200).json()
        self.assertEqual(demo["status"], "failed")
        after = self.call("GET", "/v1/demos", status=200).json()
        ids = {d["id"] for d in after["demos"]} if isinstance(after, dict) else {d["id"] for d in after}
        old = {d["id"] for d in before["demos"]} if isinstance(before, dict) else {d["id"] for d in before}
        self.assertTrue(old <= ids, "earlier demos are all still there")
        # Not an archive at all: refused at once.
        err = self.call("POST", "/v1/demos?format=archive", b"plain text, not frames", 415,
                        content_type="application/octet-stream").json()
        self.assertEqual((err["code"], err["field"]), ("unsupported_format", "body"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
