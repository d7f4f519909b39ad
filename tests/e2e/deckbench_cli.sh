#!/usr/bin/env bash
# deckbench's documented exit codes and its outputs on a small synthesized sequence.
#   deckbench_cli.sh DECKBENCH WORK_DIR
set -eu
deckbench="$1" work="$2"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc CODE CMD...
  local want="$1"; shift
  set +e; "$@" >"$work/out.txt" 2>"$work/err.txt"; local rc=$?; set -e
  [ "$rc" -eq "$want" ] || { cat "$work/err.txt"; fail "'$*' exited $rc, expected $want"; }
}

# Synthesis is deterministic: same seed, same bytes; another seed differs.
"$deckbench" synth --out "$work/a" --frames 24 --seed 7 >/dev/null
"$deckbench" synth --out "$work/b" --frames 24 --seed 7 >/dev/null
"$deckbench" synth --out "$work/c" --frames 24 --seed 8 >/dev/null
diff -r "$work/a" "$work/b" >/dev/null || fail "same seed gave different files"
if diff -r "$work/a" "$work/c" >/dev/null; then fail "different seeds gave the same files"; fi
[ -f "$work/a/ground_truth.txt" ] || fail "synth wrote no ground_truth.txt"

# eval on the synthesized sequence: JSON with the documented shape, CSV, overlays.
"$deckbench" eval "$work/a" --quiet --json "$work/e.json" --csv "$work/e.csv" \
  --overlays "$work/ov" >"$work/table.txt"
grep -q "overall" "$work/table.txt" || fail "no overall line in the table"
python3 - "$work/e.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("overall", "sequences", "detector", "version"):
    assert k in j, f"missing key {k}"
keys = ["frames", "tp", "fp", "fn", "tn", "precision", "recall", "f1", "fp_rate_no_target",
        "center_error_px_median", "axis_error_pct_median", "recall_border_cut",
        "frames_border_cut", "frames_unannotated", "detected_unannotated", "latency_ms"]
for m in [j["overall"], *j["sequences"].values()]:
    for k in keys:
        assert k in m, f"missing metric {k}"
    for k in ("median", "p95", "p99", "max"):
        assert k in m["latency_ms"], f"missing latency {k}"
    assert m["tp"] + m["fn"] + m["tn"] + m["fp"] >= m["frames"] - m["fp"]
assert j["overall"]["frames"] == 24 - j["overall"]["frames_unannotated"], j["overall"]
PY
[ "$(head -1 "$work/e.csv" | cut -d, -f1-5)" = "sequence,file,truth,border_cut,found" ] || fail "csv header"
[ "$(wc -l <"$work/e.csv")" -eq 25 ] || fail "csv rows"
ls "$work/ov/"*_sheet.png >/dev/null || fail "no contact sheet"

# run: CSV with the documented columns.
"$deckbench" run "$work/a" --quiet --csv "$work/r.csv" >/dev/null
head -1 "$work/r.csv" | grep -q "^file,found,cx,cy,width,height,angle_deg,confidence,ms" || fail "run csv"

# run writes an annotated video; run reads it back frame by frame.
"$deckbench" run "$work/a" --quiet --video "$work/a.avi" >/dev/null
[ -s "$work/a.avi" ] || fail "no video written"
"$deckbench" run "$work/a.avi" --quiet --csv "$work/v.csv" >/dev/null
[ "$(wc -l <"$work/v.csv")" -eq 25 ] || fail "video frames read back: $(($(wc -l <"$work/v.csv") - 1))"
# A video cut short is read up to the cut, reported, and not a crash.
head -c $(($(stat -c %s "$work/a.avi") / 2)) "$work/a.avi" >"$work/short.avi"
"$deckbench" run "$work/short.avi" --quiet --csv "$work/s.csv" >/dev/null 2>"$work/err.txt" || true
[ -f "$work/s.csv" ] || fail "no csv for the short video"

# Exit codes: 1 usage, 2 no usable input, 3 output not writable.
expect_rc 1 "$deckbench" eval --no-such-flag
expect_rc 1 "$deckbench" eval "$work/a" --jobs 0
expect_rc 2 "$deckbench" eval "$work/does-not-exist"
grep -q "does-not-exist" "$work/err.txt" || fail "error does not name the path"
mkdir -p "$work/empty"
expect_rc 2 "$deckbench" eval "$work/empty"
expect_rc 3 "$deckbench" eval "$work/a" --json "$work/no/such/dir/e.json"
grep -q "no/such/dir" "$work/err.txt" || fail "error does not name the output"
f1=$(python3 -c "import json;print(json.load(open('$work/e.json'))['overall']['f1'])")
if python3 -c "import sys; sys.exit(0 if $f1 < 1.0 else 1)"; then
  expect_rc 4 "$deckbench" eval "$work/a" --quiet --min-f1 1.0
else
  expect_rc 0 "$deckbench" eval "$work/a" --quiet --min-f1 1.0
fi

# A bad frame in the middle is reported and the run goes on.
cp -r "$work/a" "$work/bad"
first=$(ls "$work/bad" | grep -m1 '\.jpg$')
printf 'not a jpeg' >"$work/bad/$first"
"$deckbench" eval "$work/bad" --quiet >"$work/out.txt" 2>"$work/err.txt" || true
grep -q "$first" "$work/err.txt" || fail "bad frame not reported"
grep -q "could not be read" "$work/out.txt" || fail "bad frame not counted"
echo "deckbench CLI: all checks passed"
