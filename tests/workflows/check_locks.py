#!/usr/bin/python3
"""Runs, ensembles and campaigns that meet in the same folder or bed cache
(workflows/quickstart.yaml shortened with --set, a fresh bed cache):

- a second `bedload run` on a folder in use stops at once (exit 1, nothing
  run), naming the first's pid and what it does; the first completes and its
  lock file is gone at the end;
- two runs started together into two folders that share a bed cache and need
  the same bed: one settles it, the other waits for it ("waiting for ...")
  and reuses it, and the two runs agree bit for bit (compare_runs.py), so the
  bed file was written once and read whole;
- SIGTERM reaches a run waiting for a bed and the run settling it: each stops
  within seconds (exit 3, "interrupted by signal 15 while waiting for ..." and
  "... while settling the bed ..."), and the cache holds no bed and no lock;
- a second campaign on a campaign folder in use stops at once, naming the
  first; the first is then stopped with SIGTERM;
- an ensemble whose replica folder another process holds (this script, with
  flock as bedload takes it) says so for that replica ("not run: its folder
  is in use by ... a test holding the folder") and runs the other.

usage: check_locks.py BEDLOAD WORKFLOW_DIR CAMPAIGN_DIR"""
import fcntl
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SHORT = ["--set", "spinup_time=0.05", "--set", "average_time=0.1", "--set", "snapshot_interval=0.05",
         "--set", "sample_steps=50", "--set", "domain_length=9", "--threads", "1"]
LOCK = ".bedload.lock"


