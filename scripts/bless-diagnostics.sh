#!/usr/bin/env bash
# Rewrites the expected files of the golden diagnostic tests
# (tests/diagnostics/<case>/expected.{stderr,code}) from what tinoc prints
# today, then shows the change: review it before committing. A new case is a
# folder with input.kb (and args, default --check); run this to fill it.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
cmake --build "$dir" --target test_diagnostics tinoc
TINO_BLESS=1 "$dir"/tests/diagnostics/test_diagnostics >/dev/null
git status --short tests/diagnostics
git diff --stat tests/diagnostics
