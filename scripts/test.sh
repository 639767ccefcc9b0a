#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build in Release (library, program, test
# programs; the benchmarks build with `cmake --preset bench && cmake --build --preset bench`),
# run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
