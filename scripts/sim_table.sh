#!/usr/bin/env bash
# The simulator's results table (docs/sim.md, README): four set-ups x the truck speeds, seeds
# 1..200 at 15 and 30 km/h and 1..50 at 5 and 50 km/h, with --jobs 2 (about 2000 runs; a run
# costs 1.2-1.5 s of CPU, so about 25 minutes on two quiet cores).
#   scripts/sim_table.sh [out-dir]      (default: build/sim_table; finished sets are kept)
# Writes OUT/<setup>_<speed>.json (deckbench sim --json) and prints the Markdown table.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/build/sim_table}"
bench="${DECKBENCH:-$root/build/tools/deckbench}"
mkdir -p "$out"
for job in kinematic:15 kinematic:30 quad:15 quad:30 wind:15 wind:30 events:15 events:30 \
  kinematic:5 kinematic:50 quad:5 quad:50 wind:5 wind:50 events:5 events:50; do
  setup=${job%%:*} v=${job##*:}
  case $setup in
    kinematic) flags=(--legacy) ;;
    quad) flags=() ;;
    wind) flags=(--wind-mps 5 --turbulence moderate) ;;
    events) flags=(--truck-events) ;;
  esac
  runs=200
  [[ $v == 5 || $v == 50 ]] && runs=50
  [ -f "$out/${setup}_$v.json" ] && continue
  echo "== $setup $v km/h, $runs seeds"
  nice "$bench" sim --speed-kmh "$v" --runs "$runs" --seed 1 --jobs 2 "${flags[@]}" \
    --json "$out/${setup}_$v.json.part" >"$out/${setup}_$v.log"
  mv "$out/${setup}_$v.json.part" "$out/${setup}_$v.json"
done
python3 "$root/scripts/sim_table.py" "$out"
