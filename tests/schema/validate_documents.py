#!/usr/bin/python3
"""Validates the documents the codecs write against the JSON Schemas in schema/, with an
independent validator (python3-jsonschema). Also checks that the schemas reject what the
readers reject: a wrong kind, a newer version, unknown keys, short vectors."""
import copy
import json
import pathlib
import sys

import jsonschema

schema_dir = pathlib.Path(sys.argv[1])
doc_dir = pathlib.Path(sys.argv[2])

store = {}
for path in schema_dir.glob("*.schema.json"):
    schema = json.loads(path.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    store[schema["$id"]] = schema


def validator(name):
    schema = store[f"https://mimic.invalid/schema/{name}.schema.json"]
    resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
    return jsonschema.Draft202012Validator(schema, resolver=resolver)


cases = {
    "params.json": "learn_params",
    "skill-replay.json": "skill",
    "skill-dmp.json": "skill",
    "trajectory.json": "trajectory",
    "hand_track.json": "hand_track",
    "demonstration.json": "demonstration",
    "hands.json": "hands",
}
failures = 0
for doc_name, schema_name in cases.items():
    doc = json.loads((doc_dir / doc_name).read_text())
    errors = list(validator(schema_name).iter_errors(doc))
    for e in errors:
        print(f"FAIL {doc_name}: {e.json_path}: {e.message}")
    failures += len(errors)
    if schema_name == "learn_params":
        bad = [dict(doc, bases=1), dict(doc, formulation="pastor"), dict(doc, bogus=1)]
    else:
        bad = [dict(doc, kind="other"), dict(doc, schema_version=doc["schema_version"] + 1), dict(doc, extra=1)]
    if schema_name == "skill":
        short = copy.deepcopy(doc)
        short["position"]["goal"] = [1, 2]
        bad.append(short)
    if schema_name == "hand_track":
        missing = copy.deepcopy(doc)
        first_valid = next(s for s in missing["samples"] if s["valid"])
        del first_valid["wrist"]
        bad.append(missing)
        short_hand = copy.deepcopy(doc)
        with_landmarks = next(s for s in short_hand["samples"] if "landmarks" in s)
        with_landmarks["landmarks"] = with_landmarks["landmarks"][:20]
        bad.append(short_hand)
        no_agreement = copy.deepcopy(doc)
        del next(s for s in no_agreement["samples"] if "landmarks" in s)["landmarks_agreed"]
        bad.append(no_agreement)
        auto_without_levels = copy.deepcopy(doc)
        del auto_without_levels["grasp_close_below"]
        bad.append(auto_without_levels)
        bad_reason = copy.deepcopy(doc)
        next(s for s in bad_reason["samples"] if not s["valid"])["gap"] = "lost"
        bad.append(bad_reason)
    for i, b in enumerate(bad):
        if validator(schema_name).is_valid(b):
            print(f"FAIL {doc_name}: mutation {i} was accepted by the schema")
            failures += 1

if failures:
    print(f"{failures} schema check(s) failed")
    sys.exit(1)
print(f"all {len(cases)} documents match their schemas; every mutation was rejected")
