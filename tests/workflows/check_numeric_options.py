#!/usr/bin/python3
"""Numeric options of `bedload run` are refused unless finite and above 0:
--until, --checkpoint-every and --max-memory with nan, inf, -inf, 0, a
negative number or a number with trailing text exit 2 before anything runs,
naming the option, what it is and the value, in one short line (no
309-digit range), and leave no run folder. Before this check, `--until nan`
ran 0 steps and reported completed, `--checkpoint-every nan` checkpointed every
step and `--max-memory nan` let any scene through. A run whose step count
would pass 1e15 (`--until 1e14`, `--set average_time=1e15`) is refused with
exit 2 at the option or at run.end_time, naming the step count; before, the
count overflowed and `check` printed a negative duration.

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
        for arguments, where in ((["--until", "1e14"], "<command line>:1:1: --until: t = 1e+14 s"),
                                 (["--set", "average_time=1e15"], "run.end_time: t = 1e+15 s")):
            out = Path(folder) / "too_many_steps"
            result = subprocess.run([bedload, "run", str(workflow), *arguments, "--out", str(out)],
                                    capture_output=True, text=True, timeout=60)
            text = result.stdout + result.stderr
            if result.returncode != 2 or where not in text or "more than the 1e+15" not in text or out.exists():
                failures.append(f"{' '.join(arguments)}: exit {result.returncode}, {text[-300:]!r}")
    print(f"{len(OPTIONS) * len(VALUES) + 2 - len(failures)} passed, {len(failures)} failed")
    if failures:
        raise SystemExit("\n".join(failures))


main()
