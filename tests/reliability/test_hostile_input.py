#!/usr/bin/python3
"""Issue 35's attacks, each a test that failed before its fix, against one mimicd on 127.0.0.1 in one
run: a .bag whose compressed chunk holds a message lying about its length, a 200,000-deep JSON
document over gRPC, image bombs, a batch of trajectories of 2.4 GB, an archive that unpacks past
the free space kept, CSV demos of more rows than a demonstration may have, cross-site writes,
request smuggling, absurd coordinates, idle sockets from one client, writes outside the data
folder, errors naming the machine, a version of 2^63. Then the server must be alive, answer, and
hold everything stored before the attacks as it was. The crafted files are made by
hostile_files.py. The data folder is a 256 MiB tmpfs in a private mount namespace (unshare -m, or
-rm as a normal user); where none can be had, the free-space case is skipped with a message.
Usage: test_hostile_input.py MIMICD EXAMPLE_CSV PLAIN_BAG PROTO_DIR"""
import http.client
import json
import os
import re
import select
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "api"))
sys.path.insert(0, HERE)
import hostile_files as hf  # noqa: E402
from mimicd_harness import Server, read_reply  # noqa: E402

MIMICD, EXAMPLE, PLAIN_BAG, PROTO_DIR = sys.argv[1:5]
CSV = hf.file_bytes(EXAMPLE)
MiB = 1 << 20
TRAJ = "/v1/libraries/lab/skills/pick/trajectory?start=0.4,-0.2,0.2&goal=0.5,0.1,0.3"

GEN = tempfile.mkdtemp(prefix="mimic-hostile-gen-")
subprocess.run(["protoc", f"--proto_path={PROTO_DIR}", f"--python_out={GEN}", f"--grpc_out={GEN}",
                "--plugin=protoc-gen-grpc=/usr/bin/grpc_python_plugin",
                os.path.join(PROTO_DIR, "mimic", "v1", "skill_library.proto")], check=True)
sys.path.insert(0, GEN)
import grpc  # noqa: E402
from mimic.v1 import skill_library_pb2 as pb  # noqa: E402
from mimic.v1 import skill_library_pb2_grpc as rpc  # noqa: E402


DEPTH = hf.depth_png(16, 12)
MACHINE_DETAILS = re.compile(r"(/tmp/|/home/|/usr/|/root/|/work/|/build/|\.cpp\b|\.hpp\b|std::|bad_alloc|pid \d)")


