#!/usr/bin/env bash
# The simulator through a lens (issue 16): the same seeds at one speed flown with the pinhole of
# bench/cameras/plumb_bob_k1_-0.3.yaml's intrinsics, through that barrel lens with its
# calibration given to the pipeline, and through it without. Writes out/sim_lens/*.json and
# prints on-deck rate and touchdown error median.
#
#   bench/sim_lens.sh [build-dir] [runs] [seed] [speed-kmh] [controller]
#                                           (defaults: build 10 1 15 paper; or ours)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
runs="${2:-10}"
seed="${3:-1}"
speed="${4:-15}"
controller="${5:-paper}"
B="$build/tools/deckbench"
C="$root/bench/cameras"
out="$root/out/sim_lens/$controller"
mkdir -p "$out"
common=(sim --speed-kmh "$speed" --runs "$runs" --seed "$seed" --jobs 2 --controller "$controller")
"$B" "${common[@]}" --camera "$C/pinhole_f560.yaml" --json "$out/pinhole.json" >/dev/null
"$B" "${common[@]}" --camera "$C/plumb_bob_k1_-0.3.yaml" --json "$out/barrel_cal.json" >/dev/null
"$B" "${common[@]}" --camera "$C/plumb_bob_k1_-0.3.yaml" --camera-uncalibrated \
  --json "$out/barrel_nocal.json" >/dev/null
python3 - "$out" "$speed" "$seed" "$runs" "$controller" <<'PY'
import json, sys
out, speed, seed, runs, controller = sys.argv[1:]
for k, name in (("pinhole", "pinhole f=560"), ("barrel_cal", "barrel k1=-0.3, calibrated"),
                ("barrel_nocal", "barrel k1=-0.3, no calibration")):
    j = json.load(open(f"{out}/{k}.json"))
    print(f"{controller} {speed} km/h seeds {seed}..{int(seed) + int(runs) - 1} {name:32s} on deck "
          f"{100 * j['on_deck_rate']:5.1f}%  landed {100 * j['landed_rate']:5.1f}%  touchdown "
          f"error median {j['touchdown_error_m']['median']:.3f} m")
PY
