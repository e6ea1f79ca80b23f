#!/usr/bin/python3
"""A run whose disk fills (workflows/quickstart.yaml shortened with --set, its
run folder on a 2.5 MB tmpfs that its snapshots and checkpoints fill by
t = 0.04 s of 0.15 s):

- it stops with exit 3 and a message that says the disk is full, names the
  last good checkpoint and says to free space and --resume; summary.json says
  failed with that message; checkpoint.h5 and profiles.h5 open and read; no
  checkpoint.h5.tmp is left to hold the space;
- once the filesystem is grown (mount -o remount), --resume continues from the
  checkpoint and the result is bit-identical to a run that never stopped
  (compare_runs.py).

Needs root (mount -t tmpfs); elsewhere it is skipped (exit 77, ctest's SKIP).

usage: check_disk_full.py BEDLOAD WORKFLOW_DIR"""
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py

HERE = Path(__file__).resolve().parent
SKIPPED = 77


def run(bedload, workflow, out, beds, *extra, expect=0):
    command = [bedload, "run", str(workflow), "--set", "spinup_time=0.05", "--set", "average_time=0.1",
               "--set", "snapshot_interval=0.01", "--set", "sample_steps=50", "--set", "domain_length=9",
               "--set", f"bed.cache_folder={beds}", "--threads", "1", "--checkpoint-every", "0.02", "--out", str(out),
               *extra]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != expect:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}, expected {expect}:\n{result.stderr[-2000:]}")
    return result.stdout + result.stderr


def mount(*arguments):
    return subprocess.run(["mount", *map(str, arguments)], capture_output=True, text=True)


def readable(run_dir):
    with h5py.File(run_dir / "checkpoint.h5", "r") as checkpoint:
        time = float(checkpoint["checkpoint/time"][0])
    with h5py.File(run_dir / "profiles.h5", "r") as profiles:
        names = []
        profiles.visit(names.append)
    return time, len(names)


def filled(bedload, workflow, disk, beds):
    folder = disk / "run"
    message = run(bedload, workflow, folder, beds, expect=3)
    for words in ("is full", "checkpoint.h5 is the last good one", "free some space and continue with --resume"):
        if words not in message:
            sys.exit(f"FAIL: the disk-full stop does not say '{words}':\n{message[-2000:]}")
    summary = json.loads((folder / "summary.json").read_text())
    if summary["status"] != "failed" or "is full" not in summary["message"]:
        sys.exit(f"FAIL: summary.json does not say the run failed on a full disk: {summary.get('message')}")
    if (folder / "checkpoint.h5.tmp").exists():
        sys.exit("FAIL: the failed checkpoint write left its temporary file")
    time, datasets = readable(folder)
    line = next(line for line in message.splitlines() if line.startswith("simulation failed"))
    print(f"disk full: exit 3, \"{line[:200]}...\"; checkpoint.h5 reads (t = {time:.4g} s), profiles.h5 "
          f"reads ({datasets} objects)")
    return folder


def main():
    bedload, workflow = sys.argv[1], Path(sys.argv[2]) / "quickstart.yaml"
    root = Path(tempfile.mkdtemp(prefix="bedload_disk_full_"))
    disk, beds = root / "disk", root / "beds"
    disk.mkdir()
    mounted = mount("-t", "tmpfs", "-o", "size=2500k", "tmpfs", disk)
    if mounted.returncode != 0:
        print(f"skipped: cannot mount a tmpfs here ({mounted.stderr.strip()})")
        shutil.rmtree(root, ignore_errors=True)
        sys.exit(SKIPPED)
    try:
        folder = filled(bedload, workflow, disk, beds)
        if mount("-o", "remount,size=64m", disk).returncode != 0:
            sys.exit("FAIL: cannot grow the tmpfs")
        resumed = run(bedload, workflow, folder, beds, "--resume")
        if "restarted from" not in resumed:
            sys.exit(f"FAIL: --resume did not continue from the checkpoint:\n{resumed[-1500:]}")
        whole = root / "whole"
        run(bedload, workflow, whole, beds)
        result = subprocess.run([sys.executable, str(HERE / "compare_runs.py"), str(whole), str(folder)],
                                capture_output=True, text=True)
        print(f"--resume after growing the disk: {result.stdout.strip().splitlines()[-1]}")
        if result.returncode != 0:
            sys.exit(f"FAIL: the resumed run is not the uninterrupted one:\n{result.stdout}")
    finally:
        subprocess.run(["umount", str(disk)], capture_output=True)
        shutil.rmtree(root, ignore_errors=True)
    print("disk-full checks passed")


if __name__ == "__main__":
    main()