class HostileInput(unittest.TestCase):
    tmpfs = False

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="mimic-hostile-")
        cls.home = os.path.join(cls.work, "home")  # the server's $HOME: nothing may appear in it
        os.makedirs(cls.home)
        data = os.path.join(cls.work, "data")
        os.makedirs(data)
        if os.environ.get("MIMIC_TMPFS"):
            cls.tmpfs = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256m", "tmpfs", data],
                                       capture_output=True).returncode == 0
        port_file = os.path.join(cls.work, "grpc-port")
        cls.server = Server(MIMICD, data_dir=data, env={"HOME": cls.home},
                            args=["--grpc-port", "0", "--grpc-port-file", port_file, "--max-connections", "50"]).start()
        for _ in range(200):  # written before the HTTP port file; bounded anyway
            if os.path.exists(port_file):
                break
            time.sleep(0.02)
        cls.channel = grpc.insecure_channel(f"127.0.0.1:{open(port_file).read().strip()}")
        cls.grpc = rpc.SkillLibraryStub(cls.channel)
        # What must survive every attack: a library, a demo, a learned version.
        s = cls.server
        assert s.request("POST", "/v1/libraries", {"name": "lab"}).status == 201
        r = s.request("POST", "/v1/demos?format=csv&learn=lab/pick", CSV, content_type="text/csv")
        assert r.status == 202, r
        assert s.wait_job(s.wait_job(r.json()["job"]["id"])["next_job"])["state"] == "done"
        cls.before = cls.stored()

    @classmethod
    def stored(cls):
        s = cls.server
        versions = s.request("GET", "/v1/libraries/lab/skills/pick/versions").json()["versions"]
        return {"demos": [(d["id"], d["status"], d["recording"]["sha256"]) for d in
                          s.request("GET", "/v1/demos?limit=1000").json()["demos"] if d["status"] == "done"],
                "versions": [(v["number"], v["digest"]) for v in versions],
                "trajectory": s.request("GET", TRAJ).body}

    @classmethod
    def tearDownClass(cls):
        cls.channel.close()
        cls.server.stop()
        cls.server.close_log()
        if cls.tmpfs:
            subprocess.run(["umount", cls.server.data_dir], capture_output=True)
        shutil.rmtree(cls.work, ignore_errors=True)
        shutil.rmtree(GEN, ignore_errors=True)

    # --- helpers --------------------------------------------------------------------------------------

    def setUp(self):
        self.assertIsNone(self.server.proc.poll(), "mimicd died before this test:\n" + self.server.output()[-3000:])

    def tearDown(self):
        self.assert_alive()

    def assert_alive(self):
        self.assertIsNone(self.server.proc.poll(), "mimicd died:\n" + self.server.output()[-3000:])
        self.assertEqual(self.server.request("GET", "/healthz").status, 200)
        self.assertEqual(self.server.request("GET", TRAJ).status, 200)

    def upload(self, body, format, content_type, name="hostile"):
        r = self.server.request("POST", f"/v1/demos?format={format}&reuse=false&name={name}", body, content_type=content_type)
        self.assertEqual(r.status, 202, repr(r))
        return self.server.wait_job(r.json()["job"]["id"], timeout=120)

    def failed_with(self, job, *fragments, code="unusable_recording"):
        self.assertEqual(job["state"], "failed", job)
        self.assertEqual(job["error"]["code"], code, job)
        for f in fragments:
            self.assertIn(f, job["error"]["message"], job)
        self.assertIsNone(MACHINE_DETAILS.search(json.dumps(job["error"])), job["error"])
        return job["error"]

    def raw(self, request, limit=5):
        with socket.create_connection(("127.0.0.1", self.server.port), timeout=10) as s:
            s.sendall(request)
            return read_reply(s, limit)

    # --- 1: a .bag whose compressed chunk holds a lying message ----------------------------------------

    def test_01_a_message_lying_inside_a_compressed_chunk(self):
        bag = hf.bag_with_a_lying_message_in_a_bz2_chunk(hf.file_bytes(PLAIN_BAG))
        self.assertLess(len(bag), 40000)
        job = self.upload(bag, "bag", "application/x-rosbag")
        self.failed_with(job, "the record at offset 21003 of the chunk at byte 4117")
        self.assertEqual(job["attempts"], 1)  # failed once and for all, not requeued

    # --- 2: a deep JSON document over gRPC (and HTTP) --------------------------------------------------

    def test_02_a_deeply_nested_document(self):
        deep = hf.deep_json(200000)
        with self.assertRaises(grpc.RpcError) as refused:
            self.grpc.ImportLibrary(pb.Document(json=deep), timeout=30)
        self.assertEqual(refused.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("deeper than 64 levels", refused.exception.details())
        r = self.server.request("POST", "/v1/libraries/import", deep.encode(), content_type="application/json")
        self.assertEqual(r.status, 400, repr(r))
        self.assertEqual(r.json()["field"], "body")
        self.assertIn("deeper than 64 levels", r.json()["detail"])

    # --- 3: image bombs --------------------------------------------------------------------------------

    def test_03_image_bombs_are_refused_from_their_headers(self):
        bomb = hf.open3d_zip("000000.png", hf.png_bomb(16384), DEPTH)
        self.assertLess(len(bomb), 4 * MiB)
        self.failed_with(self.upload(bomb, "archive", "application/zip", "png-bomb"),
                         "color frame 000000.png declares 16384x16384 pixels", "it was not decoded")
        claims = hf.open3d_zip("000000.jpg", hf.jpeg_header(65000, 65000), DEPTH)
        self.failed_with(self.upload(claims, "archive", "application/zip", "jpeg-bomb"), "declares 65000x65000 pixels")
        other = hf.open3d_zip("000000.jpg", hf.jpeg_header(640, 480), DEPTH)
        self.failed_with(self.upload(other, "archive", "application/zip", "jpeg-size"),
                         "declares 640x480 pixels but the recording's frames are 16x12")
        tiff = hf.open3d_zip("000000.png", b"II*\0" + b"\0" * 64, DEPTH)
        self.failed_with(self.upload(tiff, "archive", "application/zip", "tiff"), "is not a PNG or JPEG image")

    # --- 4: a batch of trajectories past its budget ----------------------------------------------------

    def test_04_a_batch_past_its_sample_budget(self):
        pair = {"start": [0.4, -0.2, 0.2], "goal": [0.5, 0.1, 0.3], "duration": 66, "dt": 0.001}
        body = {"requests": [pair] * 100, "precision": "full"}
        r = self.server.request("POST", "/v1/libraries/lab/skills/pick/trajectories", body)  # once: 37 s, 5 GB, a 2.4 GB reply
        self.assertEqual(r.status, 422, repr(r))
        self.assertEqual(r.json()["code"], "too_many_samples")
        self.assertEqual(r.json()["field"], "requests")
        within = {"requests": [dict(pair, duration=2)] * 10}
        self.assertEqual(self.server.request("POST", "/v1/libraries/lab/skills/pick/trajectories", within).status, 200)

    # --- 5: an archive that unpacks past the free space kept -------------------------------------------

    def test_05_unpacking_keeps_the_free_space(self):
        if not self.tmpfs:
            self.skipTest("no tmpfs for the data folder here (needs a private mount namespace)")
        st = os.statvfs(self.server.data_dir)
        free_before = st.f_bavail * st.f_frsize
        archive = hf.tar_gz_of_zeros(3, 100 * MiB)  # 300 MiB unpacked on a 256 MiB disk keeping 64 MiB
        self.failed_with(self.upload(archive, "archive", "application/gzip", "zeros"), "keeping 64 MiB free")
        self.assertEqual(os.listdir(os.path.join(self.server.data_dir, "scratch")), [])
        st = os.statvfs(self.server.data_dir)
        self.assertGreater(st.f_bavail * st.f_frsize, free_before - 8 * MiB, "the unpacked files were left behind")
        r = self.server.request("POST", "/v1/demos?format=csv&name=after-zeros", CSV + b"# after\n", content_type="text/csv")
        self.assertEqual(r.status, 202, repr(r))

    # --- 6: CSV demos of more rows than a demonstration may have ---------------------------------------

    def test_06_a_demo_of_too_many_rows_is_refused_before_it_is_parsed(self):
        big = hf.csv_rows(600000)  # 12 MB
        error = self.failed_with(self.upload(big, "csv", "text/csv", "long"), "has 600000 samples",
                                 "a demonstration may have at most 100000")
        self.assertEqual(error["field"], "demo")

    # --- 7: cross-site writes --------------------------------------------------------------------------

    def test_07_cross_site_writes_are_refused(self):
        s = self.server
        demos = len(s.request("GET", "/v1/demos?limit=1000").json()["demos"])
        bag = hf.file_bytes(PLAIN_BAG)
        r = s.request("POST", "/v1/demos?format=bag", bag, content_type="text/plain")
        self.assertEqual((r.status, r.json()["field"]), (415, "Content-Type"), repr(r))
        r = s.request("POST", "/v1/demos?format=bag", bag)  # no Content-Type at all
        self.assertEqual(r.status, 415, repr(r))
        r = s.request("POST", "/v1/libraries", b'{"name": "nocontenttype"}')
        self.assertEqual((r.status, r.json()["field"]), (415, "Content-Type"), repr(r))
        r = s.request("POST", "/v1/libraries", {"name": "evil"}, headers={"Origin": "http://evil.example"})
        self.assertEqual((r.status, r.json()["code"]), (403, "cross_origin"), repr(r))
        r = s.request("POST", "/v1/demos?format=csv", CSV, content_type="text/csv", headers={"Origin": "null"})
        self.assertEqual(r.status, 403, repr(r))
        r = s.request("DELETE", "/v1/libraries/lab", headers={"Host": f"rebound.example:{s.port}"})
        self.assertEqual((r.status, r.json()["code"]), (403, "host_not_allowed"), repr(r))
        self.assertEqual(len(s.request("GET", "/v1/demos?limit=1000").json()["demos"]), demos)
        self.assertEqual(s.request("GET", "/v1/libraries/evil").status, 404)
        # The same origin (the web face's own pages) writes as before.
        r = s.request("POST", "/v1/libraries", {"name": "same-origin"}, headers={"Origin": f"http://127.0.0.1:{s.port}"})
        self.assertEqual(r.status, 201, repr(r))

    # --- 8: request smuggling --------------------------------------------------------------------------

    def test_08_a_transfer_encoding_not_ending_in_chunked_is_refused_and_closes(self):
        smuggled = b"DELETE /v1/libraries/lab HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
        for coding in (b"xchunked", b"chunked, identity", b"identity"):
            reply = self.raw(b"POST /v1/libraries HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                             b"Transfer-Encoding: " + coding + b"\r\n\r\n" + smuggled)
            self.assertTrue(reply.startswith(b"HTTP/1.1 400"), (coding, reply[:300]))
            self.assertEqual(reply.count(b"HTTP/1.1 "), 1, (coding, reply))  # the body never ran as a request
            self.assertIn(b"bad_transfer_encoding", reply)
        self.assertEqual(self.server.request("GET", "/v1/libraries/lab").status, 200)

    # --- 9: absurd values ------------------------------------------------------------------------------

    def test_09_absurd_coordinates_are_refused_naming_the_row_and_field(self):
        error = self.failed_with(self.upload(hf.csv_with("1e308"), "csv", "text/csv", "absurd"), "within 10 m")
        self.assertEqual(error["field"], "line 5, column x")
        demo = {"kind": "demonstration", "schema_version": 1, "t": [0.1 * k for k in range(6)],
                "position": [[0.3, 0.1, 0.2]] * 3 + [[0.3, 1e300, 0.2]] + [[0.3, 0.1, 0.2]] * 2,
                "orientation": [[1, 0, 0, 0]] * 6, "grip": [0] * 6}
        error = self.failed_with(self.upload(json.dumps(demo).encode(), "json", "application/json", "absurd-json"), "within 10 m")
        self.assertEqual(error["field"], "position[3][1]")
        # The library's export imports again (nothing absurd was learned into it).
        export = self.server.request("GET", "/v1/libraries/lab/export").json()
        export["library"]["name"] = "lab-again"
        self.assertEqual(self.server.request("POST", "/v1/libraries/import", export).status, 201)

    # --- 10: the lesser ones ---------------------------------------------------------------------------

    def test_10a_one_clients_idle_sockets_hold_only_its_share(self):
        held = []
        try:
            for _ in range(50):  # --max-connections 50: this address's share is 12
                held.append(socket.create_connection(("127.0.0.1", self.server.port), timeout=10))
            # The server has taken them all once the 38 past the share are refused (bounded wait).
            refused, waiting, deadline = 0, list(held), time.time() + 15
            while refused < 38 and time.time() < deadline:
                ready, _, _ = select.select(waiting, [], [], 0.5)
                for s in ready:
                    waiting.remove(s)
                    reply = read_reply(s, 5)
                    self.assertTrue(reply.startswith(b"HTTP/1.1 503") and b"its share of the 50" in reply, reply[:300])
                    refused += 1
            # At least 38: a socket of an earlier request that the server has not yet seen close
            # still counts against this address's 12, so a 39th may be refused too.
            self.assertGreaterEqual(refused, 38, "one address held more than its share")
            other = socket.socket()
            other.settimeout(10)
            other.bind(("127.0.0.2", 0))  # another client, on the loopback too
            other.connect(("127.0.0.1", self.server.port))
            other.sendall(b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
            reply = read_reply(other, 5)
            other.close()
            self.assertTrue(reply.startswith(b"HTTP/1.1 200"), reply[:300])
        finally:
            for s in held:
                s.close()
        deadline = time.time() + 10  # the server sees the closed sockets go
        while time.time() < deadline and self.server.request("GET", "/healthz").status != 200:
            time.sleep(0.05)

    def test_10b_reading_a_bag_writes_nothing_outside_the_data_folder(self):
        # rospack (under rosbag_storage's plugin loader) writes its cache to $ROS_HOME, else to the
        # user's home from the password database (not $HOME): it must land in the data folder.
        self.upload(hf.file_bytes(PLAIN_BAG), "bag", "application/x-rosbag", "plain-bag")
        ros_home = os.path.join(self.server.data_dir, "cache", "ros")
        self.assertTrue(os.path.isdir(ros_home) and any(n.startswith("rospack_cache") for n in os.listdir(ros_home)),
                        "the .bag reader's cache is not in the data folder")
        self.assertEqual(os.listdir(self.home), [], "the server wrote into $HOME")

    def test_10c_errors_name_the_problem_not_the_machine(self):
        error = self.failed_with(self.upload(hf.zip_with_a_name_clash(), "archive", "application/zip", "clash"),
                                 "clashes with another entry")
        self.assertNotIn("disk full", error["message"])
        for job in self.server.request("GET", "/v1/jobs?state=failed&limit=1000").json()["jobs"]:
            self.assertIsNone(MACHINE_DETAILS.search(json.dumps(job["error"])), job)

    def test_10d_a_version_past_int64_is_refused_not_wrapped(self):
        r = self.server.request("PUT", "/v1/libraries/lab/skills/pick/aliases/huge", b'{"version": 9223372036854775808}',
                                content_type="application/json")
        self.assertEqual((r.status, r.json()["field"]), (400, "version"), repr(r))
        self.assertNotIn(b"-9223372036854775808", r.body)

    # --- and it survived them all ----------------------------------------------------------------------

    def test_zz_the_server_survived_every_attack_with_nothing_stored_lost(self):
        self.assert_alive()
        now = self.stored()
        for demo in self.before["demos"]:
            self.assertIn(demo, now["demos"])
        self.assertEqual(now["versions"], self.before["versions"])
        self.assertEqual(now["trajectory"], self.before["trajectory"])
        self.assertEqual(self.server.output().count("listening on"), 1, "mimicd was restarted")


def main():
    if not os.environ.get("MIMIC_TMPFS"):
        # Re-run inside a private mount namespace, where this test may mount its own tmpfs.
        flags = "-m" if os.geteuid() == 0 else "-rm"
        probe = subprocess.run(["unshare", flags, "true"], capture_output=True)
        if probe.returncode == 0:
            os.execvpe("unshare", ["unshare", flags, sys.executable] + sys.argv, dict(os.environ, MIMIC_TMPFS="1"))
        print(f"no private mount namespace here ({probe.stderr.decode().strip()}): the free-space case is skipped",
              file=sys.stderr)
    unittest.main(argv=[sys.argv[0], "-v"] + sys.argv[5:])  # then unittest's own options (-k PATTERN)


if __name__ == "__main__":
    main()
