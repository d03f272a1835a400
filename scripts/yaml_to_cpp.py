#!/usr/bin/python3
"""Build step: converts schema/openapi.yaml to JSON and writes it as a C++ string constant, so
that mimicd serves exactly the documented contract at /v1/openapi.json.
Usage: yaml_to_cpp.py IN.yaml OUT.cpp"""
import json
import sys

import yaml

with open(sys.argv[1]) as f:
    doc = yaml.safe_load(f)
text = json.dumps(doc, separators=(",", ":"), sort_keys=False)
chunks = [text[i:i + 8000] for i in range(0, len(text), 8000)]  # stay below compilers' literal limits
with open(sys.argv[2], "w") as out:
    out.write('#include "server/openapi_json.hpp"\n#include <string>\n\n')
    out.write("namespace mimic::server {\nstd::string_view openapi_json() {\n  static const std::string text = std::string()")
    for c in chunks:
        out.write(' +\n    R"mimic_openapi(' + c + ')mimic_openapi"')
    out.write(";\n  return text;\n}\n}  // namespace mimic::server\n")
