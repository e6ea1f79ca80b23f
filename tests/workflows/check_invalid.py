#!/usr/bin/python3
"""Runs `bedload check` on every workflow of the bad-input corpus.

Each file states what it breaks and the diagnostic it must produce:
    # expect: LINE:COL: key.path: message   (prefixed with the file's path), or
    # expect: <command line>:1:1: --set ...  (as is)
    # contains: more text the output must hold (optional, repeatable)
    # args: --set NAME=VALUE ...              (optional)
Every case must exit with code 2 and must not crash.
Usage: check_invalid.py BEDLOAD CORPUS_DIR TEST_PLUGIN_DIR
"""
import os
import pathlib
import re
import subprocess
import sys


def header(text, key):
    return [m.group(1) for m in re.finditer(rf"^# {key}: (.*)$", text, re.M)]


def check(bedload, case, env):
    text = case.read_text()
    expects = header(text, "expect")
    if len(expects) != 1:
        return f"{case.name}: needs exactly one '# expect:' line"
    args = " ".join(header(text, "args")).split()
    result = subprocess.run([bedload, "check", str(case), *args], capture_output=True, text=True, env=env, timeout=60)
    output = result.stdout + result.stderr
    expected = expects[0] if expects[0].startswith("<") else f"{case}:{expects[0]}"
    problems = []
    if result.returncode != 2:
        problems.append(f"exit code {result.returncode}, expected 2")
    for wanted in [expected, *header(text, "contains")]:
        if wanted not in output:
            problems.append(f"missing: {wanted}")
    if re.search(r"terminate called|Segmentation|Aborted|internal error", output):
        problems.append("crashed")
    return f"{case.name}: " + "; ".join(problems) + f"\n--- output ---\n{output}" if problems else None


def main():
    bedload, corpus, plugin_dir = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
    env = dict(os.environ, BEDLOAD_PLUGIN_PATH=plugin_dir)
    cases = sorted(corpus.glob("*.yaml"))
    failures = [f for f in (check(bedload, case, env) for case in cases) if f]
    for failure in failures:
        print(failure)
    print(f"invalid corpus: {len(cases) - len(failures)} passed, {len(failures)} failed")
    return 1 if failures or len(cases) < 15 else 0


if __name__ == "__main__":
    sys.exit(main())
