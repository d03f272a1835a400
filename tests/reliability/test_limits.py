#!/usr/bin/python3
"""Hostile clients against mimicd on 127.0.0.1, each a test with bounded waits: slow headers and
slow bodies (slowloris) cut off by the timeouts, oversized headers and bodies refused, the
connection cap, a flood of uploads limited with 429 while trajectory reads go on, a full job
queue, path traversal, NaN/inf/huge numbers, wrong content types, bad tokens.
Usage: test_limits.py MIMICD_BINARY EXAMPLE_CSV"""
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server, ServerTestCase, read_reply  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1], sys.argv[2]
CSV = open(EXAMPLE, "rb").read()
TOKEN = "s3cret"
AUTH = {"Authorization": f"Bearer {TOKEN}"}
TRAJ = "/v1/libraries/lab/skills/pick/trajectory"
GOOD_QUERY = "start=0.4,-0.2,0.2&goal=0.5,0.1,0.3"


class Limits(ServerTestCase):
    MIMICD = MIMICD
    # Every client here is 127.0.0.1: its share is the whole cap (one address's share:
    # test_hostile_input.py).
    server_args = ("--token", TOKEN, "--request-timeout", "2", "--max-connections", "24", "--max-connections-per-client", "24",
                   "--max-uploads", "2", "--max-queued-jobs", "3")

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        s = cls.server
        assert s.request("POST", "/v1/libraries", {"name": "lab"}, headers=AUTH).status == 201
        r = s.request("POST", "/v1/demos?format=csv&learn=lab/pick", CSV, headers=AUTH, content_type="text/csv")
        assert r.status == 202, r
        extract = s.wait_job(r.json()["job"]["id"])
        assert s.wait_job(extract["next_job"])["state"] == "done"
        cls.demo = r.json()["demo"]["id"]

    def connect(self):
        return socket.create_connection(("127.0.0.1", self.server.port), timeout=10)

    def assert_reads_work(self):
        r = self.server.request("GET", f"{TRAJ}?{GOOD_QUERY}")
        self.assertEqual(r.status, 200, repr(r))

    # --- slow and oversized requests -------------------------------------------------------------

    def test_slow_header_is_cut_off(self):
        start = time.time()
        with self.connect() as sock:
            sock.sendall(b"GET /healthz HTTP/1.1\r\n")
            closed = False
            for _ in range(40):  # one header byte every 0.2 s: never finishes within the 2 s timeout
                try:
                    sock.sendall(b"X")
                except (BrokenPipeError, ConnectionResetError):
                    closed = True
                    break
                time.sleep(0.2)
                sock.settimeout(0.01)
                try:
                    if sock.recv(1) == b"":
                        closed = True
                        break
                except socket.timeout:
                    pass
        self.assertTrue(closed, "a header trickling for 8 s was not cut off")
        self.assertLess(time.time() - start, 5)
        self.assert_reads_work()

    def test_slow_upload_body_is_cut_off(self):
        with self.connect() as sock:
            sock.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                         b"Authorization: Bearer " + TOKEN.encode() + b"\r\nContent-Length: 100000\r\n\r\n")
            start, reply = time.time(), b""
            sock.settimeout(0.05)
            while time.time() - start < 10 and not reply:  # 20 bytes every 0.1 s: under the 16 KiB/s floor
                try:
                    sock.sendall(b"#" * 20)
                    reply = sock.recv(65536)
                except socket.timeout:
                    pass
                except (BrokenPipeError, ConnectionResetError):
                    break
                time.sleep(0.1)
            reply += read_reply(sock, 2)
        self.assertTrue(reply.startswith(b"HTTP/1.1 408"), reply[:200])
        self.assertIn(b'"code":"too_slow"', reply)
        self.assertLess(time.time() - start, 6)
        self.assertEqual(os.listdir(os.path.join(self.server.data_dir, "uploads")), [])

    def test_stalled_json_body_is_cut_off(self):
        with self.connect() as sock:
            sock.sendall(b"POST /v1/libraries HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                         b"Authorization: Bearer " + TOKEN.encode() + b"\r\nContent-Length: 50\r\n\r\n{\"na")
            start = time.time()
            reply = read_reply(sock, 8)
        self.assertLess(time.time() - start, 5, "a stalled body held the connection")
        self.assertNotIn(b"201", reply[:20])

    def test_oversized_header_and_body(self):
        with self.connect() as sock:
            sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + b"a" * 20000 + b"\r\n\r\n")
            reply = read_reply(sock, 5)
        self.assertTrue(reply.startswith(b"HTTP/1.1 431"), reply[:200])
        with self.connect() as sock:
            sock.sendall(b"POST /v1/libraries/import HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                         b"Authorization: Bearer " + TOKEN.encode() + b"\r\nContent-Length: " +
                         str(100 << 20).encode() + b"\r\n\r\n")
            reply = read_reply(sock, 5)
        self.assertTrue(reply.startswith(b"HTTP/1.1 413"), reply[:200])
        self.assertIn(b'"field":"body"', reply)
        # Replies refused before routing are counted too.
        metrics = self.server.request("GET", "/metrics").body.decode()
        self.assertIn('mimic_http_requests_total{route="unrouted",method="unknown",status="431"}', metrics)
        self.assertIn('mimic_http_requests_total{route="unrouted",method="POST",status="413"}', metrics)
        self.assert_reads_work()

    def test_upload_query_is_checked_before_the_body(self):
        # The header promises 50 MB and no byte of it is sent: a mistake in the URL or the
        # Content-Type is answered at once, and nothing reaches the uploads folder.
        for query, ctype, status, field in [("format=csv&learn=lab/x&bogus=1", "text/csv", 400, "bogus"),
                                            ("format=csv&learn=lab/x&bases=-5", "text/csv", 422, "bases"),
                                            ("format=csv&learn=nolib/x", "text/csv", 404, None),
                                            ("name=x", "application/octet-stream", 415, "format"),
                                            ("format=pdf", "text/csv", 415, "format")]:
            with self.connect() as sock:
                sock.sendall(f"POST /v1/demos?{query} HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer {TOKEN}\r\n"
                             f"Content-Type: {ctype}\r\nContent-Length: {50 << 20}\r\n\r\n".encode())
                start = time.time()
                reply = read_reply(sock, 5)
            self.assertLess(time.time() - start, 1.5, query)
            self.assertTrue(reply.startswith(f"HTTP/1.1 {status}".encode()), (query, reply[:300]))
            if field:
                self.assertIn(f'"field":"{field}"'.encode(), reply, query)
        self.assertEqual(os.listdir(os.path.join(self.server.data_dir, "uploads")), [])
        self.assert_reads_work()

    def test_connection_cap(self):
        held = []
        try:
            # Accepted in order by one acceptor, so the next is the 25th the server counts (no
            # pause: the held ones are idle, and the 2 s request timeout would start closing them).
            for _ in range(24):
                held.append(self.connect())
            with self.connect() as extra:
                extra.sendall(b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
                reply = read_reply(extra, 3)
            self.assertTrue(reply.startswith(b"HTTP/1.1 503"), reply[:200])
            self.assertIn(b"too_many_connections", reply)
        finally:
            for s in held:
                s.close()
        # The idle ones are gone (closed here, or timed out there): service is back.
        deadline = time.time() + 5
        while time.time() < deadline and self.server.request("GET", "/healthz").status != 200:
            time.sleep(0.1)
        self.assert_reads_work()

    # --- floods -----------------------------------------------------------------------------------

    def test_upload_flood_is_limited_and_reads_go_on(self):
        # Two uploads hold both slots (headers sent, bodies trickling); the third is refused at once.
        holders = []
        try:
            for _ in range(2):
                s = self.connect()
                s.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                          b"Authorization: Bearer " + TOKEN.encode() + b"\r\nContent-Length: 100000\r\n\r\n# ")
                holders.append(s)
            # Until both hold their slot: a slot is taken before the upload's file is opened.
            uploads, deadline = os.path.join(self.server.data_dir, "uploads"), time.monotonic() + 30
            while len(os.listdir(uploads)) < 2:
                self.assertLess(time.monotonic(), deadline, f"the two uploads never started: {os.listdir(uploads)}")
                time.sleep(0.02)
            r = self.call("POST", "/v1/demos?format=csv", CSV, headers=AUTH, content_type="text/csv")
            err = self.error(r, 429, code="too_many_uploads")
            self.assertEqual(r.headers.get("retry-after"), "1")
            # Reads are not starved: a burst of trajectories while the uploads hold their slots.
            t0 = time.time()
            for _ in range(50):
                self.assert_reads_work()
            self.assertLess(time.time() - t0, 10)
            self.assertIn("uploads", err["detail"])
        finally:
            for s in holders:
                s.close()
        deadline = time.time() + 5  # the slots free when the server sees the closed connections
        while time.time() < deadline:
            r = self.server.request("POST", "/v1/demos?format=csv&name=after", CSV, headers=AUTH, content_type="text/csv")
            if r.status != 429:
                break
            time.sleep(0.1)
        self.assertEqual(r.status, 202, repr(r))
        self.server.wait_job(r.json()["job"]["id"])

    def test_full_job_queue(self):
        # Learn requests queue faster than the one worker learns: the cap of 3 answers within a
        # few (bounded at 40), and its 429 names the queue.
        statuses = []
        for i in range(40):
            r = self.call("POST", "/v1/libraries/lab/skills/flood/versions",
                          {"demo": self.demo, "params": {"bases": 10 + i}}, headers=AUTH)
            statuses.append(r.status)
            if r.status == 429:
                self.error(r, 429, code="too_many_jobs")
                self.assertEqual(r.headers.get("retry-after"), "5")
                break
        self.assertIn(429, statuses, f"40 learn requests never met the queue cap of 3: {statuses}")
        self.assertTrue(all(s in (202, 429) for s in statuses), statuses)
        self.assert_reads_work()
        # The queue drains (bounded), so the tests after this one can upload again.
        deadline = time.time() + 120
        while time.time() < deadline:
            m = re.search(r'mimic_jobs\{state="queued"\} (\d+)', self.server.request("GET", "/metrics").body.decode())
            if not m or int(m.group(1)) == 0:
                break
            time.sleep(0.1)
        else:
            self.fail("the job queue did not drain within 120 s")

    # --- hostile values ---------------------------------------------------------------------------

    def test_path_traversal(self):
        for path in ["/v1/libraries/..%2F..%2Fetc", "/v1/libraries/../../etc/passwd", "/v1/libraries/%2e%2e",
                     "/v1/libraries/lab/skills/..%2Fpick", "/v1/demos/..%2F1", "/v1/demos/1%2F..%2F..%2Fmimic.db",
                     "/v1/libraries/lab%00/skills", "/../mimic.db"]:
            r = self.server.request("GET", path)
            self.assertIn(r.status, (400, 404), f"{path}: {r!r}")
            self.assertNotIn(b"SQLite format", r.body)
        r = self.call("POST", "/v1/libraries", {"name": "../x"}, headers=AUTH)
        self.error(r, 400, field="name", code="invalid_name")
        r = self.call("POST", "/v1/libraries", {"name": ".hidden"}, headers=AUTH)
        self.error(r, 400, field="name")
        r = self.call("POST", "/v1/demos?format=..%2F..%2Fcsv", CSV, headers=AUTH, content_type="text/csv")
        self.error(r, 415, field="format")
        r = self.call("POST", "/v1/demos?format=csv&learn=..%2Flab/pick", CSV, headers=AUTH, content_type="text/csv")
        self.error(r, 400, field="learn")
        r = self.call("PUT", "/v1/libraries/lab/skills/pick/aliases/..", {"version": 1}, headers=AUTH)
        self.error(r, 400)
        self.assertFalse(os.path.exists(os.path.join(self.home, "x")))

    def test_nan_inf_and_huge_numbers(self):
        cases = [("start=nan,0,0&goal=0.5,0.1,0.3", "start"), ("start=0.4,-0.2,0.2&goal=inf,0,0", "goal"),
                 ("start=0.4,-0.2,0.2&goal=1e308,0,0", "goal"), ("start=0.4,-0.2,0.2&goal=0.5,0.1,0.3&duration=1e300", "duration"),
                 ("start=0.4,-0.2,0.2&goal=0.5,0.1,0.3&dt=1e-300", "dt"), ("start=0.4,-0.2,0.2&goal=0.5,0.1,0.3&duration=-1", "duration"),
                 ("start=0.4,-0.2,0.2&goal=0.5,0.1,0.3&version=99999999999999999999999", "version"),
                 ("start=0x1p3,0,0&goal=0.5,0.1,0.3", "start"), ("start=1e999,0,0&goal=0.5,0.1,0.3", "start"),
                 ("start=0.4,-0.2,0.2&goal=0.5,0.1,0.3&start_orientation=nan,0,0,0", "start_orientation")]
        for query, field in cases:
            r = self.call("GET", f"{TRAJ}?{query}")
            self.assertIn(r.status, (400, 422), f"{query}: {r!r}")
            self.assertEqual(r.json()["field"], field, f"{query}: {r!r}")
        # JSON bodies: NaN is not JSON; huge and non-integer numbers are named.
        for body, field in [(b'{"demo": NaN}', "body"), (b'{"demo": 1e400}', "body"), (b'{"demo": 1.5}', "demo"),
                            (b'{"demo": 1, "params": {"bases": 1e12}}', "params.bases"),
                            (b'{"demo": 1, "params": {"damping": -Infinity}}', "body")]:
            r = self.call("POST", "/v1/libraries/lab/skills/pick/versions", body, headers=AUTH, content_type="application/json")
            self.assertIn(r.status, (400, 422), f"{body}: {r!r}")
            self.assertEqual(r.json()["field"], field, f"{body}: {r!r}")
        r = self.call("POST", "/v1/libraries/lab/skills/pick/trajectories",
                      {"requests": [{"start": [1e308, 0, 0], "goal": [0.5, 0.1, 0.3]}]}, headers=AUTH)
        self.assertIn(r.status, (400, 422), repr(r))
        self.assertEqual(r.json()["field"], "requests[0]", repr(r))
        self.assert_reads_work()

    def test_wrong_content_types(self):
        r = self.call("POST", "/v1/libraries", b'{"name": "ct"}', headers=AUTH, content_type="text/plain")
        self.error(r, 415, field="Content-Type")
        r = self.call("POST", "/v1/libraries/import", b"<xml/>", headers=AUTH, content_type="application/xml")
        self.error(r, 415, field="Content-Type")
        r = self.call("POST", "/v1/demos", CSV, headers=AUTH, content_type="image/png")
        self.error(r, 415, field="format")
        r = self.call("POST", "/v1/demos", CSV, headers=AUTH, content_type="application/zip")
        self.error(r, 415)
        r = self.call("POST", "/v1/libraries", b'{"name": ', headers=AUTH, content_type="application/json")
        self.error(r, 400, field="body", code="invalid_json")
        r = self.call("GET", f"{TRAJ}?{GOOD_QUERY}&format=xml")
        self.error(r, 400, field="format")

    def test_bad_tokens(self):
        for value in [None, "", "Bearer", "Bearer ", "Bearer wrong", "Basic " + TOKEN, "Bearer " + TOKEN.upper(),
                      "Bearer " + TOKEN + "x", "Bearer " + TOKEN[:-1], TOKEN, "Bearer" + TOKEN]:
            headers = {} if value is None else {"Authorization": value}
            r = self.call("POST", "/v1/libraries", {"name": "tok"}, headers=headers)
            self.error(r, 401, field="Authorization", code="unauthorized")
            self.assertEqual(r.headers.get("www-authenticate"), "Bearer")
        # The scheme is case-insensitive and may be followed by several spaces (RFC 9110, 11.4).
        for i, value in enumerate(["bearer " + TOKEN, "BEARER " + TOKEN, "Bearer  " + TOKEN]):
            self.call("POST", "/v1/libraries", {"name": f"tok{i}"}, 201, headers={"Authorization": value})
        r = self.call("POST", "/v1/demos?format=csv", CSV, headers={"Authorization": "Bearer nope"}, content_type="text/csv")
        self.error(r, 401, field="Authorization")
        self.call("GET", "/v1/libraries/tok", status=404)  # nothing was created
        self.call("POST", "/v1/libraries", {"name": "tok"}, 201, headers=AUTH)


