#!/usr/bin/python3
"""The scene's constants are declared once, in the workflow's `physics:` block.

- A component's own copy of a constant the block states is refused before the
  run (exit 2) naming the block's declaration: `--set forces.slope=0.2` and
  `--set bed.density=2650` on the bidisperse workflow; `--set physics.slop`
  is refused with "did you mean".
- A component listing a constant under `own_physics` may set its own value;
  a name there that is not one of the type's scene constants is refused.
- Components that mirror a constant without a block must agree: the coupled
  bed with the block removed and the drag stage at another slope is refused,
  naming both components.
- A changed slope and grain density reach every stage: a short quickstart run
  with --set slope=0.15 --set grain_density=2650 states them in every
  component of the resolved workflow (density_ratio 2.65 in transport_rate),
  and its summary has h_w = theta (rho_p / rho_f - 1) d_l / sin(a) and
  Q_s* = Q_s / sqrt((rho_p / rho_f - 1) g d_l^3) to 1e-9 (a stage that kept
  slope 0.1 or density 2500 fails by 50 % or 10 %).

usage: check_physics.py BEDLOAD WORKFLOW_DIR"""
import json
import math
import pathlib
import subprocess
import sys
import tempfile

bedload, workflows = sys.argv[1], pathlib.Path(sys.argv[2])
failures = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def check(workflow, *settings):
    arguments = [bedload, "check", str(workflow)] + [a for s in settings for a in ("--set", s)]
    result = subprocess.run(arguments, capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


bidisperse = workflows / "bidisperse_bedload.yaml"
for setting, constant in [("forces.slope=0.2", "slope"), ("bed.density=2650", "grain_density")]:
    code, text = check(bidisperse, setting)
    expect(code == 2 and f"declared once in physics.{constant} at" in text and "own_physics" in text,
           f"--set {setting} is refused, naming physics.{constant}")
code, text = check(bidisperse, "physics.slop=0.2")
expect(code == 2 and "did you mean 'slope'" in text, "--set physics.slop is refused with a suggestion")

with tempfile.TemporaryDirectory() as folder:
    folder = pathlib.Path(folder)
    coupled = (workflows / "coupled_bed.yaml").read_text()
    lines = [line for line in coupled.splitlines() if not line.startswith("physics:")]
    broken = "\n".join(lines).replace("params: {drag: drag}", "params: {drag: drag, slope: 0.2}")
    (folder / "disagree.yaml").write_text(broken)
    code, text = check(folder / "disagree.yaml")
    expect(code == 2 and "components.forces.params.slope: = 0.2" in text and "disagree on the scene constant slope"
           in text, "components that disagree on the slope without a physics block are refused, naming both")

    own = coupled.replace("params: {drag: drag}", "own_physics: [slope]\n    params: {drag: drag, slope: 0.2}")
    (folder / "own.yaml").write_text(own)
    code, text = check(folder / "own.yaml")
    expect(code == 0, "a component that lists slope under own_physics may set its own")
    (folder / "own_typo.yaml").write_text(own.replace("own_physics: [slope]", "own_physics: [slop]"))
    code, text = check(folder / "own_typo.yaml")
    expect(code == 2 and "'slop' is not a scene constant of fluid_forces" in text and "did you mean 'slope'" in text,
           "own_physics naming no scene constant of the type is refused with a suggestion")

    out = folder / "run"
    subprocess.run([bedload, "run", str(workflows / "quickstart.yaml"), "--out", str(out), "--until", "0.02",
                    "--threads", "1", "--set", "slope=0.15", "--set", "grain_density=2650", "--set", "spinup_time=0.005"],
                   check=True, capture_output=True)
    resolved = json.loads((out / "resolved_workflow.json").read_text())
    params = {name: component["params"] for name, component in resolved["components"].items()}
    slopes = {name: p["slope"] for name, p in params.items() if "slope" in p}
    expect(set(slopes) >= {"bed", "forces", "dem", "fluid"} and set(slopes.values()) == {0.15},
           f"every stage reads slope 0.15 ({slopes})")
    expect(params["bed"]["density"] == 2650.0 and abs(params["transport"]["density_ratio"] - 2.65) < 1e-12,
           "the bed has rho_p 2650 and transport_rate rho_p / rho_f 2.65")
    summary = json.loads((out / "summary.json").read_text())
    s, d, g, theta = 2.65, summary["d_large"], 9.81, summary["theta"]
    h_w = theta * (s - 1.0) * d / math.sin(math.atan(0.15))
    expect(abs(summary["h_w"] - h_w) <= 1e-9 * h_w, f"h_w {summary['h_w']:.9g} m = theta (s - 1) d / sin(a) {h_w:.9g}")
    qs_scale = math.sqrt((s - 1.0) * g * d**3)
    expect(summary["qs"] != 0.0 and abs(summary["qs_star"] - summary["qs"] / qs_scale) <= 1e-9 * abs(summary["qs_star"]),
           f"Q_s* {summary['qs_star']:.6g} = Q_s / sqrt((s - 1) g d^3)")

print(f"physics block: {len(failures)} failed")
sys.exit(1 if failures else 0)
