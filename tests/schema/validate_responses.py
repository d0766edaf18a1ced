#!/usr/bin/python3
"""Checks the published response set schema with an independent validator (python3-jsonschema).

1. validation/responses/schema.json is what `biofid schema --responses` generates (no drift);
2. the example response set (examples/responses/responses.yaml) validates against it;
3. documents that break its rules (an unknown key, a sign of 2, a format biofid does not read,
   no model) are rejected by it too.

Usage: validate_responses.py BIOFID_EXE SOURCE_DIR
"""
import copy
import json
import os
import subprocess
import sys

import jsonschema
import yaml


def main():
    biofid, source = sys.argv[1], sys.argv[2]
    committed_path = os.path.join(source, "validation", "responses", "schema.json")
    with open(committed_path, encoding="utf-8") as f:
        committed = json.load(f)
    generated = json.loads(
        subprocess.run([biofid, "schema", "--responses"], check=True, capture_output=True,
                       text=True).stdout)
    if committed != generated:
        print(f"FAIL: {committed_path} is out of date; run: "
              "biofid schema --responses --out validation/responses/schema.json")
        return 1
    validator = jsonschema.Draft202012Validator(committed) if hasattr(
        jsonschema, "Draft202012Validator") else jsonschema.Draft7Validator(committed)
    with open(os.path.join(source, "examples", "responses", "responses.yaml"),
              encoding="utf-8") as f:
        example = yaml.safe_load(f)
    errors = list(validator.iter_errors(example))
    if errors:
        print("FAIL: the example response set does not validate:", errors[0].message)
        return 1
    test_id = next(iter(example["tests"]))
    broken = []
    doc = copy.deepcopy(example); doc["formta"] = "csv"; broken.append(("unknown key", doc))
    doc = copy.deepcopy(example)
    next(iter(doc["tests"][test_id]["channels"].values()))["sign"] = 2
    broken.append(("sign 2", doc))
    doc = copy.deepcopy(example); doc["format"] = "hdf5"; broken.append(("unknown format", doc))
    doc = copy.deepcopy(example); del doc["model"]; broken.append(("no model", doc))
    for what, doc in broken:
        if validator.is_valid(doc):
            print(f"FAIL: the schema accepts a document with {what}")
            return 1
    print(f"OK: schema current, the example validates, {len(broken)} broken documents rejected")
    return 0


if __name__ == "__main__":
    sys.exit(main())
