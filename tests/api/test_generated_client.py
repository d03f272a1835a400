#!/usr/bin/python3
"""A client generated from the served OpenAPI document alone calls every route. GeneratedClient
reads /v1/openapi.json and makes one method per operationId, with the operation's path and query
parameters as keyword arguments (unknown or missing required ones refused, as a generated client
would) and its request body; nothing below names a URL. The scenario then runs the whole API
through it (tokens, libraries, uploads, jobs, skills, versions, aliases, trajectories, export and
import, archiving, deletes), every reply held to the document, and checks that no operation was left out.
Usage: test_generated_client.py MIMICD_BINARY EXAMPLE_CSV"""
import json
import os
import sys
import time
import unittest
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mimicd_harness import ServerTestCase  # noqa: E402

MIMICD, EXAMPLE = sys.argv[1:3]
METHODS = ("get", "post", "put", "patch", "delete")
ADMIN = "gen-admin-token"


class GeneratedClient:
    """One method per operationId of an OpenAPI document, calling `server` (mimicd_harness.Server)."""

    def __init__(self, spec, server, token=None):
        self.spec, self.server, self.token = spec, server, token
        self.operations = {}
        for path, item in spec["paths"].items():
            for method in METHODS:
                if method in item:
                    op = item[method]
                    self.operations[op["operationId"]] = (method, path, item, op)
                    setattr(self, op["operationId"], self._method(op["operationId"]))
        self.called = set()

    def _resolve(self, node):
        while "$ref" in node:
            target = self.spec
            for part in node["$ref"].lstrip("#/").split("/"):
                target = target[part]
            node = target
        return node

    def _method(self, operation_id):
        method, path, item, op = self.operations[operation_id]
        params = {p["name"]: p for p in map(self._resolve, item.get("parameters", []) + op.get("parameters", []))}
        media_types = list(op.get("requestBody", {}).get("content", {}))

        def call(body=None, content_type=None, **kw):
            unknown = set(kw) - set(params)
            if unknown:
                raise TypeError(f"{operation_id}: no parameter {sorted(unknown)}")
            missing = [n for n, p in params.items() if p.get("required") and n not in kw]
            if missing:
                raise TypeError(f"{operation_id}: {missing} required")
            if body is not None and not media_types:
                raise TypeError(f"{operation_id} takes no body")
            url = path
            for name, p in params.items():
                if p["in"] == "path":
                    url = url.replace("{" + name + "}", urllib.parse.quote(str(kw[name]), safe=""))
            query = {n: (json.dumps(v) if isinstance(v, bool) else v) for n, v in kw.items() if params[n]["in"] == "query"}
            if query:
                url += "?" + urllib.parse.urlencode(query)
            if body is not None:
                content_type = content_type or ("application/json" if isinstance(body, (dict, list)) else None)
                if content_type not in media_types:
                    raise TypeError(f"{operation_id} takes {media_types}, not {content_type}")
            headers = {"Authorization": f"Bearer {self.token}"} if self.token else {}
            self.called.add(operation_id)
            return self.server.request(method.upper(), url, body, headers=headers, content_type=content_type)

        call.__name__ = operation_id
        call.__doc__ = op.get("summary")
        return call


