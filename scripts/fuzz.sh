#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz preset: clang 14, ASan + UBSan) and runs each for SECONDS
# (60 by default) on its seed corpus in tests/fuzz/corpus. New inputs go to build/fuzz/corpus (the
# seeds stay as committed); a crash is written to build/fuzz/findings and fails the script.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]   (harnesses: cycle_csv component_map config_toml)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then harnesses=(cycle_csv component_map config_toml); fi
./scripts/install-deps.sh
if [[ -f build/fuzz/CMakeCache.txt ]]; then generator=(); else generator=(-G Ninja); fi
cmake --preset fuzz "${generator[@]}" >/dev/null
cmake --build --preset fuzz --parallel "$(nproc)"
mkdir -p build/fuzz/findings
# The harnesses run side by side (each for SECONDS of wall time), so that CI waits SECONDS once.
pids=()
for h in "${harnesses[@]}"; do
  mkdir -p "build/fuzz/corpus/$h"
  "build/fuzz/tests/fuzz/dpem_fuzz_$h" -max_total_time="$seconds" -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="build/fuzz/findings/$h-" \
    "build/fuzz/corpus/$h" "tests/fuzz/corpus/$h" >"build/fuzz/$h.log" 2>&1 &
  pids+=($!)
done
status=0
for i in "${!harnesses[@]}"; do
  h="${harnesses[$i]}"
  if ! wait "${pids[$i]}"; then status=1; fi
  runs=$(grep -m1 -o "stat::number_of_executed_units: [0-9]*" "build/fuzz/$h.log" || true)
  echo "fuzz $h: ${seconds} s, ${runs#stat::number_of_executed_units: } inputs run"
  if compgen -G "build/fuzz/findings/$h-*" >/dev/null; then
    echo "fuzz $h: a finding, see build/fuzz/$h.log and $(ls build/fuzz/findings/$h-*)" >&2
    # The cause before the stack: an uncaught exception (terminate), a UBSan or ASan report.
    grep -E "terminate called|what\(\)|runtime error|ERROR|SUMMARY|#[0-9] " "build/fuzz/$h.log" |
      head -24 >&2
    status=1
  fi
done
exit $status
