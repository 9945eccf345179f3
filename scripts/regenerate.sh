#!/usr/bin/env bash
# Regenerates generated/<name>/ from kb/<name>.kb for every example KB that
# declares goals of its own (tests/compiler checks that they are up to date).
set -euo pipefail
cd "$(dirname "$0")/.."
tinoc=${TINOC:-build/compiler/driver/tinoc}
for name in office two-doors two-doors-one-open surveillance mail robocup; do
  rm -rf "generated/$name"
  "$tinoc" "kb/$name.kb" --weak --emit colbert -o "generated/$name" > /dev/null
  echo "regenerated generated/$name"
done
