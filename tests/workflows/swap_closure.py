#!/usr/bin/python3
"""Swapping a component without recompiling: the settling-sphere workflow run
twice through the real program and plugin libraries, once with the Dallavalle
closure and once with `drag.type` changed to `stokes` in the YAML. Each run
must reach its own closed-form terminal velocity (1e-9 relative); the two
results must differ.
Usage: swap_closure.py BEDLOAD WORKFLOW
"""
import json
import math
import pathlib
import subprocess
import sys
import tempfile

RHO_P, RHO_F, NU, G, D = 2500.0, 1000.0, 1.0e-6, 9.81, 1.0e-4


def dallavalle(a=0.4, b=24.4):
    linear, constant = b * NU / D, 4.0 / 3.0 * (RHO_P / RHO_F - 1.0) * G * D
    return (-linear + math.sqrt(linear * linear + 4.0 * a * constant)) / (2.0 * a)


def stokes():
    return (RHO_P - RHO_F) * G * D * D / (18.0 * RHO_F * NU)


def run(bedload, workflow, out):
    subprocess.run([bedload, "run", str(workflow), "--set", f"diameter={D}", "--set", "end_time=0.05",
                    "--out", str(out)], check=True, capture_output=True)
    return json.loads((out / "summary.json").read_text())


def main():
    bedload, workflow = sys.argv[1], pathlib.Path(sys.argv[2])
    text = workflow.read_text()
    original = "type: dallavalle_richardson_zaki\n    params: {a: 0.4, b: 24.4, hindrance_exponent: 3.1}"
    assert original in text, "the workflow's drag component changed; update this test"
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        swapped = tmp / "settling_stokes.yaml"
        swapped.write_text(text.replace(original, "type: stokes"))
        results = {"dallavalle": (run(bedload, workflow, tmp / "a"), dallavalle()),
                   "stokes": (run(bedload, swapped, tmp / "b"), stokes())}
        for name, (summary, expected) in results.items():
            measured = summary["settling_velocity"]
            ok = abs(measured - expected) <= 1e-9 * expected
            failures += not ok
            print(f"{name}: settling velocity {measured:.9g} m/s, closed form {expected:.9g} m/s: {'ok' if ok else 'WRONG'}")
        a, b = (results[k][0]["settling_velocity"] for k in results)
        if abs(a - b) < 1e-3 * a:
            failures += 1
            print("the two closures gave the same result: the swap did not take effect")
    print(f"swap closure: {2 - min(failures, 2)} passed, {min(failures, 2)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
