#!/usr/bin/python3
"""Every shipped workflow passes `bedload check`, and the run folder of a
short run holds summary.json (with the keys every run reports) and
profiles.h5 with the resolved workflow, versions, seed and threads in /meta/.
Usage: check_shipped.py BEDLOAD WORKFLOW_DIR
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import h5py

# Smaller boxes for the paper-sized scenes, so that settling their beds stays cheap here.
SETTINGS = {"bidisperse_bedload.yaml": ["domain_length=10"], "monodisperse_reference.yaml": ["domain_length=10"]}
RUN_KEYS = ["workflow", "version", "seed", "threads", "wall_seconds", "simulated_time", "steps", "n_particles",
            "particle_steps_per_second"]


def main():
    bedload, workflow_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    failures, passed = [], 0
    for workflow in sorted(workflow_dir.glob("*.yaml")):
        check = subprocess.run([bedload, "check", str(workflow)], capture_output=True, text=True)
        if check.returncode != 0:
            failures.append(f"{workflow.name}: check failed: {check.stderr}")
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
            if missing or summary["threads"] != 2 or meta["threads"] != 2 or resolved["name"] != summary["workflow"]:
                failures.append(f"{workflow.name}: outputs incomplete (missing {missing}, meta {meta.keys()})")
            else:
                passed += 1
    for failure in failures:
        print(failure)
    print(f"shipped workflows: {passed} passed, {len(failures)} failed")
    return 1 if failures or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
