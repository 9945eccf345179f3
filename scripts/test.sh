#!/usr/bin/env bash
# The project's test command: installs what is missing, then builds and runs the
# whole test suite twice (a normal build and an ASan+UBSan build), and runs every
# libFuzzer target for a short, bounded time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

jobs=${TINO_JOBS:-2}
run_suite() {  # run_suite <build dir> <cmake args...>
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" --timeout 600
}

echo "== normal build =="
run_suite build -DCMAKE_BUILD_TYPE=Release
echo "== ASan + UBSan build =="
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite build-asan -DCMAKE_BUILD_TYPE=Debug -DTINO_SANITIZE=ON -DTINO_BENCHMARKS=OFF
echo "== fuzzers =="
bash scripts/fuzz.sh "${TINO_FUZZ_SECONDS:-20}"
