#!/usr/bin/python3
"""workflows/additional_transport.yaml on two synthetic run folders with a
closed-form answer: reference phi = 0.6 below z = 0, v = a (z - z_0) above
z_0 = -5 mm; the mixture (N_l = 1 of 6 mm over 3 mm, z_i = -6 mm) slips by
dv above z_i. Expected: Delta v = dv, Delta Q1 = (r - 1) phi a (z_i - z_0)^2 / 2
(zero here: z_i < z_0), Delta Q2 = dv phi (0 - z_i), measured Delta Q = Q_b - Q_m,
errors in percent of Q_b; the predictive model's Delta Q equals
predictive_model.yaml's for the same theta and N_l.

usage: check_additional_transport.py BEDLOAD WORKFLOW_DIR"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

PHI, A, Z_0, DV, H = 0.6, 40.0, -5e-3, 0.03, 1e-4


def write_run(folder, summary, z, phi, vx):
    folder.mkdir()
    (folder / "summary.json").write_text(json.dumps(summary))
    with h5py.File(folder / "profiles.h5", "w") as f:
        for name, values in (("z", z), ("phi", phi), ("vx", vx)):
            f[f"/profiles/{name}"] = values


def main():
    bedload, workflows = sys.argv[1], Path(sys.argv[2])
    z = -0.02 + (np.arange(300) + 0.5) * H
    phi = np.where(z < 0, PHI, 0.0)
    reference_v = np.where(z > Z_0, A * (z - Z_0), 0.0)
    z_i = -6e-3
    mixture_v = np.where(z > z_i, reference_v + DV, reference_v)
    scene = {"theta": 0.45, "d_small": 3e-3, "d_large": 6e-3, "n_large_layers": 1.0, "z_i": z_i}
    q_reference = float(np.sum(phi * reference_v) * H)
    q_mixture = q_reference + DV * PHI * (-z_i)
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        write_run(folder / "mixture", {**scene, "qs": q_mixture, "dsurf_bar": 1.0}, z, phi, mixture_v)
        write_run(folder / "reference", {**scene, "qs": q_reference}, z, phi, reference_v)
        subprocess.run([bedload, "run", str(workflows / "additional_transport.yaml"), "--set",
                        f"mixture_run={folder / 'mixture'}", "--set", f"reference_run={folder / 'reference'}",
                        "--out", str(folder / "compare")], check=True, capture_output=True)
        result = json.loads((folder / "compare" / "summary.json").read_text())
        subprocess.run([bedload, "run", str(workflows / "predictive_model.yaml"), "--set", "n_large_layers=1",
                        "--out", str(folder / "model")], check=True, capture_output=True)
        model = json.loads((folder / "model" / "summary.json").read_text())
    expected = {"delta_v_measured": DV, "delta_q1_profiles": 0.0, "delta_q2_profiles": DV * PHI * (-z_i),
                "delta_q_measured": q_mixture - q_reference, "delta_q_model": model["delta_q"],
                "error_profiles_percent": 0.0,
                "error_model_percent": 100 * (model["delta_q"] - (q_mixture - q_reference)) / q_mixture}
    problems = [f"{key}: {result[key]:.10g}, expected {value:.10g}" for key, value in expected.items()
                if abs(result[key] - value) > 1e-9 * max(1.0, abs(value))]
    print(json.dumps({key: result[key] for key in expected}, indent=1))
    if problems:
        raise SystemExit("\n".join(problems))


main()
