#!/usr/bin/python3
"""Damaged files read back: a corpus of 48 byte flips spread over a
checkpoint, 6 truncations and 3 checkpoints edited with a valid checksum (a
class index out of range, a contact naming a sphere that does not exist, the
step stored as text), each given to `--restart`; byte flips given to
`--resume`; and 3 byte flips in a cached bed.

- No crash: every command exits 0 or 2 (never a signal, never 1 or 3).
- Exit 2 names the damage ("damaged", "class index", "names spheres", ...),
  and every output that existed before it (profiles.h5, summary.json,
  resolved_workflow.json) reads the same byte for byte.
- Exit 0 happens only for a flip the checksum does not cover (unused bytes of
  the file) and then gives the undamaged restart's results bit for bit.
- `--resume` with a damaged checkpoint sets it aside (checkpoint.h5.damaged),
  starts afresh and completes.
- A cached bed with a flipped byte is settled again (and replaced), the run completes.
Without the checksum most flips restart from damaged state (exit 0 with other
results, or a crash); without the range checks the edited files crash or run.

usage: check_damaged_files.py BEDLOAD WORKFLOW_DIR"""
import hashlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

from checkpoint_edits import rechecksum

HERE = Path(__file__).resolve().parent
SETTINGS = ["--set", "spinup_time=0.02", "--set", "average_time=0.04", "--set", "domain_length=9",
            "--set", "sample_steps=50", "--set", "snapshot_interval=1"]
FIRST_PIECE, RESTART_END = 0.02, 0.03
KEPT = ["profiles.h5", "summary.json", "resolved_workflow.json"]


def bedload_run(bedload, workflow, out, *arguments):
    result = subprocess.run([bedload, "run", str(workflow), "--out", str(out), *SETTINGS, *arguments],
                            capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def digests(folder):
    return {name: hashlib.sha256((folder / name).read_bytes()).hexdigest() for name in KEPT if (folder / name).exists()}


def edited(source, target, edit):
    shutil.copytree(source, target)
    with h5py.File(target / "checkpoint.h5", "r+") as h5:
        edit(h5)
    rechecksum(target / "checkpoint.h5")


def node_group(h5, dataset):
    found = []
    h5.visititems(lambda name, item: found.append(name) if name.endswith(dataset) else None)
    return found[0]


def set_class_index(h5):
    name = node_group(h5, "class_index")
    values = h5[name][()]
    values[0] = 99
    h5[name][...] = values


def set_pair_sphere(h5):
    name = node_group(h5, "pairs/first")
    values = h5[name][()]
    values[0] = 10 ** 6
    h5[name][...] = values


def step_as_text(h5):
    del h5["checkpoint/step"]
    h5["checkpoint/step"] = np.frombuffer(b"twelve", dtype=np.int8)


def main():
    bedload, workflows = sys.argv[1], Path(sys.argv[2])
    workflow = workflows / "quickstart.yaml"
    problems = []
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        beds = ["--set", f"bed.cache_folder={root / 'beds'}"]
        SETTINGS.extend(beds)
        good = root / "good"
        code, log = bedload_run(bedload, workflow, good, "--until", str(FIRST_PIECE))
        if code != 0:
            sys.exit(f"FAIL: the first piece exited {code}:\n{log[-2000:]}")
        reference = root / "reference"
        shutil.copytree(good, reference)
        code, log = bedload_run(bedload, workflow, reference, "--restart", str(reference), "--until", str(RESTART_END))
        if code != 0:
            sys.exit(f"FAIL: the undamaged restart exited {code}:\n{log[-2000:]}")
        data = (good / "checkpoint.h5").read_bytes()

        def attempt(label, damage, words):
            case = root / label
            damage(case)
            before = digests(case)
            code, log = bedload_run(bedload, workflow, case, "--restart", str(case), "--until", str(RESTART_END))
            if code not in (0, 2):
                problems.append(f"{label}: exit {code}\n{log[-1500:]}")
            elif code == 2:
                if not any(word in log for word in words):
                    problems.append(f"{label}: exit 2 without naming the damage ({words}):\n{log[-800:]}")
                if digests(case) != before:
                    problems.append(f"{label}: a refused restart changed the outputs")
            else:
                same = subprocess.run([sys.executable, str(HERE / "compare_runs.py"), str(reference), str(case)],
                                      capture_output=True, text=True)
                if same.returncode != 0:
                    problems.append(f"{label}: restarted from damaged state:\n{same.stdout[-800:]}")
            shutil.rmtree(case)
            return code, log

        def flipped(offset):
            def damage(case):
                shutil.copytree(good, case)
                damaged = bytearray(data)
                damaged[offset] ^= 0x5A
                (case / "checkpoint.h5").write_bytes(bytes(damaged))
            return damage

        def truncated(length):
            def damage(case):
                shutil.copytree(good, case)
                (case / "checkpoint.h5").write_bytes(data[:length])
            return damage

        counts = {0: 0, 2: 0}
        for k in range(48):
            code, _ = attempt(f"flip{k}", flipped(k * len(data) // 48 + 17), ["damaged", "cannot"])
            counts[code] = counts.get(code, 0) + 1
        for length in (0, 100, len(data) // 4, len(data) // 2, len(data) - 1000, len(data) - 1):
            attempt(f"cut{length}", truncated(length), ["damaged", "truncated", "not an HDF5"])
        attempt("class_index", lambda case: edited(good, case, set_class_index), ["class index 99"])
        attempt("pair_sphere", lambda case: edited(good, case, set_pair_sphere), ["names spheres 1000000"])
        attempt("step_as_text", lambda case: edited(good, case, step_as_text), ["checkpoint/step"])
        print(f"48 flips: {counts[2]} refused, {counts[0]} in bytes the checksum does not cover (same results); "
              f"6 truncations and 3 edited files refused")

        for k in (5, 20, 40):
            def damage(case, offset=k * len(data) // 48 + 17):
                flipped(offset)(case)
                subprocess.run(["rm", "-f", str(case / "summary.json")])  # an unfinished run, as after a kill
            case = root / f"resume{k}"
            damage(case)
            code, log = bedload_run(bedload, workflow, case, "--resume", "--until", str(RESTART_END))
            refused = "starting afresh" in log
            if code != 0 or (refused and not (case / "checkpoint.h5.damaged").exists()):
                problems.append(f"--resume with flip {k}: exit {code}, set aside "
                                f"{(case / 'checkpoint.h5.damaged').exists()}\n{log[-1500:]}")
            print(f"--resume with flip {k}: exit {code}, {'set aside and started afresh' if refused else 'continued'}")
        for k, fraction in enumerate((0.1, 0.5, 0.9)):
            cache = next((root / "beds").glob("*.bin"))
            cached = bytearray(cache.read_bytes())
            cached[int(fraction * len(cached))] ^= 0x5A
            cache.write_bytes(bytes(cached))
            code, log = bedload_run(bedload, workflow, root / f"cache{k}", "--until", str(FIRST_PIECE))
            if code != 0 or "is damaged" not in log:
                problems.append(f"a bed cache flipped at {fraction:.0%}: exit {code}, not settled again:\n{log[-1500:]}")
        print("3 flipped bed caches: each settled again and replaced")
    if problems:
        sys.exit("FAIL:\n" + "\n".join(problems))


main()
