#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang-14, ASan + UBSan, in build/fuzz) and runs
# each for SECONDS from its seed corpus tests/fuzz/corpus/<target>/. Any crash, sanitizer
# report, uncaught exception, leak, timeout (> 10 s on one input) or out-of-memory fails the
# script; the input is kept as build/fuzz/artifacts/<target>/crash-* and printed in hex.
# docs/reference/sanitizers-and-fuzzing.md.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     default: 60 s each, every target
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true

# clang and libFuzzer (Debian packages) besides the build dependencies.
scripts/install-dependencies.sh
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
build=build/fuzz
if (($#)); then targets=("$@"); else mapfile -t targets < "$build/fuzz_targets.txt"; fi

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for t in "${targets[@]}"; do
  seeds="tests/fuzz/corpus/$t"
  [[ -d $seeds ]] || { echo "fuzz: no seed corpus $seeds for target $t" >&2; exit 2; }
  # New inputs go to a working corpus in the build tree; the repository's seeds are read only.
  work="$build/corpus/$t" artifacts="$build/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  echo "== fuzz_$t: ${seconds} s from $seeds"
  if "$build/bin/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "$seeds" \
      >"$build/fuzz_$t.log" 2>&1; then
    grep -E "^stat::(number_of_executed_units|peak_rss_mb|new_units_added)" "$build/fuzz_$t.log" |
      tr '\n' ' '
    echo
  else
    failed+=("$t")
    tail -n 60 "$build/fuzz_$t.log"
    for crash in "$artifacts"/*; do
      [[ -f $crash ]] || continue
      echo "-- $crash (reproduce: $build/bin/fuzz/fuzz_$t $crash):"
      od -A d -t x1z -v "$crash" | head -n 40
    done
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} target(s), ${seconds} s each, no findings"
