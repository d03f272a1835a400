#!/usr/bin/python3
"""Every mimic command that talks to mimicd, as a user runs it, against real servers on 127.0.0.1
(started and stopped here by process id): uploads of every recording kind sent as what their
bytes are (CSV, JSON, zip, tar.gz, a folder, a .bag), the library of --learn created, progress
lines; demos, jobs, libraries, skills, versions (learned on the server), aliases, trajectories
(one and a batch), export and import; --json on each; the exit statuses that tell a refusal (4)
from no server (5), bad input (1) and bad usage (2); https through a TLS proxy with a path prefix,
an IPv6 server, and the bash completion.
Usage: client_test.py MIMIC MIMICD EXAMPLE_CSV MAKE_TEST_RECORDING HANDS_DIR"""
import http.client
import http.server
import json
import os
import shutil
import socket
import ssl
import subprocess
import sys
import tarfile
import tempfile
import threading
import unittest
import zipfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server  # noqa: E402

MIMIC, MIMICD, EXAMPLE, MAKE_RECORDING, HANDS = sys.argv[1:6]
WRITE_BAG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "recording", "write_bag.py")
START, GOAL = "0.37,-0.34,0.22", "0.51,0.11,0.31"


def run(*args, server=None):
    cmd = [MIMIC, *args] + (["--server", server] if server else [])
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300)


class PrefixProxy(http.server.BaseHTTPRequestHandler):
    """https://127.0.0.1:PORT/mimic/... -> http://127.0.0.1:UPSTREAM/... (a lab's reverse proxy)."""
    upstream = None

    def forward(self):
        if not self.path.startswith("/mimic/"):
            self.send_error(404)
            return
        body = self.rfile.read(int(self.headers.get("Content-Length", 0) or 0))
        conn = http.client.HTTPConnection("127.0.0.1", self.upstream, timeout=30)
        headers = {k: v for k, v in self.headers.items() if k.lower() in ("content-type", "authorization", "accept")}
        conn.request(self.command, self.path[len("/mimic"):], body=body or None, headers=headers)
        r = conn.getresponse()
        data = r.read()
        self.send_response(r.status)
        for k, v in r.getheaders():
            if k.lower() in ("content-type", "location", "etag"):
                self.send_header(k, v)
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    do_GET = do_POST = do_PUT = do_PATCH = do_DELETE = forward

    def log_message(self, *args):
        pass


