#!/usr/bin/python3
"""`bedload campaign` on workflows/campaign_quick.yaml (two theta at N_l = 2, two
size ratios, and their references), shortened to 0.15 s a case with --set:
- every case completes and the table has a row per mixture; tools/plot_campaign draws it;
- with MPI (MPIEXEC given): `mpirun -n 2` gives the same table, byte for byte
  but for the cost columns (core_hours*, which time this machine);
  the MPI job stopped (SIGTERM to mpirun, as scancel does) once a case has
  completed, then launched again, runs only the unfinished cases, continues the
  interrupted ones from their checkpoints and gives the same table (without
  MPI the same with the campaign on one machine);
- with references that fail (campaigns/tiny_failing_reference.yaml) the mixtures
  still run and their rows say failed, naming the reference and its cause;
- `--emit-slurm DIR` writes scripts that pass `bash -n`, one array task per case,
  and task 0 run by hand (SLURM_ARRAY_TASK_ID=0) gives the campaign's results
  for that case; `--collect` rebuilds the same table from the case folders;
- `size_ratio.box_length` gives every size-ratio case and its reference the same
  box in metres (domain_length = box_length / d_small, the grid's cases keep
  theirs), and a misspelled key of `size_ratio`, one given twice, or a `grid:` key other than
  theta and n_large_layers (which would be dropped), is refused at its line;
- `bedload check` on the campaign file checks every case's workflow (a bad
  value is named with its case);
- `--estimate` prints a line per run to do and the total, from the built-in
  figures before the campaign, and after it no run to do, its finished runs
  measured; the table records each case's core-hours.

usage: check_campaign.py BEDLOAD WORKFLOW_DIR CAMPAIGN_DIR [MPIEXEC]"""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[2] / "tools"


SHORT = ["--set", "spinup_time=0.05", "--set", "average_time=0.1"]
BEDS = tempfile.mkdtemp(prefix="bedload_campaign_beds_")  # one bed cache for the three campaigns (absolute path)
SHARED_BEDS = ["--set", f"bed.cache_folder={BEDS}"]


def results(table):
    """The rows of a campaign table (its text or its file) less the cost columns, which time this machine."""
    text = table.read_text() if isinstance(table, Path) else table
    rows = list(csv.reader(text.splitlines()))
    kept = [k for k, name in enumerate(rows[0]) if not name.startswith("core_hours")] if rows else []
    return [[row[k] for k in kept] for row in rows]


def launcher(mpiexec):
    """The command before `bedload`: two MPI ranks of one thread, or nothing (one process of two threads)."""
    if not mpiexec:
        return [], ["--threads", "2"]
    as_root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    return [mpiexec, "-n", "2", "--oversubscribe", *as_root], ["--threads", "1"]


def campaign(bedload, spec, out, settings=(), mpiexec=None):
    before, threads = launcher(mpiexec)
    started = time.monotonic()
    result = subprocess.run([*before, bedload, "campaign", str(spec), "--out", str(out), *threads, *settings],
                            capture_output=True, text=True)
    print(f"campaign {spec.name} {'on 2 MPI ranks' if mpiexec else 'on one machine'}: exit {result.returncode}, "
          f"{time.monotonic() - started:.1f} s wall")
    return result.returncode, result.stdout + result.stderr


