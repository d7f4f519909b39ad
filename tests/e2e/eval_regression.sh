#!/usr/bin/env bash
# deckbench eval on the real frames; fails when the overall F1 drops below the floor.
#   eval_regression.sh DECKBENCH MIN_F1 OUT_DIR
set -u
deckbench="$1" min_f1="$2" out="$3"
# DECK_DATASET_DIR at test time wins; else the path CMake resolved at configure time.
data="${DECK_DATASET_DIR:-${DECK_DEFAULT_DATASET_DIR:-}}"
if [ -z "$data" ] || [ ! -d "$data" ]; then
  if [ -n "${CI:-}" ]; then
    echo "FAIL: real frames not found at '${data}' (DECK_DATASET_DIR); required in CI"
    exit 1
  fi
  echo "SKIP: real frames not found at '${data}'; set DECK_DATASET_DIR to run this test"
  exit 77
fi
mkdir -p "$out"
"$deckbench" eval "$data" --quiet --jobs 2 --json "$out/eval_real.json" --min-f1 "$min_f1"
