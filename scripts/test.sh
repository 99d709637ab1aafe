#!/usr/bin/env bash
# Builds dpem (release preset) and runs every test. Installs missing Debian packages first.
# Usage: scripts/test.sh [preset]   (release by default; debug and asan work too)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
./scripts/install-deps.sh
# Ninja for a new build folder; an existing one keeps the generator it was made with.
if [[ -f build/$preset/CMakeCache.txt ]]; then generator=(); else generator=(-G Ninja); fi
cmake --preset "$preset" "${generator[@]}"
cmake --build --preset "$preset" --parallel "$(nproc)"
ctest --preset "$preset" --parallel "$(nproc)"
