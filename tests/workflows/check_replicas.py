#!/usr/bin/python3
"""Replicas: `bedload run --replicas 2` and a campaign's `replicas: 2`.

- `run --replicas 2` on the quickstart scene (9 d_s box, 0.15 s): the replicas
  run with seeds 1 and 2 in OUT/replicas/seed<S>/, and OUT holds their ensemble:
  Q_s* their mean, `qs_star_stderr` the standard error between them (|a - b| / 2
  for two), `qs_star_stderr_within` sqrt(e_1^2 + e_2^2) / 2 from their own series
  errors, `wall_seconds` their sum; every /profiles/ dataset the mean of the
  replicas' profiles on the first one's z axis (the second interpolated onto it;
  grain averages such as v_x weighted by each replica's phi) and /profiles_stderr/
  the standard error between them, to 1e-12. A wrong
  average (one replica counted twice, the stderr of the mean taken as the standard
  deviation, or no interpolation) fails these tolerances.
- `--resume` on the finished ensemble runs nothing and writes the same result.
- a workflow without a `seed` parameter (clear_water.yaml) is refused with exit 2.
- `bedload campaign` of tests/workflows/campaigns/tiny_replicas.yaml: 4 runs, each
  case's folder is the ensemble of its 2 replicas, and the table's Q_s* is the
  ensemble's; `replicas: 1.5` is refused at file:line:col.
- `--emit-slurm`: one array task per replica run (4); tasks 0 and 1 (the
  reference's two replicas) run by hand, then `--collect`, give the reference's
  ensemble with the campaign's Q_s*, bit for bit.

usage: check_replicas.py BEDLOAD WORKFLOW_DIR CAMPAIGN_DIR"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

os.environ["HDF5_USE_FILE_LOCKING"] = "FALSE"
import h5py  # noqa: E402
import numpy as np  # noqa: E402

SHORT = ["--set", "spinup_time=0.05", "--set", "average_time=0.1", "--set", "domain_length=9", "--set", "sample_steps=200"]
GRAIN_AVERAGES = {"vx", "vz", "d_mean", "shear_rate", "mu_p", "inertial_number"}
failures = []


def expect(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def close(a, b, tolerance=1e-12):
    return abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def summary(folder):
    return json.loads((Path(folder) / "summary.json").read_text())


def check_summary(out):
    ensemble = summary(out)
    replicas = [summary(out / "replicas" / f"seed{s}") for s in (1, 2)]
    q = [r["qs_star"] for r in replicas]
    e = [r["qs_star_stderr"] for r in replicas]
    expect(ensemble["status"] == "completed" and ensemble["replicas"] == 2 and ensemble["seeds"] == [1, 2],
           f"ensemble completed with seeds {ensemble.get('seeds')}")
    expect([r["seed"] for r in replicas] == [1, 2] and q[0] != q[1], f"replicas have seeds 1, 2 and differ: Q_s* {q}")
    expect(close(ensemble["qs_star"], (q[0] + q[1]) / 2), f"Q_s* {ensemble['qs_star']:.6g} is the replicas' mean")
    expect(close(ensemble["qs_star_stderr"], abs(q[0] - q[1]) / 2),
           f"qs_star_stderr {ensemble['qs_star_stderr']:.4g} = |a - b| / 2 = {abs(q[0] - q[1]) / 2:.4g}")
    expect(close(ensemble["qs_star_stderr_within"], np.hypot(e[0], e[1]) / 2), "qs_star_stderr_within from the series errors")
    expect(close(ensemble["wall_seconds"], replicas[0]["wall_seconds"] + replicas[1]["wall_seconds"]),
           "wall_seconds is the replicas' sum")
    expect([r["qs_star"] for r in ensemble["replica_results"]] == q, "replica_results list each replica's Q_s*")
    return ensemble


def check_profiles(out):
    files = [h5py.File(out / "replicas" / f"seed{s}" / "profiles.h5", "r") for s in (1, 2)]
    with h5py.File(out / "profiles.h5", "r") as ensemble:
        z = files[0]["/profiles/z"][:]
        expect(np.array_equal(ensemble["/profiles/z"][:], z), "the ensemble's z is the first replica's")
        worst = 0.0
        on_z = [lambda name: files[0]["/profiles"][name][:],
                lambda name: np.interp(z, files[1]["/profiles/z"][:], files[1]["/profiles"][name][:])]
        phi = np.array([replica("phi") for replica in on_z])
        for name in files[0]["/profiles"]:
            if name == "z":
                continue
            values = np.array([replica(name) for replica in on_z])
            weights = phi if name in GRAIN_AVERAGES else np.ones_like(values)
            total = weights.sum(axis=0)
            average = np.where(total > 0, (weights * values).sum(axis=0) / np.where(total > 0, total, 1), 0.0)
            both = (weights > 0).all(axis=0)
            error = np.where(both, np.abs(values[0] - values[1]) / 2, 0.0)
            scale = max(1e-300, np.abs(values).max())
            worst = max(worst, np.abs(ensemble["/profiles"][name][:] - average).max() / scale,
                        np.abs(ensemble["/profiles_stderr"][name][:] - error).max() / scale)
        expect(worst < 1e-12, f"every profile and its stderr match the replicas' (phi-weighted for grain averages) "
                              f"mean (worst {worst:.2g} of the scale)")
        # At the highest grain the ensemble's v_x is the replicas' phi-weighted one (a replica with fewer
        # or no grains there does not pull it towards 0), and not 0 (the bed may still creep backwards there).
        top = int(np.flatnonzero((phi > 0).any(axis=0)).max())
        velocities = np.array([replica("vx")[top] for replica in on_z])
        weighted = (phi[:, top] * velocities).sum() / phi[:, top].sum()
        vx = ensemble["/profiles/vx"][:]
        expect(vx[top] != 0 and close(vx[top], weighted),
               f"v_x at the highest grain ({vx[top]:.3g} m/s) is the replicas' phi-weighted grain velocity "
               f"({weighted:.3g}), not pulled to 0 by an emptier replica")
        expect(json.loads(ensemble["/meta/seeds"][()]) == [1, 2] and "run" in json.loads(ensemble["/meta/workflow"][()]),
               "profiles.h5 records the seeds and the resolved workflow")
    for f in files:
        f.close()


def check_run(bedload, workflows, scratch):
    out = scratch / "ensemble"
    code, text = run([bedload, "run", str(workflows / "quickstart.yaml"), "--replicas", "2", "--threads", "2",
                      "--out", str(out), *SHORT])
    expect(code == 0, f"run --replicas 2: exit {code}")
    if code != 0:
        print(text)
        return
    before = check_summary(out)
    check_profiles(out)
    code, text = run([bedload, "run", str(workflows / "quickstart.yaml"), "--replicas", "2", "--threads", "2",
                      "--out", str(out), "--resume", *SHORT])
    expect(code == 0 and "0 to run" in text and summary(out)["qs_star"] == before["qs_star"],
           "--resume on the finished ensemble runs nothing and gives the same Q_s*")
    code, text = run([bedload, "run", str(workflows / "clear_water.yaml"), "--replicas", "2", "--out", str(scratch / "cw")])
    expect(code == 2 and "parameters.seed" in text, f"a workflow without `seed` is refused: exit {code}: {text.strip()[:160]}")


def check_campaign(bedload, campaigns, scratch):
    out = scratch / "campaign"
    code, text = run([bedload, "campaign", str(campaigns / "tiny_replicas.yaml"), "--out", str(out), "--threads", "2"])
    expect(code == 0, f"campaign with replicas: exit {code}")
    if code != 0:
        print(text)
        return
    for case in ("theta0.45_nl2", "reference_theta0.45"):
        ensemble = summary(out / "cases" / case)
        q = [summary(out / "cases" / case / "replicas" / f"seed{s}")["qs_star"] for s in (1, 2)]
        expect(ensemble["replicas"] == 2 and close(ensemble["qs_star"], sum(q) / 2),
               f"case {case} is the ensemble of its 2 replicas: Q_s* {ensemble['qs_star']:.5g}")
    rows = list(csv.DictReader(open(out / "campaign.csv")))
    expect(len(rows) == 1 and close(float(rows[0]["qs_star"]), summary(out / "cases" / "theta0.45_nl2")["qs_star"], 1e-6),
           f"the table's row has the ensemble's Q_s*: {[r.get('qs_star') for r in rows]}")
    check_slurm(bedload, campaigns / "tiny_replicas.yaml", out, scratch)
    bad = scratch / "bad.yaml"
    bad.write_text((campaigns / "tiny_replicas.yaml").read_text().replace("replicas: 2", "replicas: 1.5")
                   .replace("../../../workflows", str(campaigns.resolve().parents[2] / "workflows")))
    code, text = run([bedload, "campaign", str(bad), "--out", str(scratch / "bad")])
    expect(code == 2 and f"{bad}:11:11: replicas" in text, f"replicas: 1.5 is refused: exit {code}: {text.strip()[:160]}")


def check_slurm(bedload, spec, out, scratch):
    slurm, array_out = scratch / "slurm", scratch / "array"
    code, text = run([bedload, "campaign", str(spec), "--out", str(array_out), "--emit-slurm", str(slurm)])
    script = (slurm / "campaign.slurm").read_text() if code == 0 else ""
    tasks = re.findall(r"^  (\d+)\) name='([^']+)'; folder='([^']+)'", script, re.MULTILINE)
    expect(code == 0 and len(tasks) == 4 and "#SBATCH --array=0-3" in script,
           f"--emit-slurm: one task per replica run: {[folder for _, _, folder in tasks]}")
    reference = "reference_theta0.45"
    for task in ("0", "1"):
        result = subprocess.run(["bash", str(slurm / "campaign.slurm")], env=dict(os.environ, SLURM_ARRAY_TASK_ID=task),
                                capture_output=True, text=True)
        expect(result.returncode == 0, f"array task {task} ({tasks[int(task)][2] if tasks else '?'}): exit {result.returncode}")
    code, text = run([bedload, "campaign", str(spec), "--out", str(array_out), "--collect"])
    mine = summary(array_out / "cases" / reference) if (array_out / "cases" / reference / "summary.json").exists() else {}
    expect(mine.get("qs_star") == summary(out / "cases" / reference)["qs_star"],
           f"--collect after the reference's tasks gives its ensemble: Q_s* {mine.get('qs_star')}")


def main():
    bedload, workflows, campaigns = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    scratch = Path(tempfile.mkdtemp(prefix="bedload_replicas_"))
    try:
        check_run(bedload, workflows, scratch)
        check_campaign(bedload, campaigns, scratch)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all replica checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