class GeneratedClientCallsEveryRoute(ServerTestCase):
    MIMICD = MIMICD
    server_args = ("--token", ADMIN)

    def expect(self, reply, *statuses):
        self.assertIsNone(self.contract.check(reply), repr(reply))
        self.assertIn(reply.status, statuses, repr(reply))
        return reply.json() if reply.body and reply.headers.get("content-type", "").endswith("json") else reply

    def wait(self, api, job_id):
        for _ in range(600):
            job = self.expect(api.getJob(id=job_id), 200)
            if job["state"] in ("done", "failed"):
                return job
            time.sleep(0.05)
        self.fail(f"job {job_id} did not end")

    def test_every_operation(self):
        api = GeneratedClient(self.server.request("GET", "/v1/openapi.json").json(), self.server, token=ADMIN)
        with self.assertRaises(TypeError):
            api.getLibrary()  # lib is required
        with self.assertRaises(TypeError):
            api.listLibraries(colour="red")  # no such parameter
        for op in ("getHealth", "getReadiness", "getBuildVersion", "getOpenApi"):
            self.expect(getattr(api, op)(), 200)
        self.assertIn("mimic_http_requests_total", self.expect(api.getMetrics(), 200).body.decode())

        issued = self.expect(api.createToken(body={"name": "generated", "scope": "write"}), 201)
        self.assertIn(issued["id"], [t["id"] for t in self.expect(api.listTokens(), 200)["tokens"]])
        self.expect(api.revokeToken(id=issued["id"]), 204)

        self.expect(api.createLibrary(body={"name": "gen", "description": "generated"}), 201)
        self.assertEqual([l["name"] for l in self.expect(api.listLibraries(prefix="ge"), 200)["libraries"]], ["gen"])
        self.expect(api.getLibrary(lib="gen"), 200)
        with open(EXAMPLE, "rb") as f:
            csv = f.read()
        up = self.expect(api.uploadDemo(body=csv, content_type="text/csv", learn="gen/reach", name="first"), 202)
        demo = up["demo"]["id"]
        extract = self.wait(api, up["job"]["id"])
        self.assertEqual(self.wait(api, extract["next_job"])["state"], "done")
        self.assertIn(demo, [d["id"] for d in self.expect(api.listDemos(limit=10), 200)["demos"]])
        self.expect(api.getDemo(id=demo), 200)
        self.expect(api.getDemoTrack(id=demo, format="json"), 200)
        self.assertEqual(self.expect(api.getDemoFrame(id=demo, n=0), 404)["code"], "no_frames")  # a CSV has none
        self.assertIn(b"<!doctype html>", self.expect(api.getWebPage(), 200).body)
        self.expect(api.getWebFile(file="app.js"), 200)
        self.assertEqual(len(self.expect(api.listJobs(demo=demo), 200)["jobs"]), 2)
        self.expect(api.cancelJob(id=extract["id"]), 409)  # it ran: only a queued job is cancelled

        self.expect(api.listSkills(lib="gen"), 200)
        self.expect(api.updateSkill(lib="gen", skill="reach", body={"description": "a reach"}), 200)
        self.expect(api.getSkill(lib="gen", skill="reach"), 200)
        job = self.expect(api.learnVersion(lib="gen", skill="reach", body={"demo": demo, "params": {"bases": 20}}), 202)
        self.assertEqual(self.wait(api, job["job"]["id"])["result_version"], 2)
        self.assertEqual([v["number"] for v in self.expect(api.listVersions(lib="gen", skill="reach"), 200)["versions"]], [1, 2])
        self.expect(api.getVersion(lib="gen", skill="reach", n=1), 200)
        self.assertEqual(self.expect(api.getAlignedDemos(lib="gen", skill="reach", n=1), 422)["field"], "version")  # one demo
        self.expect(api.updateVersion(lib="gen", skill="reach", n=1, body={"description": "first"}), 200)
        self.assertTrue(self.expect(api.updateVersion(lib="gen", skill="reach", n=2, body={"archived": True}), 200)["archived"])
        self.expect(api.setAlias(lib="gen", skill="reach", alias="stable", body={"version": 1}), 200)
        self.assertEqual(self.expect(api.getAlias(lib="gen", skill="reach", alias="stable"), 200)["version"], 1)
        one = self.expect(api.getTrajectory(lib="gen", skill="reach", start="0.4,-0.3,0.2", goal="0.5,0.2,0.3",
                                            alias="stable", format="json"), 200)
        self.assertEqual(self.expect(api.getRobot(), 200)["name"], "panda")
        batch = self.expect(api.getTrajectories(lib="gen", skill="reach", body={"requests": [
            {"start": [0.4, -0.3, 0.2], "goal": [0.5, 0.2, 0.3]}], "alias": "stable"}), 200)
        self.assertEqual(batch["trajectories"][0]["t"], one["t"])

        exported = self.expect(api.exportLibrary(lib="gen"), 200)
        exported["library"]["name"] = "gen-copy"
        self.expect(api.importLibrary(body=exported), 201)
        self.expect(api.deleteAlias(lib="gen", skill="reach", alias="stable"), 204)
        self.expect(api.deleteDemo(id=demo), 409)  # its versions depend on it
        other = self.expect(api.uploadDemo(body=csv, content_type="text/csv", name="unused"), 202)
        self.wait(api, other["job"]["id"])
        self.expect(api.deleteDemo(id=other["demo"]["id"]), 204)
        self.expect(api.deleteSkill(lib="gen-copy", skill="reach"), 204)
        self.expect(api.deleteLibrary(lib="gen-copy"), 204)

        self.assertEqual(set(api.operations) - api.called, set(), "operations the generated client never called")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
