#!/usr/bin/env bash
# Regenerates generated/<name>/ from kb/<name>.kb for every example KB that
# declares goals of its own (tests/compiler checks that they are up to date).
# A KB whose bindings need behaviors beyond the standard vocabulary has its
# manifest next to it, kb/<name>.vocabulary.json.
set -euo pipefail
cd "$(dirname "$0")/.."
tinoc=${TINOC:-build/compiler/driver/tinoc}
for name in office two-doors two-doors-one-open surveillance mail robocup; do
  rm -rf "generated/$name"
  vocabulary=()
  [[ -f "kb/$name.vocabulary.json" ]] && vocabulary=(--vocabulary "kb/$name.vocabulary.json")
  "$tinoc" "kb/$name.kb" "${vocabulary[@]}" --weak --emit colbert -o "generated/$name" > /dev/null
  echo "regenerated generated/$name"
done
