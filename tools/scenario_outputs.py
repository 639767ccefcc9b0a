#!/usr/bin/env python3
"""Runs every scenario under scenarios/ (and the built-in job) and keeps what it printed.

  tools/scenario_outputs.py run GYROLAB OUTDIR [--jobs N]   run each scenario with --json
                                                            and --out, keep result.json (with
                                                            wall_time_s removed) and the record
  tools/scenario_outputs.py compare DIR_A DIR_B             exit 1 on any difference

Used to show that a refactoring leaves behaviour unchanged: every scenario's JSON and record
before and after must be identical apart from the wall time.
"""
import concurrent.futures
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
VOLATILE = {"wall_time_s"}


def strip(doc):
    if isinstance(doc, dict):
        return {k: strip(v) for k, v in doc.items() if k not in VOLATILE}
    if isinstance(doc, list):
        return [strip(v) for v in doc]
    return doc


def run_one(gyrolab, scenario, outdir):
    name = scenario.stem if scenario else "builtin"
    with tempfile.TemporaryDirectory() as tmp:
        args = [gyrolab, "run"] + ([str(scenario.relative_to(ROOT))] if scenario else []) + ["--json", "--out", tmp]
        proc = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
        target = outdir / name
        target.mkdir(parents=True, exist_ok=True)
        (target / "exit_code").write_text(f"{proc.returncode}\n")
        if proc.returncode != 0:
            (target / "stderr").write_text(proc.stderr)
            return name, proc.returncode
        doc = strip(json.loads(proc.stdout))
        doc.pop("scenario", None) if scenario is None else None
        (target / "result.json").write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
        for f in pathlib.Path(tmp).iterdir():
            if f.name != "result.json":
                shutil.copy(f, target / f.name)
    return name, 0


def run(gyrolab, outdir, jobs):
    outdir = pathlib.Path(outdir)
    scenarios = [None] + sorted((ROOT / "scenarios").rglob("*.toml"))
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for name, code in pool.map(lambda s: run_one(gyrolab, s, outdir), scenarios):
            print(f"{name}: exit {code}", flush=True)
    return 0


def compare(a, b):
    a, b = pathlib.Path(a), pathlib.Path(b)
    differ = 0
    names = sorted({p.name for p in a.iterdir()} | {p.name for p in b.iterdir()})
    for name in names:
        fa = {p.name for p in (a / name).iterdir()} if (a / name).exists() else set()
        fb = {p.name for p in (b / name).iterdir()} if (b / name).exists() else set()
        if fa != fb:
            print(f"{name}: files differ: {sorted(fa ^ fb)}")
            differ += 1
            continue
        for f in sorted(fa):
            if (a / name / f).read_bytes() != (b / name / f).read_bytes():
                print(f"{name}/{f}: differs")
                differ += 1
    print(f"{len(names)} scenarios compared, {differ} difference(s)")
    return 1 if differ else 0


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "run":
        jobs = int(sys.argv[5]) if len(sys.argv) > 5 and sys.argv[4] == "--jobs" else 2
        sys.exit(run(sys.argv[2], sys.argv[3], jobs))
    if len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    print(__doc__)
    sys.exit(2)
