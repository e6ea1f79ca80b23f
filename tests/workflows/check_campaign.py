#!/usr/bin/python3
"""`bedload campaign` on workflows/campaign_quick.yaml (two theta at N_l = 2, two
size ratios, and their references), shortened to 0.15 s a case with --set: every case completes
and the table has a row per mixture; a second campaign stopped (SIGTERM) once
its first case has completed, then run again, runs only the unfinished cases
and gives the same table, byte for byte; with references that fail
(campaigns/tiny_failing_reference.yaml) the mixtures still run and their rows
say failed, naming the reference and its cause. tools/plot_campaign draws the
table's figures.

usage: check_campaign.py BEDLOAD WORKFLOW_DIR CAMPAIGN_DIR"""
import csv
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[2] / "tools"


SHORT = ["--set", "spinup_time=0.05", "--set", "average_time=0.1"]
BEDS = tempfile.mkdtemp(prefix="bedload_campaign_beds_")  # one bed cache for the three campaigns (absolute path)
SHARED_BEDS = ["--set", f"bed.cache_folder={BEDS}"]


def campaign(bedload, spec, out, settings=()):
    result = subprocess.run([bedload, "campaign", str(spec), "--out", str(out), "--threads", "2", *settings],
                            capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def stop_after_first_case(bedload, spec, out):
    """Starts the campaign, stops it (SIGTERM) once a case has completed; the case's name and the exit code."""
    process = subprocess.Popen([bedload, "campaign", str(spec), "--out", str(out), "--threads", "2", *SHORT,
                                *SHARED_BEDS],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    first = None
    for line in process.stdout:
        match = re.search(r"case (\S+): completed", line)
        if match:
            first = match.group(1)
            process.send_signal(signal.SIGTERM)
            break
    process.communicate()
    return first, process.returncode


def main():
    bedload, workflows, campaigns = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    problems = []
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "quick"
        code, log = campaign(bedload, workflows / "campaign_quick.yaml", out, SHORT + SHARED_BEDS)
        table = (out / "campaign.csv").read_text()
        rows = list(csv.DictReader(table.splitlines()))
        print(table)
        if code != 0 or [row["status"] for row in rows] != ["completed"] * 4:
            problems.append(f"first call: exit {code}, statuses {[row['status'] for row in rows]}\n{log}")
        plots = subprocess.run([sys.executable, str(TOOLS / "plot_campaign"), str(out)], capture_output=True, text=True)
        if plots.returncode != 0 or not (out / "plots" / "size_ratio.png").exists():
            problems.append(f"plot_campaign failed: {plots.stderr}")
        stopped = Path(folder) / "stopped"
        first_completed, code = stop_after_first_case(bedload, workflows / "campaign_quick.yaml", stopped)
        code_again, log = campaign(bedload, workflows / "campaign_quick.yaml", stopped, SHORT + SHARED_BEDS)
        done_before = re.search(r"(\d+) finished already, (\d+) to run", log)
        print(f"stopped after {first_completed} (exit {code}); the restart: {done_before.group(0) if done_before else log}")
        if code == 0 or not done_before or not 1 <= int(done_before.group(1)) < 8 or f"case {first_completed}: started" in log:
            problems.append(f"the restart did not run exactly the unfinished cases:\n{log}")
        if code_again != 0 or (stopped / "campaign.csv").read_text() != table:
            problems.append("the stopped and restarted campaign gives another table than the uninterrupted one")

        out = Path(folder) / "failing"
        code, log = campaign(bedload, campaigns / "tiny_failing_reference.yaml", out, SHARED_BEDS)
        rows = list(csv.DictReader((out / "campaign.csv").read_text().splitlines()))
        mixtures_done = all((out / "cases" / row["case"] / "summary.json").exists() for row in rows)
        if not rows or not mixtures_done or any(row["status"] != "failed" or "reference_theta" not in row["message"]
                                                or "overlap" not in row["message"] for row in rows):
            problems.append(f"failed references not recorded: {rows}\n{log}")
        else:
            print("failed case recorded as:", rows[0]["message"])
    shutil.rmtree(BEDS, ignore_errors=True)
    if problems:
        raise SystemExit("\n".join(problems))


main()
