#!/usr/bin/python3
"""Compares two run folders bit for bit: every dataset of profiles.h5 outside
/meta/, every dataset of the final checkpoint.h5 outside /checkpoint/ and its
/checksum (which covers the header too), the
particle snapshots, and the summary's results (not the wall-clock facts).
Prints the first differences and exits 1 when there are any. --no-snapshots
leaves the snapshots out (a branch's folder holds only those after its start).

    compare_runs.py RUN_A RUN_B [--no-snapshots]
"""
import json
import pathlib
import sys

import h5py
import numpy as np

# Facts of how a run went, not of what it computed.
RUN_FACTS = {"wall_seconds", "stepping_seconds", "particle_steps_per_second", "restarted_at_step", "checkpoint",
             "bed_reused", "settle_time", "settled_bed_top", "snapshots", "stage_seconds", "dem_phase_seconds",
             "peak_rss_bytes", "dem_memory_bytes", "simulated_seconds_per_wall_second", "branched_from",
             "branched_at_time"}


def datasets(file, skip):
    found = {}
    with h5py.File(file, "r") as h5:
        def visit(name, item):
            if isinstance(item, h5py.Dataset) and not name.startswith(skip):
                found[name] = np.array(item[()])
        h5.visititems(visit)
    return found


def compare_h5(a, b, skip, label):
    da, db = datasets(a, skip), datasets(b, skip)
    problems = [f"{label}: {name} only in {a if name in da else b}" for name in sorted(set(da) ^ set(db))]
    for name in sorted(set(da) & set(db)):
        x, y = da[name], db[name]
        if x.shape != y.shape:
            problems.append(f"{label}: {name} has shape {x.shape} vs {y.shape}")
        elif x.tobytes() != y.tobytes():
            problems.append(f"{label}: {name} differs (largest |difference| {np.max(np.abs(x.astype(float) - y.astype(float)))})")
    return problems, len(da)


def compare_summaries(a, b, skip):
    sa = json.loads((a / "summary.json").read_text())
    sb = json.loads((b / "summary.json").read_text())
    keys = (set(sa) | set(sb)) - RUN_FACTS - skip
    return [f"summary: {k}: {sa.get(k)!r} vs {sb.get(k)!r}" for k in sorted(keys) if sa.get(k) != sb.get(k)]


def compare_snapshots(a, b):
    fa = sorted(p.name for p in (a / "snapshots").glob("*.vtu")) if (a / "snapshots").is_dir() else []
    fb = sorted(p.name for p in (b / "snapshots").glob("*.vtu")) if (b / "snapshots").is_dir() else []
    problems = [] if fa == fb else [f"snapshots: {len(fa)} vs {len(fb)} files"]
    problems += [f"snapshots: {n} differs" for n in sorted(set(fa) & set(fb))
                 if (a / "snapshots" / n).read_bytes() != (b / "snapshots" / n).read_bytes()]
    if (a / "snapshots/particles.pvd").exists() and (a / "snapshots/particles.pvd").read_text() != (b / "snapshots/particles.pvd").read_text():
        problems.append("snapshots: particles.pvd differs")
    return problems, len(fa)


def main():
    a, b = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    with_snapshots = "--no-snapshots" not in sys.argv[3:]
    problems, outputs = compare_h5(a / "profiles.h5", b / "profiles.h5", "meta", "profiles.h5")
    state_skip = ("checkpoint", "checksum") if with_snapshots else ("checkpoint", "checksum", "nodes/snapshots/state")
    more, states = compare_h5(a / "checkpoint.h5", b / "checkpoint.h5", state_skip, "checkpoint.h5")
    problems += more
    problems += compare_summaries(a, b, set() if with_snapshots else {"snapshot_count"})
    more, snapshots = compare_snapshots(a, b) if with_snapshots else ([], 0)
    problems += more
    for problem in problems[:20]:
        print(problem)
    print(f"compared {outputs} output datasets, {states} state datasets, {snapshots} snapshots: "
          f"{len(problems)} difference(s)")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
