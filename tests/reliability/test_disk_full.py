#!/usr/bin/python3
"""A full disk under mimicd: its data folder on a 16 MiB tmpfs (mounted in a private mount
namespace: `unshare -m`, or `unshare -rm` as a normal user), and a file-size limit
(RLIMIT_FSIZE) as a quota. Uploads that cannot fit are refused up front (507); a disk that fills
mid-upload gives 507 and drops the partial file; a database that cannot grow answers 507, never
500; everything stored before stays intact and the server keeps serving.
Usage: test_disk_full.py MIMICD EXAMPLE_CSV"""
import json
import os
import resource
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "api"))
from mimicd_harness import Server, read_reply  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1], sys.argv[2]
CSV = open(EXAMPLE, "rb").read()
MiB = 1 << 20


def padded_csv(size):
    """A valid demonstration CSV of `size` bytes (comment lines pad it)."""
    pad = size - len(CSV)
    return b"#" * (pad % 1024) + b"\n" + (b"#" * 1023 + b"\n") * (pad // 1024 - 1) + CSV if pad > 1024 else CSV


def open_upload(port, length):
    s = socket.create_connection(("127.0.0.1", port), timeout=30)
    s.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\nConnection: close\r\n"
              b"Content-Length: " + str(length).encode() + b"\r\n\r\n")
    return s


def finish_upload(s, body):
    try:
        s.sendall(body)
    except (BrokenPipeError, ConnectionResetError):
        pass  # refused mid-body: the reply is already there
    reply = read_reply(s, 120)  # until the server closes the connection: the bound only for a server that never does
    s.close()
    return reply


class Store:
    """Checks shared by both kinds of full disk."""

    def integrity(self):
        db = sqlite3.connect(os.path.join(self.server.data_dir, "mimic.db"))
        try:
            self.assertEqual(db.execute("PRAGMA integrity_check").fetchone()[0], "ok")
        finally:
            db.close()

    def learned(self):
        s = self.server
        self.assertEqual(s.request("POST", "/v1/libraries", {"name": "lab"}).status, 201)
        r = s.request("POST", "/v1/demos?format=csv&learn=lab/pick", CSV, content_type="text/csv")
        self.assertEqual(r.status, 202, repr(r))
        extract = s.wait_job(r.json()["job"]["id"])
        self.assertEqual(s.wait_job(extract["next_job"])["state"], "done")
        return r.json()["demo"]["id"]

    def assert_intact(self, demo):
        s = self.server
        self.assertEqual(s.request("GET", f"/v1/demos/{demo}").json()["status"], "done")
        r = s.request("GET", "/v1/libraries/lab/skills/pick/trajectory?start=0.4,-0.2,0.2&goal=0.5,0.1,0.3")
        self.assertEqual(r.status, 200, repr(r))
        self.assertEqual(os.listdir(os.path.join(s.data_dir, "uploads")), [], "a partial upload was left behind")
        self.integrity()

    def assert_disk_full(self, reply):
        self.assertTrue(reply.startswith(b"HTTP/1.1 507"), reply[:300])
        self.assertIn(b'"code":"disk_full"', reply)


