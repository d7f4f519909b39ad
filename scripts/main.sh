#!/usr/bin/env bash
# The main job: set up, build, and run `deckbench eval` on the real MBZIRC frames when they are
# present ($DECK_DATASET_DIR, default ../shared/datasets/mbzirc next to the repo), else on an
# annotated sequence that deck synthesizes itself. Metrics: a table here, JSON and overlays
# under out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# ccache hits across clones in different folders (CI builds a fresh clone).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
"$root/scripts/setup.sh" "$root/build"
data="${DECK_DATASET_DIR:-$root/../shared/datasets/mbzirc}"
out="$root/out"
mkdir -p "$out"
if [ ! -d "$data" ]; then
  echo "main: no real frames at $data; evaluating on a synthesized truck-deck sequence instead"
  data="$out/synth"
  "$root/build/tools/deckbench" synth --out "$data" --frames 300 --seed 1
fi
echo "main: deckbench eval $data"
exec "$root/build/tools/deckbench" eval "$data" --json "$out/eval.json" --csv "$out/eval.csv" \
  --overlays "$out/overlays"