class ChunkedUploadLimit(ServerTestCase):
    """A chunked upload has no size up front: the upload limit holds as it streams."""
    MIMICD = MIMICD
    server_args = ("--upload-limit", "4096")

    def test_a_chunked_upload_past_the_limit_is_refused_and_dropped(self):
        with socket.create_connection(("127.0.0.1", self.server.port), timeout=10) as sock:
            sock.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                         b"Transfer-Encoding: chunked\r\n\r\n")
            try:
                for _ in range(8):  # 8 KiB in 1 KiB chunks
                    sock.sendall(b"400\r\n" + b"#" * 1024 + b"\r\n")
                sock.sendall(b"0\r\n\r\n")
            except (BrokenPipeError, ConnectionResetError):
                pass
            reply = read_reply(sock, 5)
        self.assertTrue(reply.startswith(b"HTTP/1.1 413"), reply[:300])
        self.assertIn(b"nothing was stored", reply)
        self.assertEqual(os.listdir(os.path.join(self.server.data_dir, "uploads")), [])
        self.assertEqual(self.server.request("GET", "/v1/demos").json()["demos"], [])
        # Within the limit, chunked: taken.
        body = CSV[:4000]
        with socket.create_connection(("127.0.0.1", self.server.port), timeout=10) as sock:
            sock.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                         b"Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n" + b"%x\r\n" % len(body) + body +
                         b"\r\n0\r\n\r\n")
            reply = read_reply(sock, 5)
        self.assertTrue(reply.startswith(b"HTTP/1.1 202"), reply[:300])

    def test_a_chunked_upload_stops_at_the_space_kept_free(self):
        # A 4 MB data folder keeping 1 MB free: a 6 MB chunked upload is admitted (its size is not
        # known) and refused as the free space reaches the reserve; nothing is stored.
        folder = tempfile.mkdtemp(prefix="mimic-small-disk-")
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", folder], capture_output=True).returncode != 0:
            os.rmdir(folder)
            self.skipTest("cannot mount a tmpfs here (needs root)")
        s = Server(MIMICD, data_dir=folder, args=["--min-free-space", str(1 << 20)])
        try:
            s.start()
            with socket.create_connection(("127.0.0.1", s.port), timeout=10) as sock:
                sock.sendall(b"POST /v1/demos?format=csv HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                             b"Transfer-Encoding: chunked\r\n\r\n")
                try:
                    for _ in range(96):  # 6 MB in 64 KiB chunks
                        sock.sendall(b"10000\r\n" + b"#" * 65536 + b"\r\n")
                    sock.sendall(b"0\r\n\r\n")
                except (BrokenPipeError, ConnectionResetError):
                    pass
                reply = read_reply(sock, 5)
            self.assertTrue(reply.startswith(b"HTTP/1.1 507"), reply[:300])
            self.assertIn(b"kept free; nothing was stored", reply)
            self.assertEqual(os.listdir(os.path.join(folder, "uploads")), [])
        finally:
            s.stop()
            s.close_log()
            subprocess.run(["umount", folder], capture_output=True)
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
