#!/usr/bin/python3
"""Slow check: the paper's monodisperse scene (workflows/monodisperse_reference.yaml,
30 d_s x 30 d_s, all grains 6 mm, H = 8.5 d_l) at theta = 0.45 for 40 s, the
last 10 s averaged. Q_s* must stay in 1.0 .. 2.5 (the Wong & Parker /
Meyer-Peter & Mueller band at this theta, 1.0 .. 2.05, and YADE's 1.91-1.93
on the same beds at the paper's phi_max), and the bed must rest on its rough bottom: the lowest layer of
grains slower than 1 % of the surface velocity. On the former bottom of 3 mm
spheres the bed ordered into layers and slid from ~12 s on, Q_s* climbing to
11 by 30 s (a 15 s run did not see it). A sound run raises no warning
(layering, basal slip, swelling, grains that never move, an average inside
the transient). Prints Q_s*, the bed-structure diagnostics and the wall time.

usage: check_monodisperse.py BEDLOAD WORKFLOW"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

THETA, SPINUP, AVERAGE = 0.45, 30.0, 10.0
QS_BAND, SLIP_LIMIT = (1.0, 2.5), 0.01


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "run"
        subprocess.run([bedload, "run", workflow, "--set", f"theta={THETA}", "--set", f"spinup_time={SPINUP}", "--set",
                        f"average_time={AVERAGE}", "--threads", "2", "--out", str(out)],
                       check=True, capture_output=True)
        summary = json.loads((out / "summary.json").read_text())
    qs_star, slip = summary["qs_star"], summary["basal_slip_ratio"]
    print(f"theta {THETA}, {SPINUP:g}-{SPINUP + AVERAGE:g} s: Q_s* = {qs_star:.3f} +- {summary['qs_star_stderr']:.3f} "
          f"(band {QS_BAND[0]} .. {QS_BAND[1]}), basal slip {100 * slip:.3g} % of the surface velocity "
          f"{summary['surface_velocity']:.3g} m/s, layering order {summary['layering_order']:.3f}, theta_reynolds "
          f"{summary['theta_reynolds']:.3f}, median height rose {summary['median_rise'] / 6e-3:+.3f} d_l, "
          f"{summary['wall_seconds']:.0f} s wall")
    problems = []
    if not QS_BAND[0] <= qs_star <= QS_BAND[1]:
        problems.append(f"Q_s* = {qs_star:.3f} is outside {QS_BAND}")
    if not abs(slip) < SLIP_LIMIT:
        problems.append(f"the lowest layer moves at {100 * slip:.3g} % of the surface velocity (limit 1 %)")
    problems += [f"warning: {warning}" for warning in summary.get("warnings", [])]
    if problems:
        raise SystemExit("; ".join(problems))


main()
