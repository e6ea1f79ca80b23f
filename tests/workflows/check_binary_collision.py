#!/usr/bin/python3
"""The shipped binary_collision workflow through the command line: for each
partner (sphere, fixed sphere, wall) and e_n in {0.3, 0.5, 0.7, 0.9},
`bedload run workflows/binary_collision.yaml --set restitution=E` must write
measured_restitution within 0.5 % of E in summary.json, with the other
collision keys. A 2 % change of the damping moves e_n by 0.2 % (e = 0.9) to
0.7 % (e = 0.3); the run's own error is below 0.01 %, so the bound is 0.1 % here.

usage: check_binary_collision.py BEDLOAD WORKFLOW"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

KEYS = ["measured_restitution", "contact_duration", "max_overlap", "rebound_angular_velocity"]


def run(bedload, workflow, out, settings):
    """summary.json of `bedload run WORKFLOW --out OUT --set S...`; stops the check if the run fails."""
    arguments = [bedload, "run", workflow, "--out", str(out)]
    for setting in settings:
        arguments += ["--set", setting]
    result = subprocess.run(arguments, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(arguments)} failed ({result.returncode}):\n{result.stderr}")
    return json.loads((out / "summary.json").read_text())


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    failures = []
    with tempfile.TemporaryDirectory() as folder:
        for partner in ["sphere", "fixed_sphere", "wall"]:
            for e in [0.3, 0.5, 0.7, 0.9]:
                summary = run(bedload, workflow, Path(folder) / f"{partner}_{e}",
                              [f"restitution={e}", f"pair.partner={partner}"])
                missing = [key for key in KEYS if key not in summary]
                measured = summary.get("measured_restitution", float("nan"))
                if missing or not abs(measured - e) <= 1e-3 * e:
                    failures.append(f"{partner}, e = {e}: measured {measured}, missing {missing}")
                print(f"{partner:13s} e = {e}: measured {measured:.6f}")
    if failures:
        raise SystemExit("\n".join(failures))


if __name__ == "__main__":
    main()
