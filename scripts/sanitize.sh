#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the `asan` preset
# (RelWithDebInfo, GYROLAB_SANITIZE=ON, benchmarks off) in build/asan, then ctest. Any ASan,
# LeakSanitizer or UBSan report fails its test (UBSan is built with -fno-sanitize-recover), and
# a failing test fails the script. docs/reference/sanitizers-and-fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake --preset asan >/dev/null
cmake --build --preset asan
# Stack traces on UBSan reports; ASan's defaults (leak detection on).
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
ctest --preset asan
