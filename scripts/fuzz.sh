#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a bounded time.
# Any crash, sanitizer report, slow input (-timeout) or large allocation
# (-malloc_limit_mb: the 13-byte KB that once asked for 4 GiB is this class)
# fails the script.
#
#   scripts/fuzz.sh [SECONDS]     every target SECONDS (default 20), except
#                                 the KB parser: TINO_FUZZ_KB_SECONDS (default
#                                 300: CI has the time; it is the target
#                                 that takes hostile text from users)
#   TINO_FUZZ_CORPUS=DIR          keep the corpus there between runs (CI
#                                 caches it), so that each run starts where
#                                 the last one stopped; default build-fuzz/corpus
#
# Seeds come from tests/fuzz/seeds/<target>/ (every reproducer found is kept
# there), a dictionary from tests/fuzz/dicts/<target>.dict when there is one.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
kb_seconds=${TINO_FUZZ_KB_SECONDS:-300}
dir=build-fuzz
corpus_root=${TINO_FUZZ_CORPUS:-$dir/corpus}
CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTINO_FUZZ=ON -DTINO_BENCHMARKS=OFF >/dev/null
cmake --build "$dir" -j "${TINO_JOBS:-2}" --target tino_fuzzers
shopt -s nullglob
ran=0
for fuzzer in "$dir"/fuzz/*; do
  [[ -x $fuzzer && -f $fuzzer ]] || continue
  name=$(basename "$fuzzer")
  corpus="$corpus_root/$name"; mkdir -p "$corpus"
  seeds=()
  [[ -d tests/fuzz/seeds/$name ]] && seeds=(tests/fuzz/seeds/"$name")
  options=(-timeout=5 -rss_limit_mb=2048 -malloc_limit_mb=1024)
  [[ -f tests/fuzz/dicts/$name.dict ]] && options+=(-dict="tests/fuzz/dicts/$name.dict")
  time=$seconds
  [[ $name == fuzz_kb_parser ]] && time=$kb_seconds
  echo "fuzz: $name for ${time}s"
  "$fuzzer" -max_total_time="$time" "${options[@]}" "$corpus" "${seeds[@]}" 2>"$dir/$name.log" \
    || { tail -50 "$dir/$name.log"; echo "fuzz: $name failed (the reproducer is in the log; keep it as a seed)"; exit 1; }
  ran=$((ran + 1))
done
echo "fuzz: $ran targets ran without a crash"
