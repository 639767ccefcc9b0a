#!/usr/bin/env python3
"""Checks `gyrolab run --print-scenario` on every shipped scenario: the printed scenario runs to
the same JSON (figures, notes, details; everything but the scenario path and the wall time) as
the original.

  tools/print_scenario_roundtrip.py GYROLAB OUTDIR [--jobs N]

OUTDIR is the output of `tools/scenario_outputs.py run GYROLAB OUTDIR` for the same binary: the
originals are read from there, so only the printed scenarios are run.
"""
import concurrent.futures
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
VOLATILE = {"wall_time_s", "scenario"}


def strip(doc):
    if isinstance(doc, dict):
        return {k: strip(v) for k, v in doc.items() if k not in VOLATILE}
    if isinstance(doc, list):
        return [strip(v) for v in doc]
    return doc


def check(gyrolab, scenario, outdir):
    name = scenario.stem if scenario else "builtin"
    original = outdir / name / "result.json"
    if not original.exists():
        return name, "no original output in " + str(outdir)
    args = [gyrolab, "run"] + ([str(scenario)] if scenario else []) + ["--print-scenario"]
    printed = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
    if printed.returncode != 0:
        return name, "print failed: " + printed.stderr.strip()
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / (name + ".toml")
        path.write_text(printed.stdout)
        run = subprocess.run([gyrolab, "run", str(path), "--json"], capture_output=True,
                             text=True, cwd=ROOT)
    if run.returncode != 0:
        return name, "printed scenario failed: " + run.stderr.strip()
    a = strip(json.loads(original.read_text()))
    b = strip(json.loads(run.stdout))
    return name, None if a == b else "different JSON"


def main(argv):
    gyrolab, outdir = argv[1], pathlib.Path(argv[2])
    jobs = int(argv[argv.index("--jobs") + 1]) if "--jobs" in argv else 1
    only = argv[argv.index("--only") + 1].split(",") if "--only" in argv else None
    scenarios = [None] + sorted((ROOT / "scenarios").rglob("*.toml"))
    if only:
        scenarios = [s for s in scenarios if (s.stem if s else "builtin") in only]
    failures = 0
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for name, problem in pool.map(lambda s: check(gyrolab, s, outdir), scenarios):
            print(f"{name}: {problem or 'same'}", flush=True)
            failures += problem is not None
    print(f"{failures} difference(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
