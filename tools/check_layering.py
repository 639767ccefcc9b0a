#!/usr/bin/env python3
"""Fails when a gyrolab module includes a header from a module it may not use.

The allowed table is the one in ../shared/design/architecture.md (docs/reference/architecture.md keeps
the project's copy). Exit code 1 and one line per violation: file, line, include, rule.
"""
import pathlib
import re
import sys

ALLOWED = {
    "core": set(),
    "sim": {"core"},
    "earth": {"core"},
    "blocks": {"core", "sim"},
    "instruments": {"core", "sim", "blocks", "earth"},
    "lab": {"core", "sim", "blocks", "earth"},
    "records": {"core", "earth"},
    "procedures": {"core", "sim", "lab", "records"},
    "reduction": {"core", "earth", "records"},
    "nav": {"core", "earth"},
    "platform": {"core", "sim", "blocks", "earth", "instruments", "nav"},
    "celestial": {"core", "earth"},
    "trajectory": {"core", "sim", "blocks", "earth"},
    "io": {"core", "earth", "records"},
    # The TOML schema: the reader, the shared sections, and the parameter types it fills.
    "scenario": {"core", "earth", "sim", "io", "instruments", "lab", "trajectory", "platform"},
    "jobs": {"core", "sim", "blocks", "earth", "instruments", "lab", "trajectory", "records",
             "procedures", "reduction", "io", "scenario", "platform", "nav", "celestial"},
    "report": {"core", "records", "reduction", "io"},
}
# Unit tests (test/ folders) may also use these modules, to build their inputs.
# reduction's tests draw noise records with known coefficients (blocks/noise/rate_noise.h).
TEST_ALLOWED = {"io": {"reduction"}, "reduction": {"blocks"}}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]gyrolab/([a-z_]+)/')


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    violations = []
    for path in sorted((root / "gyrolab").rglob("*")):
        if path.suffix not in {".h", ".cc"}:
            continue
        rel = path.relative_to(root / "gyrolab")
        module = rel.parts[0]
        if module not in ALLOWED:
            violations.append(f"{path}: module '{module}' is not in the layering table")
            continue
        allowed = set(ALLOWED[module])
        if "test" in rel.parts:
            allowed |= TEST_ALLOWED.get(module, set())
        if path.name.endswith("_test.cc") and "test" not in rel.parts:
            violations.append(f"{path}: a library file named like a test (tests live in test/)")
        for number, line in enumerate(path.read_text().splitlines(), start=1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target = match.group(1)
            if target == module or target in allowed:
                continue
            violations.append(
                f"{path}:{number}: '{module}' may not include '{target}' "
                f"(allowed: {', '.join(sorted(allowed)) or 'std and Eigen only'})")
    for v in violations:
        print(v)
    if violations:
        print(f"{len(violations)} layering violation(s)")
        return 1
    print("layering: every include points down the dependency table")
    return 0


if __name__ == "__main__":
    sys.exit(main())
