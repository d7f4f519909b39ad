#!/usr/bin/env bash
# deckbench robustness: determinism across runs and --jobs, outputs that cannot be written,
# bad videos and bad frames mid-run. Complements tests/e2e/deckbench_cli.sh (exit codes),
# repeating none of its checks.
#   deckbench_robustness.sh DECKBENCH WORK_DIR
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
strip_ms() { cut -d, -f1-14 "$1"; }  # the CSV minus its last column (ms, wall time)

"$deckbench" synth --out "$work/s" --frames 40 --seed 12 >/dev/null
[ "$(head -1 "$work/s/ground_truth.txt" | cut -f1)" = "Filename" ] || fail "synth output"

# Determinism: two runs, and --jobs 1 vs 2 vs 3, give the same per-frame CSV minus latency.
"$deckbench" eval "$work/s" --quiet --jobs 1 --csv "$work/j1.csv" --json "$work/j1.json" >/dev/null
"$deckbench" eval "$work/s" --quiet --jobs 1 --csv "$work/j1b.csv" >/dev/null
"$deckbench" eval "$work/s" --quiet --jobs 2 --csv "$work/j2.csv" --json "$work/j2.json" >/dev/null
"$deckbench" eval "$work/s" --quiet --jobs 3 --csv "$work/j3.csv" >/dev/null
[ "$(head -1 "$work/j1.csv" | cut -d, -f15)" = "ms" ] || fail "CSV column 15 is not ms"
[ "$(wc -l <"$work/j1.csv")" -eq 41 ] || fail "CSV rows"
diff <(strip_ms "$work/j1.csv") <(strip_ms "$work/j1b.csv") || fail "two runs differ"
diff <(strip_ms "$work/j1.csv") <(strip_ms "$work/j2.csv") || fail "--jobs 1 and 2 differ"
diff <(strip_ms "$work/j1.csv") <(strip_ms "$work/j3.csv") || fail "--jobs 1 and 3 differ"
python3 - "$work/j1.json" "$work/j2.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
def strip(m):
    return {k: v for k, v in m.items() if k != "latency_ms"}
assert strip(a["overall"]) == strip(b["overall"]), (a["overall"], b["overall"])
for name in a["sequences"]:
    assert strip(a["sequences"][name]) == strip(b["sequences"][name]), name
PY
"$deckbench" run "$work/s" --quiet --csv "$work/r1.csv" >/dev/null
"$deckbench" run "$work/s" --quiet --csv "$work/r2.csv" >/dev/null
diff <(cut -d, -f1-8 "$work/r1.csv") <(cut -d, -f1-8 "$work/r2.csv") || fail "run differs"

# Outputs that cannot be written: exit 3 and the path in the message, never a silent loss.
if [ -w /dev/full ]; then  # writes fail with ENOSPC even for root
  expect_rc 3 "$deckbench" eval "$work/s" --quiet --csv /dev/full
  grep -q "/dev/full" "$work/err.txt" || fail "ENOSPC on the CSV not reported with its path"
  expect_rc 3 "$deckbench" eval "$work/s" --quiet --json /dev/full
  expect_rc 3 "$deckbench" run "$work/s" --quiet --csv /dev/full
fi
mkdir -p "$work/adir"
expect_rc 3 "$deckbench" eval "$work/s" --quiet --csv "$work/adir"
grep -q "adir" "$work/err.txt" || fail "CSV onto a folder not reported"
printf 'x' >"$work/afile"
expect_rc 3 "$deckbench" eval "$work/s" --quiet --overlays "$work/afile/ov"
mkdir -p "$work/ro" && chmod 555 "$work/ro"
if ! touch "$work/ro/probe" 2>/dev/null; then  # not root: the folder is really read-only
  expect_rc 3 "$deckbench" eval "$work/s" --quiet --json "$work/ro/e.json"
else
  rm -f "$work/ro/probe"; echo "note: running as root, read-only folder check skipped"
fi
chmod 755 "$work/ro"

# Bad frames mid-run: zero-byte, truncated, text, 16-bit; each named, the run goes on (exit 0)
# and the rows are kept in the CSV as failures.
cp -r "$work/s" "$work/bad"
mapfile -t jpgs < <(ls "$work/bad" | grep '\.jpg$' | sort | head -4)
: >"$work/bad/${jpgs[0]}"
head -c 300 "$work/s/${jpgs[1]}" >"$work/bad/${jpgs[1]}"
printf 'plain text' >"$work/bad/${jpgs[2]}"
python3 - "$work/bad/${jpgs[3]}" <<'PY'
import struct, sys, zlib
# An 8x8 16-bit grey PNG written with the .jpg name (decoders go by content).
raw = b"".join(b"\x00" + b"\x03\xe8" * 8 for _ in range(8))
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 8, 8, 16, 0, 0, 0, 0)) \
      + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
expect_rc 0 "$deckbench" eval "$work/bad" --quiet --csv "$work/bad.csv"
for n in "${jpgs[@]}"; do grep -q "$n" "$work/err.txt" || fail "bad frame $n not reported"; done
grep -q "empty file" "$work/err.txt" || fail "zero-byte frame: no reason given"
grep -q "16-bit" "$work/err.txt" || fail "16-bit frame: no reason given"
[ "$(wc -l <"$work/bad.csv")" -eq 41 ] || fail "bad frames dropped from the CSV"

# A video that ends early: frames up to the cut are processed, the early end is reported.
# deckbench run --video writes an MJPG AVI (the annotated frames): cut it in half.
"$deckbench" run "$work/s" --quiet --video "$work/v.avi" >/dev/null
[ -s "$work/v.avi" ] || fail "run --video wrote no AVI"
size=$(stat -c %s "$work/v.avi")
head -c $((size / 2)) "$work/v.avi" >"$work/cut.avi"
set +e; "$deckbench" run "$work/cut.avi" --quiet --csv "$work/cut.csv" >"$work/out.txt" 2>"$work/err.txt"; rc=$?; set -e
[ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || { cat "$work/err.txt"; fail "cut video: exit $rc"; }
rows=$(($(wc -l <"$work/cut.csv") - 1))
[ "$rows" -ge 1 ] && [ "$rows" -lt 40 ] || fail "cut video: $rows frames processed"
grep -q "cut.avi" "$work/err.txt" || fail "the early end of cut.avi is not reported"
echo "deckbench robustness: all checks passed"
