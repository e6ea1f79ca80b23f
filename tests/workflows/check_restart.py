#!/usr/bin/python3
"""Checkpoint and restart on a coupled bidisperse bed (workflows/quickstart.yaml
shortened with --set, with YADE's velocity fluctuation on, so that the grains'
eddies are checkpointed too): every continued run must give the uninterrupted run's
outputs, final state and snapshots bit for bit (compare_runs.py).

- stopped by --until twice and continued each time (three pieces: --restart
  of the checkpoint file, then --resume of the folder);
- stopped by SIGTERM, and by SIGHUP (a closed terminal), mid-run: exit 0
  after writing a checkpoint, then restarted;
- killed with SIGKILL again and again while it writes a checkpoint every few
  steps: each time the last checkpoint loads and the run goes on;
- a truncated checkpoint, one of another program version, one of another
  workflow and a restart into another folder are refused (exit 2, a message);
- --resume leaves a completed run alone, refuses (exit 2, checkpoint untouched)
  an intact checkpoint of another build, and, given a truncated checkpoint,
  starts afresh and gives the uninterrupted run's outputs.

usage: check_restart.py BEDLOAD WORKFLOW_DIR"""
import random
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import h5py
import numpy

from checkpoint_edits import rechecksum

HERE = Path(__file__).resolve().parent
SHORT = ["--set", "spinup_time=0.05", "--set", "average_time=0.1", "--set", "snapshot_interval=0.02",
         "--set", "sample_steps=50", "--set", "domain_length=9", "--set", "velocity_fluctuation=yade_fluctuation"]
END_TIME = 0.15


def run(bedload, workflow, *arguments, expect=0):
    command = [bedload, "run", str(workflow), *SHORT, "--threads", "2", *map(str, arguments)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != expect:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}, expected {expect}:\n{result.stderr[-2000:]}")
    return result.stdout + result.stderr


def identical(a, b, what):
    result = subprocess.run([sys.executable, str(HERE / "compare_runs.py"), str(a), str(b)], capture_output=True, text=True)
    print(f"{what}: {result.stdout.strip().splitlines()[-1]}")
    if result.returncode != 0:
        sys.exit(f"FAIL: {what} is not bit-identical to the uninterrupted run:\n{result.stdout}")


def checkpoint_time(run_dir):
    with h5py.File(run_dir / "checkpoint.h5", "r") as h5:
        return float(h5["checkpoint/time"][0])


def refused(bedload, workflow, expected_words, *arguments):
    message = run(bedload, workflow, *arguments, expect=2)
    for word in expected_words:
        if word not in message:
            sys.exit(f"FAIL: the refusal does not say '{word}':\n{message}")
    print(f"refused ({expected_words[0]}): {message.strip().splitlines()[0][:150]}")


def pieces_by_until(bedload, workflow, root):
    piece = root / "pieces"
    run(bedload, workflow, "--out", piece, "--until", 0.03, "--checkpoint-every", 0.011)
    run(bedload, workflow, "--restart", piece / "checkpoint.h5", "--until", 0.09)
    resumed = run(bedload, workflow, "--resume", "--out", piece)  # what campaigns do
    if "restarted from" not in resumed:
        sys.exit(f"FAIL: --resume did not continue from the checkpoint:\n{resumed[-1500:]}")
    return piece


