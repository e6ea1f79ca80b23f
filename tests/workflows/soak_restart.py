#!/usr/bin/python3
"""Soak test of checkpoints and --resume on the bidisperse scene
(workflows/quickstart.yaml: N_l = 2 over 3 mm grains, 30 mm box, coupled):

1. the run uninterrupted (its bed settled beforehand), for its wall time W;
2. the same run killed with SIGKILL at random moments, KILLS times, each
   segment lasting uniform(0.2, 1.0) W / KILLS of wall time, and continued
   with `--resume` after each kill, then to its end.

After every kill, checkpoint.h5 and profiles.h5 must open and read (h5py),
and the simulated time lost, the run's speed times the wall time since the
last checkpoint was written (or since the segment started, when it wrote
none), must be at most one checkpoint interval (times 1.5 for the machine's
drifting speed). At the end the run must equal the uninterrupted one bit for
bit (compare_runs.py). Prints each kill and the losses.

    soak_restart.py BEDLOAD WORKFLOW_DIR [--simulated S] [--kills N] [--threads T] [--seed K]

The default (--simulated 120 on 2 threads) takes about 12 minutes per run,
28 minutes in all: ctest --test-dir build -L slow -R soak."""
import argparse
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import h5py

HERE = Path(__file__).resolve().parent
SAMPLE_STEPS = 50


def arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("bedload")
    parser.add_argument("workflows", type=Path)
    parser.add_argument("--simulated", type=float, default=120.0, help="simulated seconds of the run")
    parser.add_argument("--kills", type=int, default=20)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--seed", type=int, default=11, help="of the kill times")
    return parser.parse_args()


class Scene:
    def __init__(self, options, root):
        self.options, self.root = options, root
        spinup = min(1.5, options.simulated / 3.0)
        self.interval = options.simulated / (4.0 * options.kills)  # about four checkpoints a segment
        self.words = [options.bedload, "run", str(options.workflows / "quickstart.yaml"),
                      "--set", f"spinup_time={spinup}", "--set", f"average_time={options.simulated - spinup}",
                      "--set", f"sample_steps={SAMPLE_STEPS}", "--set", f"snapshot_interval={options.simulated / 20}",
                      "--set", f"bed.cache_folder={root / 'beds'}", "--threads", str(options.threads),
                      "--checkpoint-every", f"{self.interval:.6g}"]

    def command(self, out, *extra):
        return [*self.words, "--out", str(out), *extra]


def run_whole(scene, folder):
    started = time.time()
    result = subprocess.run(scene.command(folder), capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: the uninterrupted run exited {result.returncode}:\n{result.stderr[-2000:]}")
    return time.time() - started


def checkpoint_time(folder):
    with h5py.File(folder / "checkpoint.h5", "r") as checkpoint:
        return float(checkpoint["checkpoint/time"][0])


def profiles_readable(folder):
    try:
        with h5py.File(folder / "profiles.h5", "r") as profiles:
            profiles["series/t"][()]
        return True
    except (OSError, KeyError):
        return False


def kill_once(scene, folder, wall, speed, rng):
    started = time.time()
    process = subprocess.Popen(scene.command(folder, "--resume"), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(rng.uniform(0.2, 1.0) * wall / scene.options.kills)
    if process.poll() is not None:
        return None  # it finished before the kill
    killed_at = time.time()
    process.send_signal(signal.SIGKILL)
    process.wait()
    checkpoint = folder / "checkpoint.h5"
    resumed_from = checkpoint_time(folder) if checkpoint.exists() else 0.0  # raises if unreadable: the test fails
    since = max(checkpoint.stat().st_mtime if checkpoint.exists() else started, started)
    return {"checkpoint": resumed_from, "profiles_readable": profiles_readable(folder),
            "lost": speed * (killed_at - since)}


def main():
    options = arguments()
    root = Path(tempfile.mkdtemp(prefix="bedload_soak_"))
    rng = random.Random(options.seed)
    try:
        scene = Scene(options, root)
        subprocess.run(scene.command(root / "warm_up", "--until", "1e-4"), capture_output=True)  # settles the bed
        wall = run_whole(scene, root / "whole")
        speed = options.simulated / wall
        print(f"uninterrupted: {options.simulated:g} s simulated in {wall:.0f} s wall on {options.threads} thread(s); "
              f"checkpoint every {scene.interval:.4g} s")
        folder, kills, unreadable = root / "soak", [], 0
        while len(kills) < options.kills:
            outcome = kill_once(scene, folder, wall, speed, rng)
            if outcome is None:
                break
            kills.append(outcome)
            unreadable += not outcome["profiles_readable"]
            lost = outcome["lost"]
            print(f"kill {len(kills)}: checkpoint at t = {outcome['checkpoint']:.5g} s reads, profiles.h5 "
                  f"{'reads' if outcome['profiles_readable'] else 'UNREADABLE'}, lost about {lost:.3g} s")
            if lost > 1.5 * scene.interval:
                sys.exit(f"FAIL: kill {len(kills)} lost {lost:.4g} s, more than one checkpoint interval "
                         f"({scene.interval:.4g} s)")
        final = subprocess.run(scene.command(folder, "--resume"), capture_output=True, text=True)
        if final.returncode != 0:
            sys.exit(f"FAIL: the last --resume exited {final.returncode}:\n{final.stderr[-2000:]}")
        losses = [k["lost"] for k in kills]
        print(f"{len(kills)} kills; simulated time lost per kill: mean {sum(losses) / max(1, len(losses)):.4g} s, "
              f"largest {max(losses, default=0.0):.4g} s (interval {scene.interval:.4g} s); profiles.h5 unreadable "
              f"after {unreadable} kill(s)")
        result = subprocess.run([sys.executable, str(HERE / "compare_runs.py"), str(root / "whole"), str(folder)],
                                capture_output=True, text=True)
        print(f"soaked against uninterrupted: {result.stdout.strip().splitlines()[-1]}")
        if result.returncode != 0:
            sys.exit(f"FAIL: the soaked run is not the uninterrupted one:\n{result.stdout}")
        if unreadable:
            sys.exit(f"FAIL: profiles.h5 could not be read after {unreadable} kill(s)")
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print("soak passed")


if __name__ == "__main__":
    main()