def stop_after_first_case(bedload, spec, out, mpiexec=None):
    """Starts the campaign, stops it (SIGTERM) once a case has completed; the case's name and the exit code."""
    before, threads = launcher(mpiexec)
    process = subprocess.Popen([*before, bedload, "campaign", str(spec), "--out", str(out), *threads, *SHORT,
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


def check_resume(bedload, spec, folder, table, mpiexec, problems):
    """Stops the campaign after its first completed case, launches it again: only the rest runs, the same table."""
    stopped = Path(folder) / "stopped"
    first_completed, code = stop_after_first_case(bedload, spec, stopped, mpiexec)
    code_again, log = campaign(bedload, spec, stopped, SHORT + SHARED_BEDS, mpiexec)
    done_before = re.search(r"(\d+) finished already, (\d+) to run", log)
    resumed = re.findall(r"case (\S+): resumed from its checkpoint", log)
    print(f"stopped after {first_completed} (exit {code}); the relaunch: "
          f"{done_before.group(0) if done_before else log}; resumed from checkpoints: {resumed}")
    if code == 0 or not done_before or not 1 <= int(done_before.group(1)) < 8 or f"case {first_completed}: started" in log:
        problems.append(f"the relaunch did not run exactly the unfinished cases:\n{log}")
    restarted = [name for name in resumed
                 if "restarted_at_step" in json.loads((stopped / "cases" / name / "summary.json").read_text())]
    if not resumed or restarted != resumed:
        problems.append(f"no interrupted case continued from its checkpoint (resumed {resumed}, restarted {restarted})")
    if code_again != 0 or results(stopped / "campaign.csv") != results(table):
        problems.append("the stopped and relaunched campaign gives another table than the uninterrupted one")


def check_slurm(bedload, spec, out, folder, table, problems):
    """The emitted job array: valid bash, one task per case, task 0 reproduces its case; --collect the table."""
    slurm = Path(folder) / "slurm"
    array_out = Path(folder) / "array"
    emitted = subprocess.run([bedload, "campaign", str(spec), "--out", str(array_out), "--emit-slurm", str(slurm),
                              *SHORT, *SHARED_BEDS], capture_output=True, text=True)
    script = (slurm / "campaign.slurm").read_text() if emitted.returncode == 0 else ""
    cases = sorted(path.name for path in (out / "cases").iterdir() if path.is_dir() and path.name != "bed_cache")
    tasks = re.findall(r"^  (\d+)\) name='([^']+)'", script, re.MULTILINE)
    print(f"emit-slurm: exit {emitted.returncode}, {len(tasks)} tasks, {script.count('--array=0-7')} array line")
    if emitted.returncode != 0 or sorted(name for _, name in tasks) != cases or "#SBATCH --array=0-7" not in script:
        problems.append(f"the job array does not list one task per case {cases}: {tasks}\n{emitted.stderr}")
    for name in ("campaign.slurm", "collect.slurm", "submit.sh"):
        syntax = subprocess.run(["bash", "-n", str(slurm / name)], capture_output=True, text=True)
        if syntax.returncode != 0:
            problems.append(f"bash -n {name}: {syntax.stderr}")
    if not tasks:
        return
    environment = dict(os.environ, SLURM_ARRAY_TASK_ID="0")
    task = subprocess.run(["bash", str(slurm / "campaign.slurm")], env=environment, capture_output=True, text=True)
    again = subprocess.run(["bash", str(slurm / "campaign.slurm")], env=environment, capture_output=True, text=True)
    name = tasks[0][1]
    keys = ("qs_star", "qs_star_stderr", "dsurf_bar", "theta_reynolds", "steps")
    mine = json.loads((array_out / "cases" / name / "summary.json").read_text()) if task.returncode == 0 else {}
    theirs = json.loads((out / "cases" / name / "summary.json").read_text())
    print(f"task 0 ({name}): exit {task.returncode}, {[mine.get(key) for key in keys]}; "
          f"again: {again.stdout.strip()}")
    if task.returncode != 0 or any(mine.get(key) != theirs[key] for key in keys):
        problems.append(f"array task 0 differs from the campaign's case {name}: {task.stderr}")
    if again.returncode != 0 or "nothing to resume" not in again.stdout:
        problems.append(f"a second run of a finished task did not leave it alone: {again.stdout}{again.stderr}")
    collected = Path(folder) / "collected"
    shutil.copytree(out / "cases", collected / "cases", symlinks=True)
    code = subprocess.run([bedload, "campaign", str(spec), "--out", str(collected), "--collect"],
                          capture_output=True, text=True).returncode
    if code != 0 or results(collected / "campaign.csv") != results(table):
        problems.append(f"--collect (exit {code}) gives another table than the campaign")


def check_box_length(bedload, spec, folder, problems):
    """The size-ratio cases' box fixed in metres (read from the emitted case workflows; nothing runs)."""
    text = spec.read_text().replace("  d_small: [4.0e-3, 3.5e-3]", "  d_small: [4.0e-3, 3.5e-3]\n  box_length: 0.027")
    fixed = Path(folder) / "box_length.yaml"
    fixed.write_text(text.replace("workflow: quickstart.yaml", f"workflow: {spec.parent / 'quickstart.yaml'}"))
    slurm = Path(folder) / "box_slurm"
    emitted = subprocess.run([bedload, "campaign", str(fixed), "--out", str(Path(folder) / "box"), "--emit-slurm",
                              str(slurm)], capture_output=True, text=True)
    lengths, expected = {}, {}  # domain_length (in small diameters) of each case, and what it should be
    for case in sorted((slurm / "cases").glob("*.yaml")) if emitted.returncode == 0 else []:
        text = case.read_text()
        lengths[case.stem] = float(re.search(r"domain_length: \{default: ([0-9.e+-]+)", text).group(1))
        d_small = re.search(r"d_small: \{default: ([0-9.e+-]+)", text)
        expected[case.stem] = 0.027 / float(d_small.group(1)) if d_small else 9.0  # the grid's: the campaign's set
    print("domain_length with size_ratio.box_length 0.027 m:", lengths)
    if len(lengths) != 8 or any(abs(lengths[name] - expected[name]) > 1e-12 * expected[name] for name in lengths):
        problems.append(f"size_ratio.box_length: domain_length {lengths}, expected {expected}\n{emitted.stderr}")
    base = fixed.read_text()
    for name, text, expected, what in (
            ("box_misspelled", base.replace("box_length", "box_lenght"),
             "size_ratio.box_lenght: unknown key (did you mean 'box_length'?)", "a misspelled size_ratio key"),
            ("box_twice", base.replace("  box_length:", "  box_length: 0.03\n  box_length:", 1),
             "size_ratio.box_length: the key is given twice", "a size_ratio key given twice"),
            ("grid_other_key", base.replace("grid:\n", "grid:\n  drag_constant: [0.4, 0.44]\n", 1),
             "grid.drag_constant: the grid sweeps theta and n_large_layers only", "a grid key other than theta and N_l")):
        refused_file = Path(folder) / f"{name}.yaml"
        refused_file.write_text(text)
        refused = subprocess.run([bedload, "campaign", str(refused_file), "--emit-slurm", str(Path(folder) / "never")],
                                 capture_output=True, text=True)
        if refused.returncode != 2 or expected not in refused.stderr:
            problems.append(f"{what}: exit {refused.returncode}\n{refused.stderr}")


def estimate(bedload, spec, out, settings):
    result = subprocess.run([bedload, "campaign", str(spec), "--out", str(out), "--estimate", "--threads", "2",
                             *settings], capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def check_estimate_before(bedload, spec, out, problems):
    code, text = estimate(bedload, spec, out, SHORT + SHARED_BEDS)
    print(text.splitlines()[-1] if text else "(no estimate)")
    runs = re.search(r"(\d+) runs \(0 finished, (\d+) to do\)", text)
    if code != 0 or not runs or runs[1] != runs[2] or "built-in figures" not in text or "core-hours" not in text \
            or len(re.findall(r"^\S+ +\d+ +[0-9.e+]+ +[0-9.e+-]+$", text, re.M)) != int(runs[1]):
        problems.append(f"--estimate before the campaign: exit {code}\n{text}")


def check_campaign_check(bedload, spec, problems):
    """`bedload check` on a campaign file checks every case's workflow: valid as shipped, a bad value named."""
    good = subprocess.run([bedload, "check", str(spec)], capture_output=True, text=True)
    if good.returncode != 0 or "valid campaign: 8 cases" not in good.stdout:
        problems.append(f"bedload check {spec.name}: exit {good.returncode}\n{good.stdout[-800:]}{good.stderr[-800:]}")
    bad = subprocess.run([bedload, "check", str(spec), "--set", "n_cells=0"], capture_output=True, text=True)
    if bad.returncode != 2 or "components.fluid.params.n_cells: case " not in bad.stderr:
        problems.append(f"bedload check {spec.name} --set n_cells=0: exit {bad.returncode}\n{bad.stderr[-800:]}")


def check_estimate_after(bedload, spec, out, rows, problems):
    code, text = estimate(bedload, spec, out, SHORT + SHARED_BEDS)
    if code != 0 or "finished, 0 to do" not in text or "finished run(s) of this build" not in text:
        problems.append(f"--estimate after the campaign: exit {code}\n{text}")
    if any(not row["core_hours"] or float(row["core_hours"]) <= 0.0 for row in rows):
        problems.append(f"the table's core_hours: {[row['core_hours'] for row in rows]}")


def main():
    bedload, workflows, campaigns = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    mpiexec = sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] else None
    spec = workflows / "campaign_quick.yaml"
    problems = []
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "quick"
        check_campaign_check(bedload, spec, problems)
        check_estimate_before(bedload, spec, out, problems)
        code, log = campaign(bedload, spec, out, SHORT + SHARED_BEDS)
        table = (out / "campaign.csv").read_text()
        rows = list(csv.DictReader(table.splitlines()))
        print(table)
        if code != 0 or [row["status"] for row in rows] != ["completed"] * 4:
            problems.append(f"first call: exit {code}, statuses {[row['status'] for row in rows]}\n{log}")
        check_estimate_after(bedload, spec, out, rows, problems)
        plots = subprocess.run([sys.executable, str(TOOLS / "plot_campaign"), str(out)], capture_output=True, text=True)
        if plots.returncode != 0 or not (out / "plots" / "size_ratio.png").exists():
            problems.append(f"plot_campaign failed: {plots.stderr}")
        if mpiexec:
            code, log = campaign(bedload, spec, Path(folder) / "mpi", SHORT + SHARED_BEDS, mpiexec)
            if code != 0 or results(Path(folder) / "mpi" / "campaign.csv") != results(table):
                problems.append(f"mpirun -n 2 (exit {code}) gives another table than the campaign on one machine\n{log}")
        check_resume(bedload, spec, folder, table, mpiexec, problems)
        check_slurm(bedload, spec, out, folder, table, problems)
        check_box_length(bedload, spec, folder, problems)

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