def resumed_afresh(bedload, workflow, root, good):
    """--resume leaves a completed run alone, and starts afresh when the checkpoint cannot be used."""
    untouched = run(bedload, workflow, "--resume", "--out", good)
    if "nothing to resume" not in untouched:
        sys.exit(f"FAIL: --resume of a completed run did not leave it alone:\n{untouched[-1500:]}")
    afresh = root / "resume_afresh"
    afresh.mkdir()
    data = (good / "checkpoint.h5").read_bytes()
    (afresh / "checkpoint.h5").write_bytes(data[: len(data) // 2])
    message = run(bedload, workflow, "--resume", "--out", afresh)
    if "starting afresh" not in message or "damaged or truncated" not in message:
        sys.exit(f"FAIL: --resume with a truncated checkpoint did not say it starts afresh:\n{message[-1500:]}")
    print("--resume: a completed run left alone; a truncated checkpoint: started afresh")
    return afresh


def resume_of_another_build_refused(bedload, workflow, root, good):
    """--resume of an intact checkpoint written by another build is refused (exit 2), the folder untouched."""
    other = root / "resume_other_build"
    shutil.copytree(good, other)
    with h5py.File(other / "checkpoint.h5", "r+") as checkpoint:
        header = checkpoint["checkpoint"]
        del header["git_revision"]
        header["git_revision"] = numpy.frombuffer(b"0000000", dtype=numpy.int8)
    rechecksum(other / "checkpoint.h5")
    before = (other / "checkpoint.h5").read_bytes()
    message = run(bedload, workflow, "--resume", "--out", other, expect=2)
    if "cannot continue" not in message or "0000000" not in message:
        sys.exit(f"FAIL: --resume of another build's checkpoint did not say why it refused:\n{message[-1500:]}")
    if (other / "checkpoint.h5").read_bytes() != before:
        sys.exit("FAIL: --resume of another build's checkpoint changed it")
    print("--resume: another build's intact checkpoint refused, left as it was")


def stopped_by_signal(bedload, workflow, root, stop=signal.SIGTERM):
    name = stop.name
    stopped = root / name.lower()
    command = [bedload, "run", str(workflow), *SHORT, "--threads", "2", "--out", str(stopped), "--checkpoint-every", "0.02"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    while not (stopped / "checkpoint.h5").exists():  # the first, at t = 0.02 s: the run is in its time loop
        time.sleep(0.01)
    process.send_signal(stop)
    output, _ = process.communicate()
    if process.returncode != 0 or "checkpoint written" not in output:
        sys.exit(f"FAIL: {name} mid-run gave exit {process.returncode}:\n{output[-1500:]}")
    stopped_at = checkpoint_time(stopped)
    if not 0.0 < stopped_at < END_TIME:
        sys.exit(f"FAIL: the {name} checkpoint is at t = {stopped_at}, not inside the run")
    print(f"{name}: exit 0, checkpoint at t = {stopped_at:.4g} s")
    continuation = re.search(r"continue with: bedload (.*)", output)
    if not continuation:
        sys.exit(f"FAIL: {name} printed no command to continue with:\n{output[-1500:]}")
    result = subprocess.run(f"{shlex.quote(bedload)} {continuation[1]}", shell=True, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: the printed continuation, {continuation[0]}, exited {result.returncode}:\n{result.stderr[-1500:]}")
    return stopped


def killed_while_writing(bedload, workflow, root, kills=6, most_kills=24):
    """SIGKILL at random moments while a checkpoint is written every ~4 steps:
    `kills` times, and on until one lands during a write (at most `most_kills`;
    on a loaded machine the writes are a smaller share of the time)."""
    killed = root / "sigkill"
    rng = random.Random(7)
    caught_writing = 0
    attempt = 0
    while attempt < kills or (caught_writing == 0 and attempt < most_kills):
        start = ["--restart", killed] if attempt > 0 else ["--out", killed]
        command = [bedload, "run", str(workflow), *SHORT, "--threads", "2", *map(str, start), "--checkpoint-every", "4e-5"]
        launched = time.time()
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while not (killed / "checkpoint.h5").exists() or (killed / "checkpoint.h5").stat().st_mtime < launched:
            time.sleep(0.01)  # this run is stepping and writing checkpoints
        time.sleep(rng.uniform(0.0, 0.4))
        process.kill()
        process.wait()
        during_write = (killed / "checkpoint.h5.tmp").exists()
        caught_writing += during_write
        attempt += 1
        print(f"SIGKILL {attempt}: the last checkpoint (t = {checkpoint_time(killed):.5g} s) reads"
              f"{'; killed during a write' if during_write else ''}")
    run(bedload, workflow, "--restart", killed)
    print(f"SIGKILL: {caught_writing} of {attempt} kills landed during a checkpoint write")
    if caught_writing == 0:
        sys.exit("FAIL: no kill landed during a checkpoint write; the test did not test that")
    return killed


def refusals(bedload, workflow, root, good):
    truncated = root / "truncated.h5"
    data = (good / "checkpoint.h5").read_bytes()
    truncated.write_bytes(data[: len(data) // 2])
    refused(bedload, workflow, ["damaged or truncated"], "--restart", truncated, "--out", root)
    other_version = root / "other_version" / "checkpoint.h5"
    other_version.parent.mkdir()
    shutil.copy(good / "checkpoint.h5", other_version)
    with h5py.File(other_version, "r+") as h5:
        del h5["checkpoint/version"]
        h5["checkpoint/version"] = list(b"0.0.0-old")
    rechecksum(other_version)
    refused(bedload, workflow, ["written by bedload 0.0.0-old", "same build"], "--restart", other_version.parent)
    refused(bedload, workflow, ["workflow differs", "/components/dem/params/sample_interval"],
            "--restart", good, "--until", 0.2, "--set", "dem.sample_interval=0.02")
    refused(bedload, workflow, ["continues in the checkpoint's run folder"], "--restart", good, "--until", 0.2,
            "--out", root / "elsewhere")


def main():
    bedload, workflow = sys.argv[1], Path(sys.argv[2]) / "quickstart.yaml"
    root = Path(tempfile.mkdtemp(prefix="bedload_restart_"))
    try:
        whole = root / "whole"
        run(bedload, workflow, "--out", whole)
        identical(whole, pieces_by_until(bedload, workflow, root), "3 pieces (--until, --restart twice)")
        identical(whole, stopped_by_signal(bedload, workflow, root), "SIGTERM + restart")
        identical(whole, stopped_by_signal(bedload, workflow, root, signal.SIGHUP), "SIGHUP + restart")
        identical(whole, killed_while_writing(bedload, workflow, root), "SIGKILLs + restarts")
        refusals(bedload, workflow, root, whole)
        resume_of_another_build_refused(bedload, workflow, root, whole)
        identical(whole, resumed_afresh(bedload, workflow, root, whole), "--resume after a truncated checkpoint")
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print("restart checks passed")


if __name__ == "__main__":
    main()
