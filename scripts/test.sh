#!/usr/bin/env bash
# The test suite: set up, build (release), run every ctest, then the Python package tests after
# a real `pip install` (and the notebooks). Idempotent and incremental.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# ccache hits across clones in different folders (CI builds a fresh clone).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
"$root/scripts/setup.sh" "$root/build"
export DECK_DATASET_DIR="${DECK_DATASET_DIR:-$root/../shared/datasets/mbzirc}"
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" --timeout 900)
# Robustness: the suite again under ASan + UBSan (build-asan), then a short fuzz run
# (build-fuzz). A finding fails the script at the end; the later steps still run.
robustness=0
"$root/scripts/sanitize.sh" || robustness=1
"$root/scripts/fuzz.sh" || robustness=1
if [ -x "$root/scripts/python_tests.sh" ]; then
  "$root/scripts/python_tests.sh"
fi
[ "$robustness" -eq 0 ] || { echo "test: sanitizer or fuzz findings (see above)"; exit 1; }
