#!/usr/bin/env bash
# deckbench sim --controller ours through MAVLink: our controller (deck motion estimator,
# rendezvous guidance, soft descent) flown by the companion, in-process (--mavlink) and as its own
# process (deck_companion --controller ours --lockstep, --mavlink-udp). The process run must be the
# in-process run field for field, and both must agree with the direct (no MAVLink) run on these
# seeds: the same outcome per seed (soft landings) and touchdown error medians within 0.1 m.
#   sim_mavlink_ours.sh DECKBENCH DECK_COMPANION WORK_DIR
set -eu
deckbench="$1" companion="$2" work="$3"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
sim=("$deckbench" sim --controller ours --speed-kmh 15 --seed 1 --runs 2 --jobs 2)

"${sim[@]}" --compare-mavlink --mavlink-udp --companion "$companion" \
  --max-landed-diff-pts 0 --max-error-median-diff-m 0.1 --json "$work/udp.json" \
  >"$work/udp.txt" 2>&1 || { cat "$work/udp.txt"; fail "direct and --mavlink-udp disagree"; }
"${sim[@]}" --mavlink --json "$work/inproc.json" >"$work/inproc.txt" 2>&1 ||
  { cat "$work/inproc.txt"; fail "--mavlink failed"; }
python3 - "$work/udp.json" "$work/inproc.json" <<'PY' || fail "the runs differ"
import json, sys
udp, inp = (json.load(open(p)) for p in sys.argv[1:3])
assert udp["config"]["controller"] == inp["config"]["controller"] == "ours", udp["config"]
assert udp["config"]["mavlink"]["transport"] == "udp", udp["config"]["mavlink"]
pairs = udp["per_run"]
assert len(pairs) == len(inp["per_run"]) == 2
wall = {"mean_pipeline_ms", "pipeline_report", "pipeline"}  # wall-clock time and the report
for pair, b in zip(pairs, inp["per_run"]):
    direct, a = pair["direct"], pair["mavlink"]
    diff = {k: (a[k], b[k]) for k in a if k not in wall and a[k] != b[k]}
    assert not diff, f"seed {a['seed']}: process != in-process: {diff}"
    figs = a["pipeline_report"]["figures"]
    figs = dict(figs) if isinstance(figs, list) else figs
    assert figs["companion_error"] == 0 and figs["rx_errors"] == 0, figs
    assert a["outcome"] == direct["outcome"] == "landed", (a["seed"], a["outcome"], direct["outcome"])
print("same runs:", [(p["mavlink"]["seed"], p["mavlink"]["outcome"],
                      round(p["direct"]["touchdown_error_m"], 3),
                      round(p["mavlink"]["touchdown_error_m"], 3)) for p in pairs])
PY
echo "ok"
