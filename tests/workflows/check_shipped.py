#!/usr/bin/python3
"""Every shipped workflow passes `bedload check`, and the run folder of a
short run holds summary.json (with the keys every run reports) and
profiles.h5 with the resolved workflow, versions, seed and threads in /meta/;
particle snapshots, where a workflow writes them, are a .pvd index of VTU
files whose binary arrays hold one value per particle.
Usage: check_shipped.py BEDLOAD WORKFLOW_DIR
"""
import base64
import json
import pathlib
import struct
import subprocess
import sys
import tempfile
from xml.etree import ElementTree

import h5py

# Smaller boxes for the paper-sized scenes, so that settling their beds stays cheap here.
SETTINGS = {"bidisperse_bedload.yaml": ["domain_length=10"], "monodisperse_reference.yaml": ["domain_length=10"],
            "hertz_mindlin_reference.yaml": ["domain_length=10"]}
# Workflows that read finished runs: checked here, run in their own test (check_additional_transport.py).
CHECK_ONLY = {"additional_transport.yaml"}
RUN_KEYS = ["workflow", "version", "seed", "threads", "wall_seconds", "simulated_time", "steps", "n_particles",
            "particle_steps_per_second"]


def snapshot_problems(out):
    """The .pvd index lists VTU files whose arrays decode to one value (or vector) per point."""
    index = out / "snapshots" / "particles.pvd"
    if not index.exists():
        return []
    problems = []
    datasets = ElementTree.parse(index).getroot().findall("./Collection/DataSet")
    if not datasets:
        problems.append("particles.pvd lists no snapshot")
    for dataset in datasets:
        piece = ElementTree.parse(index.parent / dataset.get("file")).getroot().find("./UnstructuredGrid/Piece")
        points = int(piece.get("NumberOfPoints"))
        for array in piece.iter("DataArray"):
            raw = base64.b64decode(array.text)
            size, = struct.unpack("<Q", raw[:8])
            width = {"Float64": 8, "Int64": 8, "Int32": 4, "UInt8": 1}[array.get("type")]
            if size != len(raw) - 8 or size != points * width * int(array.get("NumberOfComponents")):
                problems.append(f"{dataset.get('file')}: array {array.get('Name')} holds {size} bytes for {points} points")
    return problems


def main():
    bedload, workflow_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    failures, passed = [], 0
    for workflow in sorted(workflow_dir.glob("*.yaml")):
        if "format: bedload-campaign/1" in workflow.read_text():
            continue  # a campaign, not a workflow (tested by check_campaign.py)
        check = subprocess.run([bedload, "check", str(workflow)], capture_output=True, text=True)
        if check.returncode != 0:
            failures.append(f"{workflow.name}: check failed: {check.stderr}")
            continue
        if workflow.name in CHECK_ONLY:
            passed += 1
            continue
        with tempfile.TemporaryDirectory() as out:
            out = pathlib.Path(out)
            settings = [argument for setting in SETTINGS.get(workflow.name, []) for argument in ("--set", setting)]
            subprocess.run([bedload, "run", str(workflow), "--out", str(out), "--until", "0.01", "--threads", "2"] +
                           settings, check=True, capture_output=True)
            summary = json.loads((out / "summary.json").read_text())
            missing = [key for key in RUN_KEYS if key not in summary]
            with h5py.File(out / "profiles.h5", "r") as h5:
                meta = {key: h5["meta"][key][()] for key in ("workflow", "version", "seed", "threads", "git_revision")}
            resolved = json.loads(meta["workflow"])
            snapshots = snapshot_problems(out)
            if snapshots:
                failures.append(f"{workflow.name}: " + "; ".join(snapshots))
            elif missing or summary["threads"] != 2 or meta["threads"] != 2 or resolved["name"] != summary["workflow"]:
                failures.append(f"{workflow.name}: outputs incomplete (missing {missing}, meta {meta.keys()})")
            else:
                passed += 1
    for failure in failures:
        print(failure)
    print(f"shipped workflows: {passed} passed, {len(failures)} failed")
    return 1 if failures or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
