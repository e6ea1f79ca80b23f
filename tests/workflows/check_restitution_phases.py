#!/usr/bin/python3
"""Restitution at the shipped step, over impact phases: binary_collision.yaml
at dt = 0.2 t_c (the step of every shipped bedload scene), the first touching
overlap swept over one step's travel by `pair.initial_gap` (20 phases), for
each partner and e_n in {0.3, 0.5, 0.8}. The mean measured restitution must be
within 1 % of e_n. The spread over the phases (at e_n = 0.5 about 0.44-0.56)
is printed, not bounded: a collision of five steps restitutes by where its
first step falls.

It fails a perturbed model: with the continuous-time damping
(`contacts.damping_calibration=continuous`) the mean at e_n = 0.5 is 0.450,
10 % low, and the check asserts that this stays outside the 1 % bound.

usage: check_restitution_phases.py BEDLOAD WORKFLOW"""
import sys
import tempfile
from pathlib import Path

from check_binary_collision import run as run_collision

FRACTION = 0.2
PHASES = 20
IMPACT_VELOCITY = 0.5  # the workflow's default (m/s)


def run(bedload, workflow, out, settings):
    return run_collision(bedload, workflow, out, [f"dem.time_step_fraction={FRACTION}"] + settings)


def phase_sweep(bedload, workflow, folder, settings):
    """The measured e_n of PHASES collisions whose first overlap spreads over one step's travel."""
    dt = run(bedload, workflow, folder / "step", settings)["dt"]
    measured = []
    for k in range(PHASES):
        gap = (k + 0.5) / PHASES * IMPACT_VELOCITY * dt
        summary = run(bedload, workflow, folder / f"phase_{k}", settings + [f"pair.initial_gap={gap}"])
        measured.append(summary["measured_restitution"])
    return measured


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    failures = []
    with tempfile.TemporaryDirectory() as folder:
        for partner in ["sphere", "fixed_sphere", "wall"]:
            for e in [0.3, 0.5, 0.8]:
                values = phase_sweep(bedload, workflow, Path(folder) / f"{partner}_{e}",
                                     [f"restitution={e}", f"pair.partner={partner}"])
                mean = sum(values) / len(values)
                print(f"{partner:13s} e = {e}: mean {mean:.4f} over {PHASES} phases, from {min(values):.4f} "
                      f"to {max(values):.4f}")
                if not abs(mean - e) <= 0.01 * e:
                    failures.append(f"{partner}, e = {e}: mean {mean:.4f} over the phases, not within 1 %")
        continuous = phase_sweep(bedload, workflow, Path(folder) / "continuous",
                                 ["restitution=0.5", "contacts.damping_calibration=continuous"])
        mean = sum(continuous) / len(continuous)
        print(f"continuous-time damping, e = 0.5: mean {mean:.4f}")
        if abs(mean - 0.5) <= 0.01 * 0.5:
            failures.append(f"the continuous-time damping gives a mean of {mean:.4f}: the check would not see the "
                            "step's bias")
    if failures:
        raise SystemExit("\n".join(failures))


main()