class Client(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="mimic-client-test-")
        cls.a = Server(MIMICD).start()
        cls.b = Server(MIMICD).start()
        cls.url = f"http://127.0.0.1:{cls.a.port}"
        cls.first = run("upload", EXAMPLE, "--learn", "newlib/pick", "--wait", server=cls.url)

    @classmethod
    def tearDownClass(cls):
        for s in (cls.a, cls.b):
            s.stop()
            shutil.rmtree(s.data_dir, ignore_errors=True)
        shutil.rmtree(cls.work, ignore_errors=True)

    def ok(self, *args, server=None):
        r = run(*args, server=self.url if server is None else server)
        self.assertEqual(r.returncode, 0, f"mimic {' '.join(args)}: {r.stderr}")
        return r

    def js(self, *args, server=None):
        return json.loads(self.ok("--json", *args, server=server).stdout)

    def refused(self, status, want, *args, server=None):
        r = run(*args, server=self.url if server is None else server)
        self.assertEqual(r.returncode, status, f"mimic {' '.join(args)}: {r.stdout} {r.stderr}")
        # One line says what went wrong (progress lines may precede it when stderr is no terminal).
        lines = [l for l in r.stderr.strip().splitlines() if l.startswith("mimic: ")]
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(r.stderr.strip().endswith(lines[0]), r.stderr)
        self.assertIn(want, lines[0])
        return lines[0]

    def learned(self):
        """A skill (newlib/pick, v1) learned by the first upload, which also made its library."""
        self.assertEqual(self.first.returncode, 0, self.first.stderr)

    def test_the_first_upload_makes_the_library_and_shows_progress(self):
        r = self.first
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("created library newlib", r.stdout)
        self.assertIn("learned newlib/pick v1", r.stdout)
        # Not a terminal: progress as plain lines, the upload's bytes and the job's frames.
        self.assertIn(f"upload: {os.path.getsize(EXAMPLE)}/{os.path.getsize(EXAMPLE)} bytes", r.stderr)
        self.assertIn("121/121 frames done", r.stderr)

    # --- uploads ----------------------------------------------------------------------------------

    def test_upload_every_recording_kind_as_its_bytes_say(self):
        self.learned()
        folder = os.path.join(self.work, "rec")
        subprocess.run([MAKE_RECORDING, HANDS, folder, "--frames", "6"], check=True, capture_output=True)
        zipped, tgz = os.path.join(self.work, "rec.bin"), os.path.join(self.work, "rec.data")  # names say nothing
        with zipfile.ZipFile(zipped, "w") as z:
            for root, _, files in os.walk(folder):
                for f in files:
                    z.write(os.path.join(root, f), os.path.relpath(os.path.join(root, f), folder))
        with tarfile.open(tgz, "w:gz") as t:
            t.add(folder, arcname=".")
        raw, bag = os.path.join(self.work, "raw"), os.path.join(self.work, "rec.bag")
        subprocess.run([MAKE_RECORDING, HANDS, raw, "--raw", "--depth-half", "--frames", "4"], check=True, capture_output=True)
        subprocess.run(["/usr/bin/python3", WRITE_BAG, raw, bag], check=True, capture_output=True)
        track = os.path.join(self.work, "demo.json")
        self.ok("demos", "track", "1", "-o", track)
        for path, fmt in ((folder, "archive"), (zipped, "archive"), (tgz, "archive"), (bag, "bag"), (track, "json")):
            out = self.js("upload", path, "--name", os.path.basename(path))
            demo = self.js("demos", "show", str(out["upload"]["demo"]["id"]))
            self.assertEqual(demo["format"], fmt, path)
        # A folder extracts end to end (packed as a tar on the way).
        out = self.js("upload", folder, "--again", "--wait")
        self.assertEqual(out["demo"]["status"], "done")
        self.assertEqual(out["demo"]["report"]["frames_total"], 6)
        # --format overrides what the bytes say; the server then holds the bytes to it.
        self.refused(4, "HTTP 415 unsupported_format", "upload", EXAMPLE, "--format", "archive")
        junk = os.path.join(self.work, "junk")
        with open(junk, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n\x00\x00")
        self.refused(1, "say what it is with --format", "upload", junk)
        self.refused(1, "--format: must be csv, json, archive or bag", "upload", EXAMPLE, "--format", "pdf")
        self.refused(1, "--param: must be KEY=VALUE", "upload", EXAMPLE, "--learn", "nolib/x", "--param", "bases")
        self.assertNotIn("nolib", [l["name"] for l in self.js("libraries")["libraries"]])  # nothing made
        self.refused(4, "(field bases)", "upload", EXAMPLE, "--learn", "newlib/x", "--param", "bases=1")

    def test_reupload_is_reused_unless_again(self):
        self.learned()
        again = self.js("upload", EXAMPLE, "--learn", "newlib/pick")
        self.assertTrue(again["upload"]["reused"])
        self.assertFalse(again["created_library"])
        fresh = self.js("upload", EXAMPLE, "--learn", "newlib/pick", "--again")
        self.assertFalse(fresh["upload"]["reused"])
        self.assertNotEqual(fresh["upload"]["demo"]["id"], again["upload"]["demo"]["id"])

    # --- demos and jobs ---------------------------------------------------------------------------

    def test_demos_and_jobs(self):
        self.learned()
        listed = self.ok("demos").stdout.splitlines()
        self.assertRegex(listed[1], r"^1 +done +csv +121")
        self.assertEqual(self.js("demos")["demos"][0]["id"], 1)
        self.assertIn("demo 1: done, csv, 121/121 frames", self.ok("demos", "show", "1").stdout)
        self.ok("demos", "track", "1", "-o", os.path.join(self.work, "t.csv"))
        with open(os.path.join(self.work, "t.csv")) as f:
            self.assertTrue(f.readline().startswith("t,x,y,z"))
        self.refused(4, "HTTP 400", "demos", "track", "1", "--format", "svg")  # Fig. 4 is for hand tracks
        self.refused(4, "HTTP 409 conflict", "demos", "delete", "1")  # a version depends on it
        self.refused(4, "HTTP 404", "demos", "show", "999")
        jobs = self.js("jobs", "--kind", "learn")["jobs"]
        self.assertTrue(jobs and all(j["kind"] == "learn" for j in jobs))
        self.assertRegex(self.ok("jobs", "show", str(jobs[0]["id"])).stdout, r"^job \d+: learn done, demo 1, version 1")
        self.assertEqual(self.js("jobs", "show", "1")["kind"], "extract")
        self.refused(4, "HTTP 409 conflict: job 1 is done: it has ended", "jobs", "cancel", "1")
        spare = self.js("upload", EXAMPLE, "--name", "spare", "--again", "--wait")["upload"]["demo"]["id"]
        self.assertEqual(self.js("demos", "delete", str(spare)), {"deleted": {"demo": spare}})
        self.refused(4, "HTTP 404", "demos", "show", str(spare))

    # --- the library ------------------------------------------------------------------------------

    def test_libraries_skills_versions_aliases(self):
        self.learned()
        self.assertIn("created library lab", self.ok("libraries", "create", "lab", "--description", "a lab").stdout)
        self.refused(4, "HTTP 409", "libraries", "create", "lab")
        names = [l["name"] for l in self.js("libraries")["libraries"]]
        self.assertIn("lab", names)
        self.assertEqual(self.js("libraries", "show", "lab")["description"], "a lab")
        self.ok("libraries", "delete", "lab")
        self.refused(4, "HTTP 404", "libraries", "show", "lab")

        self.assertRegex(self.ok("skills").stdout, r"pick +latest v\d+")
        self.ok("skills", "set", "newlib/pick", "--description", "pick it", "--tag", "robot=panda", "--tag", "cell=3")
        s = self.js("skills", "show", "newlib/pick")
        self.assertEqual((s["description"], s["tags"]), ("pick it", {"robot": "panda", "cell": "3"}))
        self.refused(1, "give --description, --tag", "skills", "set", "newlib/pick")

        learned = self.js("versions", "learn", "newlib/pick", "--demo", "1", "--param", "bases=40", "--param", "formulation=original", "--wait")
        n = learned["learned"]["version"]
        v = self.js("versions", "show", f"newlib/pick:{n}", "--skill-document")
        self.assertEqual((v["params"]["bases"], v["params"]["formulation"]), (40, "original"))
        self.assertEqual(v["skill_document"]["kind"], "skill")
        self.assertIn("exists already", self.ok("versions", "learn", "newlib/pick", "--demo", "1", "--param", "bases=40",
                                                "--param", "formulation=original").stdout)
        self.assertIn(n, [x["number"] for x in self.js("versions", "newlib/pick")["versions"]])
        self.refused(1, "must be a positive integer", "versions", "show", "newlib/pick:x")
        self.ok("versions", "set", f"newlib/pick:{n}", "--description", "bin test passed", "--tag", "cell=3")
        v = self.js("versions", "show", f"newlib/pick:{n}")
        self.assertEqual((v["description"], v["tags"]), ("bin test passed", {"cell": "3"}))
        for command in (["trajectory", "newlib/pick:0", "--start", START, "--goal", GOAL], ["trajectories", "newlib/pick:0", EXAMPLE]):
            self.refused(1, "must be a positive integer", *command)
        # A listing's own options mean nothing to its subcommands: refused, not ignored.
        self.assertEqual(run("jobs", "show", "1", "--kind", "learn", "--server", self.url).returncode, 2)
        self.assertEqual(run("versions", "show", "newlib/pick:1", "other/skill", "--server", self.url).returncode, 2)

        self.assertIn("newlib/pick@stable -> v1", self.ok("alias", "newlib/pick", "stable", "1").stdout)
        self.assertEqual(self.js("alias", "newlib/pick", "stable")["version"], 1)
        # A default alias: trajectories without :N or @alias follow it, whatever is learned next.
        self.refused(4, "HTTP 422 unknown_alias", "skills", "set", "newlib/pick", "--default-alias", "nope")
        self.ok("skills", "set", "newlib/pick", "--default-alias", "stable")
        self.assertIn("unpinned requests follow @stable", self.ok("skills", "show", "newlib/pick").stdout)
        unpinned = json.loads(self.ok("trajectory", "newlib/pick", "--start", START, "--goal", GOAL).stdout)
        pinned = json.loads(self.ok("trajectory", "newlib/pick:1", "--start", START, "--goal", GOAL).stdout)
        self.assertEqual(unpinned["position"], pinned["position"])
        self.refused(4, "HTTP 409", "alias", "newlib/pick", "stable", "--delete")
        self.assertIsNone(self.js("skills", "set", "newlib/pick", "--no-default-alias")["default_alias"])
        self.ok("alias", "newlib/pick", "stable", "--delete")
        self.refused(4, "HTTP 404", "alias", "newlib/pick", "stable")

    def test_archive_a_version_and_delete_a_skill(self):
        self.learned()
        self.ok("upload", EXAMPLE, "--learn", "arch/pick", "--name", "arch1", "--wait")
        learned = self.js("versions", "learn", "arch/pick", "--demo", self.js("demos")["demos"][-1]["id"].__str__(),
                          "--param", "bases=25", "--wait")["learned"]["version"]
        self.assertTrue(self.js("versions", "set", f"arch/pick:{learned}", "--archive")["archived"])
        self.assertIn("archived", self.ok("versions", "arch/pick").stdout)
        self.refused(4, "HTTP 409", "alias", "arch/pick", "stable", str(learned))
        self.assertFalse(self.js("versions", "set", f"arch/pick:{learned}", "--unarchive")["archived"])
        self.assertEqual(run("versions", "set", "arch/pick:1", "--archive", "--unarchive", "--server", self.url).returncode, 2)
        self.assertIn("deleted skill arch/pick", self.ok("skills", "delete", "arch/pick").stdout)
        self.refused(4, "HTTP 404", "skills", "show", "arch/pick")

    def test_trajectories_one_and_a_batch(self):
        self.learned()
        one = json.loads(self.ok("trajectory", "newlib/pick:1", "--start", START, "--goal", GOAL).stdout)
        requests = os.path.join(self.work, "requests.json")
        with open(requests, "w") as f:
            json.dump([{"start": [0.37, -0.34, 0.22], "goal": [0.51, 0.11, 0.31]},
                       {"start": [0.5, -0.25, 0.21], "goal": [0.5, 0.19, 0.3]}], f)
        self.ok("alias", "newlib/pick", "first", "1")
        for ref in ("newlib/pick:1", "newlib/pick@first"):
            batch = json.loads(self.ok("trajectories", ref, requests).stdout)
            self.assertEqual(batch["version"], 1)
            self.assertEqual(len(batch["trajectories"]), 2)
            self.assertEqual(batch["trajectories"][0]["position"], one["position"])
        self.ok("trajectory", "newlib/pick:1", "--start", START, "--goal", GOAL, "-o", os.path.join(self.work, "fig5.svg"))
        with open(os.path.join(self.work, "fig5.svg")) as f:
            self.assertIn("<svg", f.read(200))
        self.refused(4, "(field start)", "trajectory", "newlib/pick", "--start", "0,0", "--goal", GOAL)
        # mimic execute fetches with the same rollout options: a 1.5 s trajectory ends at tau (the
        # raw DMP: limits none); within the Panda's limits, the server slows it and says so.
        report = os.path.join(self.work, "run.json")
        self.ok("execute", "newlib/pick:1", "--start", START, "--goal", GOAL, "--tau", "1.5", "--stop-at-tau",
                "--limits", "none", "--scene", "none", "--report", report, "--no-reflexes")
        with open(report) as f:
            self.assertAlmostEqual(json.load(f)["duration_s"], 1.5, places=6)
        self.ok("execute", "newlib/pick:1", "--start", START, "--goal", GOAL, "--tau", "1.5", "--stop-at-tau",
                "--scene", "none", "--report", report)
        with open(report) as f:
            run = json.load(f)
        self.assertGreater(run["time_scaling"]["factor"], 1)
        self.assertGreater(run["duration_s"], 1.5 * run["time_scaling"]["factor"] - 1e-6)
        self.assertTrue(run["feasibility"]["within_limits"])
        self.assertIsNone(run["reflex"])
        self.refused(1, "are for a skill", "execute", "--trajectory", os.path.join(self.work, "fig5.svg"), "--tau", "2",
                     server="")

    def test_export_import_and_version(self):
        self.learned()
        export = os.path.join(self.work, "newlib.json")
        self.ok("export", "newlib", "-o", export)
        b = f"http://127.0.0.1:{self.b.port}"
        self.assertEqual(self.js("import", export, server=b)["name"], "newlib")
        self.refused(4, "HTTP 409", "import", export, server=b)
        t = [self.ok("trajectory", "newlib/pick:1", "--start", START, "--goal", GOAL, server=s).stdout for s in (self.url, b)]
        self.assertEqual(t[0], t[1])
        version = self.js("version")
        self.assertEqual(version["client"]["version"], version["server"]["version"])
        printed = subprocess.run([MIMIC, "--version"], capture_output=True, text=True).stdout.split()
        self.assertEqual(printed, ["mimic", version["client"]["version"]])

    # --- exit statuses, transports, completion ----------------------------------------------------

    def test_exit_statuses(self):
        self.refused(5, "cannot reach mimicd at http://127.0.0.1:1", "demos", server="http://127.0.0.1:1")
        self.refused(5, "cannot reach mimicd", "version", server="http://127.0.0.1:1")
        self.refused(4, "HTTP 404 not_found: skill 'newlib/nope' does not exist", "trajectory", "newlib/nope",
                     "--start", START, "--goal", GOAL)
        self.refused(1, "--server must be an http:// or https:// URL", "demos", server="localhost:8080")
        self.refused(1, "is not a usable URL", "demos", server="http://[::1")
        self.refused(1, "expected LIB/SKILL", "versions", "newlib")
        self.assertEqual(run("demos", "show").returncode, 2)  # the id is missing: usage
        self.assertEqual(run("no-such-command").returncode, 2)

    def test_status_metrics_and_the_api_document(self):
        self.assertRegex(self.ok("status").stdout, r"^mimicd \S+ at http://127\.0\.0\.1:\d+: live, ready\n$")
        st = self.js("status")
        self.assertEqual((st["live"], st["ready"], st["version"]["name"]), (True, True, "mimicd"))
        self.assertIn("mimic_http_requests_total", self.ok("metrics").stdout)
        out = os.path.join(self.work, "openapi.json")
        self.ok("openapi", "-o", out)
        with open(out) as f:
            self.assertEqual(json.load(f)["openapi"], "3.1.0")
        self.refused(5, "cannot reach mimicd", "status", server="http://127.0.0.1:1")

    def test_tokens(self):
        s = Server(MIMICD, args=["--token", "adm1n"]).start()
        url = f"http://127.0.0.1:{s.port}"
        try:
            self.refused(4, "HTTP 401", "tokens", server=url)
            made = self.ok("tokens", "create", "robot-3", "--scope", "write", "--token", "adm1n", server=url)
            token = made.stdout.strip()
            self.assertRegex(token, r"^mimic_[0-9a-f]{12}_[0-9a-f]{64}$")
            self.assertIn("not shown again", made.stderr)
            listed = self.js("tokens", "--token", "adm1n", server=url)["tokens"]
            self.assertEqual([(t["name"], t["scope"], t["revoked_at"]) for t in listed], [("robot-3", "write", None)])
            table = self.ok("tokens", "--token", "adm1n", server=url).stdout
            self.assertIn("robot-3", table)
            self.assertNotIn(token.rsplit("_", 1)[1], table)
            # The new token writes (MIMIC_TOKEN works as --token does), but cannot manage tokens.
            env = dict(os.environ, MIMIC_TOKEN=token)
            r = subprocess.run([MIMIC, "libraries", "create", "tok", "--server", url], capture_output=True, text=True, env=env, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.refused(4, "insufficient_scope", "tokens", "--token", token, server=url)
            self.assertIn("revoked token", self.ok("tokens", "revoke", listed[0]["id"], "--token", "adm1n", server=url).stdout)
            self.refused(4, "HTTP 401", "libraries", "create", "tok2", "--token", token, server=url)
            self.assertEqual(run("tokens", "create", "x", "--scope", "root", "--token", "adm1n", server=url).returncode, 2)
        finally:
            s.stop()
            shutil.rmtree(s.data_dir, ignore_errors=True)

    def test_https_with_a_path_prefix(self):
        self.learned()
        key, cert = os.path.join(self.work, "key.pem"), os.path.join(self.work, "cert.pem")
        subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", cert,
                        "-days", "1", "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1"],
                       check=True, capture_output=True)
        handler = type("Proxy", (PrefixProxy,), {"upstream": self.a.port})
        proxy = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        tls = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
        tls.load_cert_chain(cert, key)
        proxy.socket = tls.wrap_socket(proxy.socket, server_side=True)
        thread = threading.Thread(target=proxy.serve_forever, daemon=True)
        thread.start()
        try:
            url = f"https://127.0.0.1:{proxy.server_address[1]}/mimic/"
            names = [l["name"] for l in self.js("libraries", "--cacert", cert, server=url)["libraries"]]
            self.assertIn("newlib", names)
            out = self.js("upload", EXAMPLE, "--name", "over-tls", "--again", "--cacert", cert, server=url)
            self.assertEqual(out["upload"]["demo"]["name"], "over-tls")
            # An untrusted certificate: no answer to speak of (5), not a refusal.
            self.refused(5, "cannot reach mimicd", "libraries", server=url)
        finally:
            proxy.shutdown()
            proxy.server_close()
            thread.join(timeout=10)

    def test_ipv6(self):
        try:
            with socket.socket(socket.AF_INET6) as s:
                s.bind(("::1", 0))
        except OSError:
            self.skipTest("this machine has no IPv6 loopback")
        s6 = Server(MIMICD, args=["--address", "::1"]).start()
        try:
            self.assertIn("created library six", self.ok("libraries", "create", "six", server=f"http://[::1]:{s6.port}").stdout)
            self.assertIn(f"listening on http://[::1]:{s6.port}", s6.output())
        finally:
            s6.stop()
            shutil.rmtree(s6.data_dir, ignore_errors=True)

    def test_bash_completion(self):
        script = os.path.join(self.work, "mimic.bash")
        with open(script, "w") as f:
            f.write(self.ok("completion", "bash", server="").stdout)

        def complete(*words):
            line = " ".join(f"'{w}'" for w in words)
            r = subprocess.run(["bash", "-c", f"source {script}; COMP_WORDS=(mimic {line}); COMP_CWORD={len(words)}; _mimic;"
                                " printf '%s\\n' \"${COMPREPLY[@]}\""], capture_output=True, text=True, check=True)
            return r.stdout.split()

        self.assertEqual(complete("dem"), ["demos"])
        self.assertEqual(sorted(complete("demos", "")), ["delete", "show", "track"])
        self.assertEqual(complete("demos", "show", "--ser"), ["--server"])
        self.assertIn("--json", complete("versions", "learn", "--"))
        self.assertIn("--param", complete("versions", "learn", "--"))
        self.assertEqual(complete("upload", "--le"), ["--learn"])
        self.assertEqual(run("completion", "zsh").returncode, 2)  # a usage error


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
