#!/usr/bin/env bash
# deckbench sim --mavlink-udp: the companion as its own process (deck_companion --lockstep) on
# loopback UDP and the frame stream. It must fly the same run as the in-process companion
# (nothing but MAVLink and frames crosses the boundary, and each message is read when it arrives),
# and a companion that dies, stalls or is missing must end the command with a clear error, not
# a hang.
#   sim_mavlink_udp.sh DECKBENCH DECK_COMPANION WORK_DIR
set -eu
deckbench="$1" companion="$2" work="$3"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc CODE CMD...
  local want="$1"; shift
  set +e; "$@" >"$work/out.txt" 2>"$work/err.txt"; local rc=$?; set -e
  [ "$rc" -eq "$want" ] || { cat "$work/out.txt" "$work/err.txt"; fail "'$*' exited $rc, expected $want"; }
}
sim=("$deckbench" sim --speed-kmh 15 --seed 1 --jobs 2)

# 1. Two processes on loopback UDP == the in-process companion (deckbench sim --mavlink).
expect_rc 0 "${sim[@]}" --runs 2 --mavlink-udp --companion "$companion" --json "$work/udp.json"
expect_rc 0 "${sim[@]}" --runs 2 --mavlink --json "$work/inproc.json"
python3 - "$work/udp.json" "$work/inproc.json" <<'PY' || fail "the UDP run differs from the in-process one"
import json, sys
udp, inp = (json.load(open(p)) for p in sys.argv[1:3])
assert udp["config"]["mavlink"]["transport"] == "udp", udp["config"]["mavlink"]
assert len(udp["per_run"]) == len(inp["per_run"]) == 2
wall = {"mean_pipeline_ms", "pipeline_report", "pipeline"}  # wall-clock time and the report
for a, b in zip(udp["per_run"], inp["per_run"]):
    diff = {k: (a[k], b[k]) for k in a if k not in wall and a[k] != b[k]}
    assert not diff, f"seed {a['seed']}: {diff}"
    figs = dict(a["pipeline_report"]["figures"]) if isinstance(a["pipeline_report"]["figures"], list) else a["pipeline_report"]["figures"]
    assert figs["companion_error"] == 0 and figs["rx_errors"] == 0, figs
    assert figs["setpoints_tx"] > 50, figs
    assert a["outcome"] in ("landed", "hard"), a["outcome"]
print("same runs:", [(r["seed"], r["outcome"], round(r["touchdown_error_m"], 4)) for r in udp["per_run"]])
PY

# 2. The companion dies mid-run: exit 2 naming how it ended.
expect_rc 2 "${sim[@]}" --runs 1 --mavlink-udp --companion "$companion" \
  --companion-args="--lockstep-fault exit --lockstep-fault-step 400"
grep -q "exited with status 2" "$work/err.txt" || { cat "$work/err.txt"; fail "death not reported"; }

# 3. The companion stalls: the timeout ends the run (exit 2), well before the test's timeout.
start=$(date +%s)
expect_rc 2 "${sim[@]}" --runs 1 --mavlink-udp --companion "$companion" --companion-timeout-s 1 \
  --companion-args="--lockstep-fault stall --lockstep-fault-step 400"
grep -q "stalled" "$work/err.txt" || { cat "$work/err.txt"; fail "stall not reported"; }
[ $(( $(date +%s) - start )) -lt 30 ] || fail "the stall took too long to detect"

# 4. No companion at that path: a usage error naming it.
expect_rc 1 "${sim[@]}" --mavlink-udp --companion "$work/no_such_companion"
grep -q "no_such_companion" "$work/err.txt" || { cat "$work/err.txt"; fail "missing companion not named"; }
echo "ok"
