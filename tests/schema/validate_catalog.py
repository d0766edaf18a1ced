#!/usr/bin/python3
"""Checks the published catalog schema with an independent validator (python3-jsonschema).

1. validation/catalog/schema.json is what `biofid schema` generates (no drift);
2. every test case of the catalog validates against it;
3. documents that break the schema's rules are rejected by it too.

Usage: validate_catalog.py BIOFID_EXE SOURCE_DIR
"""
import copy
import glob
import json
import os
import subprocess
import sys

import jsonschema
import yaml


def main():
    biofid, source = sys.argv[1], sys.argv[2]
    committed_path = os.path.join(source, "validation", "catalog", "schema.json")
    with open(committed_path, encoding="utf-8") as f:
        committed = json.load(f)
    generated = json.loads(subprocess.run([biofid, "schema"], check=True, capture_output=True, text=True).stdout)
    if committed != generated:
        print(f"FAIL: {committed_path} is out of date; run: biofid schema --out validation/catalog/schema.json")
        return 1

    jsonschema.Draft202012Validator.check_schema(committed)
    validator = jsonschema.Draft202012Validator(committed)
    gate_path = os.path.join(source, "validation", "catalog", "gate.yaml")
    files = sorted(p for p in glob.glob(os.path.join(source, "validation", "catalog", "**", "*.yaml"), recursive=True)
                   if os.path.abspath(p) != os.path.abspath(gate_path))
    if not files:
        print("FAIL: no catalog files found")
        return 1
    failures = 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.path))
        for e in errors:
            failures += 1
            print(f"FAIL: {path}: {'/'.join(map(str, e.path))}: {e.message}")
    print(f"{len(files)} catalog files checked against the schema")

    # the catalog's gate policy against its own schema (biofid schema --gate)
    gate_schema = json.loads(subprocess.run([biofid, "schema", "--gate"], check=True, capture_output=True, text=True).stdout)
    jsonschema.Draft202012Validator.check_schema(gate_schema)
    gate_validator = jsonschema.Draft202012Validator(gate_schema)
    with open(gate_path, encoding="utf-8") as f:
        policy = yaml.safe_load(f)
    for e in gate_validator.iter_errors(policy):
        failures += 1
        print(f"FAIL: {gate_path}: {'/'.join(map(str, e.path))}: {e.message}")
    for name, spoil in {
        "a known failure without a reason": lambda d: d["known_failures"][0].pop("reason"),
        "an unknown key": lambda d: d.update({"thresholds": 0.5}),
        "a threshold above 1": lambda d: d.update({"threshold": 1.5}),
    }.items():
        doc = copy.deepcopy(policy)
        spoil(doc)
        if gate_validator.is_valid(doc):
            failures += 1
            print(f"FAIL: the gate schema accepts a policy with {name}")

    with open(files[0], encoding="utf-8") as f:
        good = yaml.safe_load(f)
    bad_cases = {
        "unknown top-level key": lambda d: d.update({"colour": "red"}),
        "unknown subject type": lambda d: d["subjects"].update({"type": "dummy"}),
        "missing citation": lambda d: d.pop("citation"),
        "gate threshold above 1": lambda d: d.update({"gate": {"threshold": 1.5, "reason": "a test"}}),
        "own gate threshold without a reason": lambda d: d.update({"gate": {"threshold": 0.5}}),
        "two kinds of setup": lambda d: d["setup"].update({"other_kind": {}}),
        "quantity without a number": lambda d: d["setup"][next(iter(d["setup"]))].update({"speed": "fast"}),
    }
    for name, spoil in bad_cases.items():
        doc = copy.deepcopy(good)
        spoil(doc)
        if validator.is_valid(doc):
            failures += 1
            print(f"FAIL: the schema accepts a document with {name}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
