#!/usr/bin/python3
"""The API document mimicd serves, as tools read it: valid OpenAPI 3.1 by an independent validator
(@seriousme/openapi-schema-validator, pinned in tests/tools/node, installed by
scripts/fetch_test_tools); every operation named (a unique operationId), tagged, with an example
that its own schema accepts and a 401 wherever a token can be asked for; every documented route
served and every undocumented method on it refused; the upload's media types exactly those the
server reads. Usage: test_openapi_document.py MIMICD_BINARY TEST_TOOLS_DIR"""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import jsonschema

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mimicd_harness import ServerTestCase  # noqa: E402

MIMICD, TOOLS = sys.argv[1], sys.argv[2]
VALIDATOR = os.path.join(TOOLS, "node_modules", "@seriousme", "openapi-schema-validator", "bin", "validate-api-cli.js")
METHODS = ("get", "post", "put", "patch", "delete")
OPEN_ROUTES = {"/healthz", "/readyz", "/", "/ui/{file}"}  # answered whatever the token (the web face holds no data)


def operations(spec):
    for path, item in spec["paths"].items():
        for method in METHODS:
            if method in item:
                yield path, method, item[method], item.get("parameters", [])


class OpenApiDocument(ServerTestCase):
    MIMICD = MIMICD

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.spec = cls.contract.spec
        cls.resolver = jsonschema.RefResolver(base_uri="", referrer=cls.spec)

    def resolve(self, node):
        return self.resolver.resolve(node["$ref"])[1] if "$ref" in node else node

    def test_an_independent_validator_accepts_the_served_document(self):
        self.assertTrue(os.path.exists(VALIDATOR), f"no validator at {VALIDATOR}: run scripts/fetch_test_tools")
        with tempfile.NamedTemporaryFile("w", suffix=".json") as f:
            json.dump(self.spec, f)
            f.flush()
            out = subprocess.run(["node", VALIDATOR, f.name], capture_output=True, text=True, timeout=120)
        verdict = json.loads(out.stdout)
        self.assertTrue(verdict["valid"], json.dumps(verdict.get("errors"), indent=1)[:3000])
        # The validator itself refuses what is wrong (a dangling $ref, as the bundler once wrote).
        broken = json.loads(json.dumps(self.spec))
        broken["components"]["schemas"]["trajectory"] = {"$ref": "#/$defs/nowhere"}
        with tempfile.NamedTemporaryFile("w", suffix=".json") as f:
            json.dump(broken, f)
            f.flush()
            out = subprocess.run(["node", VALIDATOR, f.name], capture_output=True, text=True, timeout=120)
        self.assertFalse(json.loads(out.stdout)["valid"])

    def test_every_operation_is_named_tagged_and_guarded(self):
        declared_tags = {t["name"] for t in self.spec["tags"]}
        ids = []
        for path, method, op, _ in operations(self.spec):
            where = f"{method.upper()} {path}"
            self.assertRegex(op.get("operationId", ""), r"^[a-z][A-Za-z]+$", where)
            ids.append(op["operationId"])
            self.assertTrue(op.get("tags"), where)
            self.assertLessEqual(set(op["tags"]), declared_tags, where)
            self.assertTrue(op.get("summary"), where)
            if path not in OPEN_ROUTES:
                self.assertIn("401", op["responses"], f"{where}: a token may be asked for (--token, --token-for-reads)")
        self.assertEqual(len(ids), len(set(ids)), "operationIds must be unique")

    def examples_of(self, op, path_params):
        """(schema, example) pairs: parameters, request bodies and responses."""
        for p in [self.resolve(p) for p in path_params + op.get("parameters", [])]:
            if "example" in p:
                yield p["schema"], p["example"]
        bodies = [op["requestBody"]] if "requestBody" in op else []
        bodies += [self.resolve(r) for r in op["responses"].values()]
        for body in bodies:
            for media in body.get("content", {}).values():
                if "example" in media:
                    yield media.get("schema", {}), media["example"]

    def test_every_operation_has_an_example_its_schema_accepts(self):
        cls = jsonschema.validators.validator_for({"$schema": "https://json-schema.org/draft/2020-12/schema"})
        for path, method, op, path_params in operations(self.spec):
            examples = list(self.examples_of(op, path_params))
            self.assertTrue(examples, f"{method.upper()} {path} has no example")
            for schema, example in examples:
                errors = list(cls(schema, resolver=self.resolver).iter_errors(example))
                self.assertFalse(errors, f"{method.upper()} {path}: example {example!r}: {errors[:1]}")

    def concrete(self, template):
        return re.sub(r"\{[^/]+\}", lambda m: {"{id}": "1", "{n}": "1"}.get(m.group(0), "lab"), template)

    def another_route_serves(self, method, url, template):
        # GET /v1/libraries/import is GET /v1/libraries/{lib} of a library named "import".
        return any(rx.match(url) and method in item for rx, t, item in self.contract.routes if t != template)

    def test_every_documented_route_is_served_and_nothing_else_on_its_paths(self):
        for path, item in self.spec["paths"].items():
            url = self.concrete(path)
            for method in METHODS:
                r = self.server.request(method.upper(), url, {} if method in ("post", "put", "patch") else None)
                if method in item:
                    self.assertNotEqual(r.status, 405, f"{method.upper()} {path} is documented, not routed")
                    if r.status == 404:  # a missing resource, not a missing route
                        self.assertNotIn("no such resource", r.json()["detail"], f"{method.upper()} {path}")
                elif not self.another_route_serves(method, url, path):
                    self.assertEqual(r.status, 405, f"{method.upper()} {path} is served but not documented")

    def test_the_upload_media_types_are_those_the_server_reads(self):
        content = self.spec["paths"]["/v1/demos"]["post"]["requestBody"]["content"]
        for media in content:
            if media == "application/octet-stream":
                continue
            r = self.server.request("POST", "/v1/demos?learn=nolib/x", b"x", content_type=media)
            # Read as a recording: checked for its learn target (no such library), not refused.
            self.assertEqual(r.status, 404, f"{media}: {r.status} {r.body[:200]!r}")
        self.assertIn("application/octet-stream", content)
        self.assertEqual(self.server.request("POST", "/v1/demos?format=csv&learn=nolib/x", b"x",
                                             content_type="application/octet-stream").status, 404)
        self.assertEqual(self.server.request("POST", "/v1/demos", b"x", content_type="application/octet-stream").status, 415)
        for media in ("text/plain", "image/png", "application/xml"):  # undocumented: refused
            self.assertNotIn(media, content)
            self.assertEqual(self.server.request("POST", "/v1/demos", b"x", content_type=media).status, 415, media)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
