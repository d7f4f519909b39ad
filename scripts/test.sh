#!/usr/bin/env bash
# The test suite: set up, build (release), run every ctest, then the Python package tests after
# a real `pip install` (and the notebooks). Idempotent and incremental.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build"
export DECK_DATASET_DIR="${DECK_DATASET_DIR:-$root/../shared/datasets/mbzirc}"
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" --timeout 900)
# Robustness: the suite again under ASan + UBSan (build-asan), then a short fuzz run (build-fuzz).
"$root/scripts/sanitize.sh"
"$root/scripts/fuzz.sh"
if [ -x "$root/scripts/python_tests.sh" ]; then
  "$root/scripts/python_tests.sh"
fi