def start(bedload, *arguments):
    return subprocess.Popen([bedload, *map(str, arguments)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)


def wait_for(path, process, what):
    while not path.exists():
        if process.poll() is not None:
            sys.exit(f"FAIL: {what} ended (exit {process.returncode}) before {path} appeared:\n{process.stdout.read()}")
        time.sleep(0.01)


def finish(process, what, expect=0):
    output, _ = process.communicate(timeout=600)
    if process.returncode != expect:
        sys.exit(f"FAIL: {what} exited {process.returncode}, expected {expect}:\n{output[-2000:]}")
    return output


def second_run_refused(bedload, workflow, root):
    folder = root / "busy"
    first = start(bedload, "run", workflow, *SHORT, "--out", folder)
    wait_for(folder / LOCK, first, "the first run")
    second = start(bedload, "run", workflow, *SHORT, "--out", folder)
    message = finish(second, "the second run on a folder in use", expect=1)
    for words in ("is in use by bedload run", f"pid {first.pid} on host {socket.gethostname()}", "nothing was run"):
        if words not in message:
            sys.exit(f"FAIL: the refusal does not say '{words}':\n{message}")
    finish(first, "the first run")
    if (folder / LOCK).exists():
        sys.exit("FAIL: the run's lock file outlived the run")
    print(f"a second run on a folder in use: exit 1, \"{message.strip().splitlines()[-1][:160]}\"")


def shared_bed_settled_once(bedload, workflow, root):
    beds = ["--set", f"bed.cache_folder={root / 'beds'}"]
    runs = [start(bedload, "run", workflow, *SHORT, *beds, "--out", root / name) for name in ("bed_a", "bed_b")]
    outputs = [finish(process, f"run {k}") for k, process in enumerate(runs)]
    waited = [output for output in outputs if "waiting for" in output]
    reused = [output for output in outputs if "reused the settled bed" in output]
    if len(waited) != 1 or len(reused) != 1 or waited[0] is not reused[0]:
        sys.exit("FAIL: of two runs needing one bed, one should settle it and the other wait and reuse it:\n" +
                 "\n----\n".join(output[-1500:] for output in outputs))
    line = next(line for line in waited[0].splitlines() if "waiting for" in line)
    result = subprocess.run([sys.executable, str(HERE / "compare_runs.py"), str(root / "bed_a"), str(root / "bed_b")],
                            capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: the run that reused the bed differs from the one that settled it:\n{result.stdout}")
    if list((root / "beds").glob("*.lock")) or len(list((root / "beds").glob("*.bin"))) != 1:
        sys.exit(f"FAIL: the bed cache should hold one bed and no lock: {sorted((root / 'beds').iterdir())}")
    print(f"two runs, one bed: settled once, the other {line.split('] ', 1)[-1][:220]}; runs bit-identical")


def stopped_while_settling(bedload, workflow, root):
    beds = root / "stopped_beds"
    settling = start(bedload, "run", workflow, *SHORT, "--set", f"bed.cache_folder={beds}", "--out", root / "settling")
    while not list(beds.glob("*.bin.lock")):
        if settling.poll() is not None:
            sys.exit(f"FAIL: the settling run ended before it took the bed's lock:\n{settling.stdout.read()}")
        time.sleep(0.01)
    waiting = start(bedload, "run", workflow, *SHORT, "--set", f"bed.cache_folder={beds}", "--out", root / "waiting")
    time.sleep(1.0)
    for process, words in ((waiting, "interrupted by signal 15 while waiting for"),
                           (settling, "interrupted by signal 15 while settling the bed")):
        process.send_signal(signal.SIGTERM)
        sent = time.time()
        message = finish(process, "a run stopped before its first step", expect=3)
        if words not in message or time.time() - sent > 20.0:
            sys.exit(f"FAIL: the run should stop within seconds saying '{words}' "
                     f"({time.time() - sent:.1f} s):\n{message[-2000:]}")
    if list(beds.iterdir()):
        sys.exit(f"FAIL: a bed stopped while settling left {sorted(beds.iterdir())} in the cache")
    print("SIGTERM while settling a bed and while waiting for it: both stop within seconds, nothing cached")


def second_campaign_refused(bedload, campaign, root):
    folder = root / "campaign"
    first = start(bedload, "campaign", campaign, "--out", folder, "--threads", "1")
    wait_for(folder / LOCK, first, "the first campaign")
    second = start(bedload, "campaign", campaign, "--out", folder, "--threads", "1")
    message = finish(second, "the second campaign on a folder in use", expect=1)
    if "is in use by bedload campaign" not in message or f"pid {first.pid}" not in message:
        sys.exit(f"FAIL: the second campaign does not name the first:\n{message}")
    first.send_signal(signal.SIGTERM)
    first.communicate(timeout=600)
    print(f"a second campaign on a folder in use: exit 1, naming pid {first.pid}")


def replica_folder_held(bedload, workflow, root):
    folder = root / "ensemble"
    held = folder / "replicas" / "seed2"
    held.mkdir(parents=True)
    with open(held / LOCK, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        lock.write(f"host={socket.gethostname()}\npid={os.getpid()}\nsince=now\nwhat=a test holding the folder\n")
        lock.flush()
        output = finish(start(bedload, "run", workflow, *SHORT, "--replicas", "2", "--out", folder),
                        "the ensemble with a replica folder held", expect=3)
    for words in ("seed 1: completed", "seed 2: not run: its folder is in use by a test holding the folder"):
        if words not in output:
            sys.exit(f"FAIL: the ensemble does not say '{words}':\n{output[-2000:]}")
    print("an ensemble with a replica folder held: that seed not run (named), the other completed")


def main():
    bedload, workflow = sys.argv[1], Path(sys.argv[2]) / "quickstart.yaml"
    campaign = Path(sys.argv[3]) / "tiny_replicas.yaml"
    root = Path(tempfile.mkdtemp(prefix="bedload_locks_"))
    try:
        second_run_refused(bedload, workflow, root)
        shared_bed_settled_once(bedload, workflow, root)
        stopped_while_settling(bedload, workflow, root)
        second_campaign_refused(bedload, campaign, root)
        replica_folder_held(bedload, workflow, root)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print("lock checks passed")


if __name__ == "__main__":
    main()
