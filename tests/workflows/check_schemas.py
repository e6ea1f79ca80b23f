#!/usr/bin/python3
"""The committed schemas equal what `bedload schema` generates, and every
shipped workflow validates against them (JSON Schema draft-07).

Workflows are read with YAML 1.2 floats (PyYAML alone reads `1e-3` as a string).
Usage: check_schemas.py BEDLOAD SCHEMA_DIR WORKFLOW_DIR
"""
import filecmp
import json
import pathlib
import re
import subprocess
import sys
import tempfile

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    pass


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)?$|^[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?$"),
    list("-+0123456789."),
)


def compare_generated(bedload, schema_dir):
    problems = []
    with tempfile.TemporaryDirectory() as fresh:
        subprocess.run([bedload, "schema", "--out", fresh], check=True, capture_output=True)
        fresh = pathlib.Path(fresh)
        generated = sorted(p.relative_to(fresh) for p in fresh.rglob("*.json"))
        committed = sorted(p.relative_to(schema_dir) for p in schema_dir.rglob("*.json"))
        if generated != committed:
            problems.append(f"schema files differ: generated {generated}, committed {committed}")
        for name in generated:
            if (schema_dir / name).exists() and not filecmp.cmp(fresh / name, schema_dir / name, shallow=False):
                problems.append(f"{name} differs from the generated one: run `bedload schema --out schemas`")
    return problems


def validate_workflows(schema_dir, workflow_dir):
    envelope = json.loads((schema_dir / "workflow.schema.json").read_text())
    store = {}
    for path in schema_dir.rglob("*.json"):
        store[path.resolve().as_uri()] = json.loads(path.read_text())
    resolver = jsonschema.RefResolver(base_uri=(schema_dir / "workflow.schema.json").resolve().as_uri(),
                                      referrer=envelope, store=store)
    validator = jsonschema.Draft7Validator(envelope, resolver=resolver)
    problems, count = [], 0
    for workflow in sorted(workflow_dir.glob("*.yaml")):
        if "format: bedload-campaign/1" in workflow.read_text():
            continue  # a campaign, not a workflow (tested by check_campaign.py)
        count += 1
        if not workflow.read_text().startswith("# yaml-language-server: $schema="):
            problems.append(f"{workflow.name}: missing the yaml-language-server schema header")
        document = yaml.load(workflow.read_text(), Loader=Yaml12Loader)
        for error in validator.iter_errors(document):
            problems.append(f"{workflow.name}: {'/'.join(map(str, error.path))}: {error.message}")
    return problems, count


def main():
    bedload, schema_dir, workflow_dir = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    problems = compare_generated(bedload, schema_dir)
    workflow_problems, count = validate_workflows(schema_dir, workflow_dir)
    problems += workflow_problems
    for problem in problems:
        print(problem)
    print(f"schemas: {count} workflows checked; {0 if problems else 1} passed, {1 if problems else 0} failed")
    return 1 if problems or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
