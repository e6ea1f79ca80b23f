#!/usr/bin/python3
"""Failure detection: faults injected into one particle of a small dry bed
(tests/workflows/faults/fault_injection.yaml, test plugin `fault_injector`) and
a fluid solve that cannot converge (clear_water.yaml with one iteration) must
stop the run with exit 3 at the step of the fault, naming the step, the time,
the particle and the quantity; the state at the failure goes to
checkpoint_failed.h5 (refused for a restart), and profiles.h5 and summary.json
stay valid and readable. An allocation that fails in a node (out_of_memory)
ends the same way, naming the node, never as a bare std::bad_alloc.

usage: check_failures.py BEDLOAD FAULT_WORKFLOW WORKFLOW_DIR TEST_PLUGIN_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py

FAULT_STEP, FAULT_PARTICLE = 400, 123
FAULTS = {  # fault -> words the message must hold
    "nan_velocity": ["non-finite velocity", "at the start of the step"],
    "escape": ["left the domain vertically"],
    "too_fast": ["of its diameter in one step", "diverging"],
}


def run(bedload, workflow, out, settings, env):
    command = [bedload, "run", str(workflow), "--out", str(out), *settings]
    return subprocess.run(command, capture_output=True, text=True, env=env)


def check_outputs(out, what):
    summary = json.loads((out / "summary.json").read_text())
    if summary["status"] != "failed":
        sys.exit(f"FAIL: {what}: summary status {summary['status']}")
    with h5py.File(out / "profiles.h5", "r") as h5:
        rows = {name: h5["series"][name].shape[0] for name in h5["series"]} if "series" in h5 else {}
    if len(set(rows.values())) > 1:
        sys.exit(f"FAIL: {what}: series columns of unequal length {rows}")
    if not (out / "checkpoint_failed.h5").exists():
        sys.exit(f"FAIL: {what}: no checkpoint_failed.h5")
    with h5py.File(out / "checkpoint_failed.h5", "r") as h5:
        if bytes(h5["checkpoint/status"][()]).decode() != "failed":
            sys.exit(f"FAIL: {what}: the failure checkpoint is not marked failed")
    return summary, max(rows.values(), default=0)


def main():
    bedload, fault_workflow, workflows, plugins = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), sys.argv[4]
    env = dict(os.environ, BEDLOAD_PLUGIN_PATH=plugins)
    root = Path(tempfile.mkdtemp(prefix="bedload_failures_"))
    try:
        for fault, words in FAULTS.items():
            out = root / fault
            result = run(bedload, fault_workflow, out, ["--set", f"fault={fault}", "--set", f"fault_step={FAULT_STEP}",
                                                        "--set", f"fault_particle={FAULT_PARTICLE}"], env)
            message = result.stderr
            expected = [f"step {FAULT_STEP}, t = ", f"DEM step {FAULT_STEP}: particle {FAULT_PARTICLE} at (", *words]
            missing = [w for w in expected if w not in message]
            if result.returncode != 3 or missing:
                sys.exit(f"FAIL: {fault}: exit {result.returncode}, message lacks {missing}:\n{message[-1500:]}")
            summary, rows = check_outputs(out, fault)
            print(f"{fault}: exit 3 at step {summary['steps']}, {rows} series rows kept: "
                  f"{message.strip().splitlines()[-2][len('simulation failed: '):][:170]}")
            restart = run(bedload, fault_workflow, out, ["--restart", out / "checkpoint_failed.h5"], env)
            if restart.returncode != 2 or "holds the state at a failure" not in restart.stderr:
                sys.exit(f"FAIL: {fault}: restart from the failure checkpoint: exit {restart.returncode}\n{restart.stderr}")
        out = root / "out_of_memory"
        result = run(bedload, fault_workflow, out, ["--set", "fault=out_of_memory", "--set", f"fault_step={FAULT_STEP}"], env)
        wanted = [f"step {FAULT_STEP}, t = ", "out of memory in 'injector' (a step)"]
        if result.returncode != 3 or any(w not in result.stderr for w in wanted) or "bad_alloc" in result.stderr:
            sys.exit(f"FAIL: out_of_memory: exit {result.returncode}:\n{result.stderr[-1500:]}")
        check_outputs(out, "out_of_memory")
        print("out_of_memory: exit 3:", result.stderr.strip().splitlines()[-2][len("simulation failed: "):][:170])
        out = root / "fluid"
        result = run(bedload, workflows / "clear_water.yaml", out,
                     ["--set", "fluid.max_iterations=1", "--set", "fluid.tolerance=1e-14"], env)
        if result.returncode != 3 or "did not converge" not in result.stderr or "step 0, t = 0 s" not in result.stderr:
            sys.exit(f"FAIL: fluid: exit {result.returncode}:\n{result.stderr[-1500:]}")
        check_outputs(out, "fluid")
        print("fluid: exit 3:", result.stderr.strip().splitlines()[-2][len("simulation failed: "):])
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print("failure checks passed")


if __name__ == "__main__":
    main()
