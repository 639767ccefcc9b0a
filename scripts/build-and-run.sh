#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build in Release only the `gyrolab`
# program (preset `main`: no tests, no benchmarks), run the main job (the acceptance test of
# a navigation-grade floated gyro). Extra arguments go to `gyrolab run`, e.g.
# scripts/build-and-run.sh --json. scripts/test.sh later reuses the same build tree.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake --preset main >/dev/null
cmake --build --preset main
exec build/release/bin/gyrolab run "$@"
