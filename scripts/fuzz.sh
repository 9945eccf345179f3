#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a bounded time
# (seconds, default 20). Any crash or sanitizer report fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
dir=build-fuzz
CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTINO_FUZZ=ON -DTINO_BENCHMARKS=OFF >/dev/null
cmake --build "$dir" -j "${TINO_JOBS:-2}" --target tino_fuzzers
shopt -s nullglob
ran=0
for fuzzer in "$dir"/fuzz/*; do
  [[ -x $fuzzer && -f $fuzzer ]] || continue
  name=$(basename "$fuzzer")
  corpus="$dir/corpus/$name"; mkdir -p "$corpus"
  seeds=()
  [[ -d tests/fuzz/seeds/$name ]] && seeds=(tests/fuzz/seeds/"$name")
  echo "fuzz: $name for ${seconds}s"
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 "$corpus" "${seeds[@]}" 2>"$dir/$name.log" \
    || { tail -50 "$dir/$name.log"; echo "fuzz: $name failed"; exit 1; }
  ran=$((ran + 1))
done
echo "fuzz: $ran targets ran without a crash"
