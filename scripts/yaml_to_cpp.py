#!/usr/bin/python3
"""Build step: bundles schema/openapi.yaml with the JSON Schemas it refers to (schema/*.schema.json
become components/schemas/<name>, their $defs components/schemas/<name>.<def>) and writes the
result as a C++ string constant, so that mimicd serves exactly the documented contract at
/v1/openapi.json. Usage: yaml_to_cpp.py IN.yaml OUT.cpp  (or OUT.json to write plain JSON)"""
import json
import pathlib
import re
import sys

import yaml

source = pathlib.Path(sys.argv[1])
doc = yaml.safe_load(source.read_text())
schemas = doc.setdefault("components", {}).setdefault("schemas", {})
ref_re = re.compile(r"^([a-z_]+)\.schema\.json(?:#/\$defs/(\w+))?$")


local_ref_re = re.compile(r"^#/\$defs/(\w+)$")


def rewrite(node, owner=None):
    """Rewrites $refs for the bundle: cross-file ones (x.schema.json#/$defs/d) and, inside the
    schema file `owner`, local ones (#/$defs/d), which would dangle once its $defs move."""
    if isinstance(node, dict):
        out = {}
        for k, v in node.items():
            if k == "$ref" and isinstance(v, str):
                m = ref_re.match(v)
                local = local_ref_re.match(v)
                if m:
                    v = "#/components/schemas/" + m.group(1) + ("." + m.group(2) if m.group(2) else "")
                elif local and owner:
                    v = f"#/components/schemas/{owner}.{local.group(1)}"
                elif v.startswith("#/$defs/"):
                    sys.exit(f"yaml_to_cpp: {v} outside a schema file")
            if k in ("$schema", "$id"):
                continue
            out[k] = rewrite(v, owner)
        return out
    if isinstance(node, list):
        return [rewrite(v, owner) for v in node]
    return node


for path in sorted(source.parent.glob("*.schema.json")):
    name = path.name[: -len(".schema.json")]
    schema = json.loads(path.read_text())
    for d, body in schema.pop("$defs", {}).items():
        schemas[f"{name}.{d}"] = rewrite(body, name)
    schemas[name] = rewrite(schema, name)
doc = rewrite(doc)
text = json.dumps(doc, separators=(",", ":"))
out_path = pathlib.Path(sys.argv[2])
if out_path.suffix == ".json":
    out_path.write_text(text + "\n")
    sys.exit(0)
chunks = [text[i:i + 8000] for i in range(0, len(text), 8000)]  # stay below compilers' literal limits
with open(out_path, "w") as out:
    out.write('#include "server/routes/openapi_json.hpp"\n#include <string>\n\n')
    out.write("namespace mimic::server {\nstd::string_view openapi_json() {\n  static const std::string text = std::string()")
    for c in chunks:
        out.write(' +\n    R"mimic_openapi(' + c + ')mimic_openapi"')
    out.write(";\n  return text;\n}\n}  // namespace mimic::server\n")
