#!/usr/bin/python3
"""Slow check: the paper's monodisperse scene (workflows/monodisperse_reference.yaml,
30 d_s x 30 d_s, all grains 6 mm, H = 8.5 d_l) at theta = 0.45, 5 s of spin-up
then 10 s of averaging, must transport Q_s* within a factor 2 of the band of
the empirical laws at that theta: Wong & Parker 3.97 (theta - 0.0495)^1.5 = 1.0
and Meyer-Peter & Mueller 8 (theta - 0.047)^1.5 = 2.05, i.e. 0.5 <= Q_s* <= 4.1.
A bed that does not move (Q_s* ~ 0) or a sheet flow of the whole bed fails.
Prints Q_s* with its block-averaged error, theta_reynolds and the wall time.

usage: check_monodisperse.py BEDLOAD WORKFLOW"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

THETA = 0.45


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "run"
        subprocess.run([bedload, "run", workflow, "--set", f"theta={THETA}", "--set", "spinup_time=5", "--set",
                        "average_time=10", "--threads", "2", "--out", str(out)],
                       check=True, capture_output=True)
        summary = json.loads((out / "summary.json").read_text())
    wong_parker = 3.97 * (THETA - 0.0495) ** 1.5
    meyer_peter = 8.0 * (THETA - 0.047) ** 1.5
    qs_star = summary["qs_star"]
    print(f"theta {THETA}: Q_s* = {qs_star:.3f} +- {summary['qs_star_stderr']:.3f} (band {wong_parker:.2f} .. "
          f"{meyer_peter:.2f}), theta_reynolds {summary['theta_reynolds']:.3f}, {summary['n_particles']} grains, "
          f"{summary['wall_seconds']:.0f} s wall")
    if not 0.5 * wong_parker <= qs_star <= 2.0 * meyer_peter:
        raise SystemExit(f"Q_s* = {qs_star:.3f} is outside [{0.5 * wong_parker:.2f}, {2 * meyer_peter:.2f}]")


main()
