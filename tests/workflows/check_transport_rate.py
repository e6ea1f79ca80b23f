#!/usr/bin/python3
"""Q_s of the coupled_bed workflow (transport_rate, the mean of its series from
average_start on) must equal the integral of the time-averaged per-class
transport profiles sum_c integral q_s,c dz of profiles.h5 to rounding (1e-12),
and Q_s* must be Q_s / sqrt((rho_p/rho_f - 1) g d_l^3); tools/plot_profiles draws
the run's figures.

usage: check_transport_rate.py BEDLOAD WORKFLOW"""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "run"
        subprocess.run([bedload, "run", workflow, "--set", "end_time=0.6", "--set", "average_start=0.2", "--out",
                        str(out)], check=True, capture_output=True)
        summary = json.loads((out / "summary.json").read_text())
        plots = subprocess.run([sys.executable, str(Path(__file__).resolve().parents[2] / "tools" / "plot_profiles"),
                                str(out)], capture_output=True, text=True)
        if plots.returncode != 0 or not (out / "plots" / "friction.png").exists():
            raise SystemExit(f"plot_profiles failed: {plots.stderr}")
        with h5py.File(out / "profiles.h5", "r") as f:
            z = f["/profiles/z"][:]
            profile_rate = sum(f["/profiles/" + name][:].sum() for name in f["/profiles"] if name.startswith("qs_"))
            profile_rate *= z[1] - z[0]
            series_rate = f["/series/qs"][:]
    print(f"Q_s from profiles {profile_rate:.15g}, from the series {summary['qs']:.15g} m^2/s "
          f"({len(series_rate)} samples), Q_s* {summary['qs_star']:.4g} +- {summary['qs_star_stderr']:.2g}")
    problems = []
    if not abs(profile_rate - summary["qs"]) <= 1e-12 * abs(summary["qs"]):
        problems.append("Q_s of the profiles and of the series differ")
    scale = math.sqrt(1.5 * 9.81 * 6e-3**3)
    if not abs(summary["qs_star"] - summary["qs"] / scale) <= 1e-12 * abs(summary["qs_star"]):
        problems.append("Q_s* is not Q_s / sqrt((s - 1) g d^3)")
    if problems:
        raise SystemExit("\n".join(problems))


main()
