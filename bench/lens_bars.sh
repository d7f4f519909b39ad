#!/usr/bin/env bash
# Issue 16's distortion and pose bars, measured with deckbench on synthesized frames with exact
# truth. For each lens in bench/cameras (plumb_bob k1 = -0.3, 150-degree fisheye): the same
# scenes rendered through the lens and through the pinhole of its intrinsics; F1 and median
# centre error with the calibration, without it, and on the undistorted renders. Then the deck
# in metres at 2-8 m (pinhole default camera and the barrel lens).
#
#   bench/lens_bars.sh [build-dir] [frames] [seed]     (defaults: build 2000 1601)
#
# The detector was developed on seed 101 (and the unit tests use 1611-1612); 1601 is kept for
# this measurement. Writes out/lens_bars/*.json and prints the figures.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
frames="${2:-2000}"
seed="${3:-1601}"
B="$build/tools/deckbench"
out="$root/out/lens_bars"
mkdir -p "$out"
py() { python3 - "$@"; }

# The synthesized sets, two at a time (each synth is one thread).
f80=$(python3 -c "import math; print(0.5*640/math.tan(math.radians(40)))")
python3 - "$out/pinhole_80deg.yaml" "$f80" <<'PY'
import sys
f = sys.argv[2]
open(sys.argv[1], "w").write(f"%YAML:1.0\n---\nimage_width: 640\nimage_height: 360\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ {f}, 0., 319.5, 0., {f}, 179.5, 0., 0., 1. ]\ndistortion_model: none\n")
PY
jobs_run=0
synth() {  # out-dir args...
  local d="$1"
  shift
  # A set is reused only when it was rendered with the same arguments (frames, seed, ...).
  local stamp="--frames $frames $*"
  [ -f "$d/deck_pose.txt" ] && [ "$(cat "$d/.synth_args" 2>/dev/null)" = "$stamp" ] && return 0
  rm -rf "$d"
  { "$B" synth --out "$d" --frames "$frames" "$@" >/dev/null && echo "$stamp" >"$d/.synth_args"; } &
  jobs_run=$((jobs_run + 1))
  if [ "$jobs_run" -ge 2 ]; then wait -n; jobs_run=$((jobs_run - 1)); fi
}
for cam in plumb_bob_k1_-0.3 fisheye_150deg; do
  C="$root/bench/cameras/$cam.yaml"
  synth "$out/$cam" --camera "$C" --seed "$seed"
  synth "$out/${cam}_pinhole" --camera "$C" --no-distortion --seed "$seed"
done
# The deck in metres at 2-8 m (r = f 0.525 / d): the 80-degree pinhole and the barrel lens.
synth "$out/pose_pinhole" --camera "$out/pinhole_80deg.yaml" --seed "$((seed + 1))" --negatives 0 \
  --min-radius "$(python3 -c "print($f80*0.525/8)")" --max-radius "$(python3 -c "print($f80*0.525/2)")"
synth "$out/pose_plumb_bob_k1_-0.3" --camera "$root/bench/cameras/plumb_bob_k1_-0.3.yaml" \
  --seed "$((seed + 1))" --negatives 0 --min-radius "$(python3 -c "print(560*0.525/8)")" \
  --max-radius "$(python3 -c "print(560*0.525/2)")"
wait

for cam in plumb_bob_k1_-0.3 fisheye_150deg; do
  C="$root/bench/cameras/$cam.yaml"
  d="$out/$cam" d0="$out/${cam}_pinhole"
  "$B" eval "$d0" --camera "$d0/camera.yaml" --quiet --jobs 2 --json "$out/$cam.ref.json" >/dev/null
  "$B" eval "$d" --camera "$C" --quiet --jobs 2 --json "$out/$cam.cal.json" >/dev/null
  "$B" eval "$d" --quiet --jobs 2 --json "$out/$cam.nocal.json" >/dev/null
  "$B" eval "$d" --camera "$d0/camera.yaml" --quiet --jobs 2 --json "$out/$cam.nocal_pose.json" >/dev/null
  py "$out" "$cam" <<'PY'
import json, sys
out, cam = sys.argv[1], sys.argv[2]
j = {k: json.load(open(f"{out}/{cam}.{k}.json")) for k in ("ref", "cal", "nocal", "nocal_pose")}
ref, cal, nocal = j["ref"]["overall"], j["cal"]["overall"], j["nocal"]["overall"]
c_ref = j["ref"]["pose"]["all"]["undistorted_center_error_px_median"]
c_cal = j["cal"]["pose"]["all"]["undistorted_center_error_px_median"]
c_no = j["nocal_pose"]["pose"]["all"]["undistorted_center_error_px_median"]
print(f"{cam}: F1 undistorted render {ref['f1']:.4f} | with calibration {cal['f1']:.4f} "
      f"(bar >= {ref['f1'] - 0.005:.4f}: {'met' if cal['f1'] >= ref['f1'] - 0.005 else 'MISSED'}) | "
      f"without {nocal['f1']:.4f}")
print(f"  centre error median (undistorted px): undistorted render {c_ref:.4f} | with calibration "
      f"{c_cal:.4f} = {c_cal / c_ref:.2f}x (bar <= 1.5x: {'met' if c_cal <= 1.5 * c_ref else 'MISSED'}) | "
      f"without {c_no:.3f} px = {c_no / c_ref:.0f}x")
print(f"  frame px (vs the distorted outline's ellipse): with {cal['center_error_px_median']:.4f}, "
      f"without {nocal['center_error_px_median']:.4f}; border-cut recall with/without "
      f"{cal['recall_border_cut']:.3f}/{nocal['recall_border_cut']:.3f}; FP on negatives "
      f"{cal['fp_rate_no_target']:.3f}/{nocal['fp_rate_no_target']:.3f} (render {ref['fp_rate_no_target']:.3f})")
pa, pn = j["cal"]["pose"]["range"], j["nocal_pose"]["pose"]["range"]
print(f"  pose 2-8 m with calibration: position {100 * pa['position_error_fraction_of_range_median']:.2f}% "
      f"of range, normal {pa['normal_error_deg_median']:.2f} deg; without: "
      f"{100 * pn['position_error_fraction_of_range_median']:.2f}%, {pn['normal_error_deg_median']:.2f} deg")
PY
done

# The deck in metres at 2-8 m. Ambiguity: right when the chosen solution is the one nearer the
# truth.
for cam in pinhole plumb_bob_k1_-0.3; do
  d="$out/pose_$cam"
  C="$root/bench/cameras/$cam.yaml"
  [ "$cam" = pinhole ] && C="$out/pinhole_80deg.yaml"
  "$B" eval "$d" --camera "$C" --quiet --jobs 2 --json "$out/pose_$cam.json" >/dev/null
  py "$out/pose_$cam.json" "$cam" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))["pose"]["range"]
f = p["frames"]
print(f"pose {sys.argv[2]} 2-8 m: {f} true positives; position error median "
      f"{100 * p['position_error_fraction_of_range_median']:.3f}% of range ({p['position_error_m_median']:.4f} m; "
      f"bar <= 1%), normal error median {p['normal_error_deg_median']:.3f} deg (p90 {p['normal_error_deg_p90']:.2f}; "
      f"bar <= 1 deg); ambiguity right on {p['right_with_cross_in_view']}/{p['cross_in_view']} frames with the "
      f"cross in view = {100 * p['right_with_cross_in_view'] / max(1, p['cross_in_view']):.2f}% (bar >= 99%); "
      f"resolved by {p['resolved_by']}")
PY
done