@unittest.skipUnless(os.environ.get("MIMIC_TMPFS"), "needs a private mount namespace (see below)")
class TmpfsFull(Store, unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="mimic-full-")
        self.data = os.path.join(self.work, "data")
        os.makedirs(self.data)
        subprocess.run(["mount", "-t", "tmpfs", "-o", "size=16m", "tmpfs", self.data], check=True)
        self.server = Server(MIMICD, data_dir=self.data, args=["--min-free-space", str(MiB)]).start()

    def tearDown(self):
        self.server.stop()
        self.server.close_log()
        subprocess.run(["umount", self.data], check=False)
        shutil.rmtree(self.work, ignore_errors=True)

    def test_an_upload_that_cannot_fit_is_refused_up_front(self):
        demo = self.learned()
        body = padded_csv(20 * MiB)
        reply = finish_upload(open_upload(self.server.port, len(body)), body)
        self.assert_disk_full(reply)
        self.assertIn(b'"field":"body"', reply)
        self.assert_intact(demo)

    def test_a_disk_filling_mid_upload(self):
        demo = self.learned()
        # Both fit on their own when their headers arrive; together they do not.
        first, second = padded_csv(8 * MiB), padded_csv(8 * MiB - 10)
        a = open_upload(self.server.port, len(first))
        b = open_upload(self.server.port, len(second))
        reply_a = finish_upload(a, first)
        reply_b = finish_upload(b, second)
        self.assertTrue(reply_a.startswith(b"HTTP/1.1 202"), reply_a[:300])
        self.assert_disk_full(reply_b)
        self.assert_intact(demo)
        # Freeing space (deleting the big demo) makes room again.
        created = json.loads(reply_a.split(b"\r\n\r\n", 1)[1])
        big = created["demo"]["id"]
        self.server.wait_job(created["job"]["id"])
        self.assertEqual(self.server.request("DELETE", f"/v1/demos/{big}").status, 204)
        r = self.server.request("POST", "/v1/demos?format=csv&name=after", padded_csv(4 * MiB), content_type="text/csv")
        self.assertEqual(r.status, 202, repr(r))

    def test_a_database_that_cannot_grow(self):
        demo = self.learned()
        ballast = os.path.join(self.data, "ballast")
        with open(ballast, "wb", buffering=0) as f:  # fill the file system to the last byte
            try:
                while True:
                    f.write(b"\0" * 65536)
            except OSError:
                pass
            try:
                while True:
                    f.write(b"\0")
            except OSError:
                pass
        created, full = [], 0
        for i in range(300):  # bounded: libraries until the database must grow
            r = self.server.request("POST", "/v1/libraries", {"name": f"lib{i}", "description": "x" * 2000})
            self.assertIn(r.status, (201, 507), repr(r))
            if r.status == 201:
                created.append(f"lib{i}")
            else:
                self.assertEqual(r.json()["code"], "disk_full")
                full += 1
                if full >= 3:
                    break
            self.assertEqual(self.server.request("GET", "/healthz").status, 200)
        self.assertGreater(full, 0, "300 writes on a full disk all succeeded")
        r = self.server.request("GET", "/v1/libraries/lab/skills/pick/trajectory?start=0.4,-0.2,0.2&goal=0.5,0.1,0.3")
        self.assertEqual(r.status, 200, "reads stop on a full disk")
        os.remove(ballast)
        self.assert_intact(demo)
        for name in created:
            self.assertEqual(self.server.request("GET", f"/v1/libraries/{name}").status, 200, name)
        self.assertEqual(self.server.request("POST", "/v1/libraries", {"name": "after"}).status, 201)


class FileSizeLimit(Store, unittest.TestCase):
    """RLIMIT_FSIZE of 4 MiB on the server process: a write past it fails (EFBIG), as on a quota."""

    def setUp(self):
        def limit():
            resource.setrlimit(resource.RLIMIT_FSIZE, (4 * MiB, 4 * MiB))
        self.server = Server(MIMICD, preexec_fn=limit).start()

    def tearDown(self):
        self.server.stop()
        self.server.close_log()
        shutil.rmtree(self.server.data_dir, ignore_errors=True)

    def test_an_upload_past_the_quota(self):
        demo = self.learned()
        body = padded_csv(6 * MiB)
        self.assert_disk_full(finish_upload(open_upload(self.server.port, len(body)), body))
        self.assertIsNone(self.server.proc.poll(), "the server died at the file-size limit")
        self.assert_intact(demo)
        r = self.server.request("POST", "/v1/demos?format=csv&name=small", CSV + b"# another\n", content_type="text/csv")
        self.assertEqual(r.status, 202, repr(r))


def main():
    if not os.environ.get("MIMIC_TMPFS"):
        # Re-run inside a private mount namespace, where this test may mount its own tmpfs.
        flags = "-m" if os.geteuid() == 0 else "-rm"
        probe = subprocess.run(["unshare", flags, "true"], capture_output=True)
        if probe.returncode == 0:
            env = dict(os.environ, MIMIC_TMPFS="1")
            os.execvpe("unshare", ["unshare", flags, sys.executable] + sys.argv, env)
        print(f"no private mount namespace here ({probe.stderr.decode().strip()}): the tmpfs cases are skipped",
              file=sys.stderr)
    unittest.main(argv=[sys.argv[0], "-v"])


if __name__ == "__main__":
    main()
