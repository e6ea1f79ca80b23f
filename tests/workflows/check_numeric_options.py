#!/usr/bin/python3
"""Numeric options of `bedload run` are refused unless finite and above 0:
--until, --checkpoint-every and --max-memory with nan, inf, -inf, 0, a
negative number or a number with trailing text exit 2 before anything runs,
naming the option, what it is and the value, in one short line (no
309-digit range), and leave no run folder. Before this check, `--until nan`
ran 0 steps and reported completed, `--checkpoint-every nan` checkpointed every
step and `--max-memory nan` let any scene through.

usage: check_numeric_options.py BEDLOAD WORKFLOW_DIR"""
import subprocess
import sys
import tempfile
from pathlib import Path

OPTIONS = {"--until": "a simulated time in s", "--checkpoint-every": "a simulated time in s",
           "--max-memory": "a memory in GB"}
VALUES = ["nan", "inf", "-inf", "0", "-1", "1e-3x"]


def main():
    bedload, workflow = sys.argv[1], Path(sys.argv[2]) / "quickstart.yaml"
    failures = []
    with tempfile.TemporaryDirectory() as folder:
        for option, what in OPTIONS.items():
            for value in VALUES:
                out = Path(folder) / f"{option.strip('-')}_{value}"
                try:
                    result = subprocess.run([bedload, "run", str(workflow), option, value, "--out", str(out)],
                                            capture_output=True, text=True, timeout=60)
                except subprocess.TimeoutExpired:
                    failures.append(f"{option} {value}: still running after 60 s")
                    continue
                message = (result.stdout + result.stderr).strip().splitlines()
                first = message[0] if message else ""
                expected = f"{option}: expected {what}, a finite number > 0, got '{value}'"
                if result.returncode != 2 or first != expected or out.exists():
                    failures.append(f"{option} {value}: exit {result.returncode}, {first[:200]!r}, "
                                    f"run folder {'made' if out.exists() else 'not made'}")
    print(f"{len(OPTIONS) * len(VALUES) - len(failures)} passed, {len(failures)} failed")
    if failures:
        raise SystemExit("\n".join(failures))


main()
