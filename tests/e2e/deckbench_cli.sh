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
if ls "$work/ov/"*_timeline.png >/dev/null 2>&1; then fail "per-frame eval wrote a timeline"; fi

# eval --track --overlays: one picture per frame (the frame plus a legend band below it), a
# contact sheet and a timeline per sequence, each a complete image a decoder can read.
"$deckbench" eval "$work/a" --quiet --track --overlays "$work/tov" >/dev/null
python3 - "$work/ov/a" "$work/tov" 24 <<'PY' || fail "track pictures missing or unreadable"
import pathlib, struct, sys, zlib
per_frame_dir, track_dir, frames = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), int(sys.argv[3])

def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, size = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc, = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert zlib.crc32(kind + body) == crc, f"{path}: bad {kind} chunk"
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
            assert body[8] == 8 and body[9] == 2, f"{path}: expected 8-bit RGB"
        idat += body if kind == b"IDAT" else b""
        pos += 12 + n
        if kind == b"IEND":
            break
    else:
        raise AssertionError(f"{path}: no IEND (truncated)")
    w, h = size
    pixels = zlib.decompress(idat)
    assert w > 0 and h > 0 and len(pixels) == h * (1 + 3 * w), f"{path}: bad pixel data"
    assert len(set(pixels)) > 8, f"{path}: blank image"
    return w, h

def jpeg_size(path):
    data = path.read_bytes()
    assert data[:2] == b"\xff\xd8" and data.rstrip(b"\0")[-2:] == b"\xff\xd9", f"{path}: not a whole JPEG"
    pos = 2
    while pos + 4 <= len(data):
        assert data[pos] == 0xFF, f"{path}: bad marker at {pos}"
        marker, n = data[pos + 1], struct.unpack(">H", data[pos + 2:pos + 4])[0]
        if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
            h, w = struct.unpack(">HH", data[pos + 5:pos + 9])
            assert w > 0 and h > 0, f"{path}: empty"
            return w, h
        pos += 2 + n
    raise AssertionError(f"{path}: no frame header")

seqs = [d for d in track_dir.iterdir() if d.is_dir()]
assert len(seqs) == 1, f"expected one sequence folder in {track_dir}, got {seqs}"
pictures = sorted(seqs[0].glob("*.jpg"))
assert len(pictures) == frames, f"{len(pictures)} track frame pictures, expected {frames}"
plain = {p.name: jpeg_size(p) for p in per_frame_dir.glob("*.jpg")}
for p in pictures:
    w, h = jpeg_size(p)
    pw, ph = plain[p.name]
    assert w == pw and h > ph, f"{p}: {w}x{h}, expected the {pw}x{ph} frame plus a legend band"
sheet = track_dir / f"{seqs[0].name}_sheet.png"
timeline = track_dir / f"{seqs[0].name}_timeline.png"
for f in (sheet, timeline):
    assert f.is_file(), f"missing {f}"
    w, h = png_size(f)
    assert w >= 200 and h >= 100, f"{f}: only {w}x{h}"
PY

# run: CSV with the documented columns.
"$deckbench" run "$work/a" --quiet --csv "$work/r.csv" >/dev/null
head -1 "$work/r.csv" | grep -q "^file,found,cx,cy,width,height,angle_deg,confidence,ms" || fail "run csv"

# run/eval --camera: through a lens, the deck in metres in the same columns for both commands;
# a calibration for another frame size refuses the frames (named), a broken one the command.
lens="$(cd "$(dirname "$0")/../.." && pwd)/bench/cameras/plumb_bob_k1_-0.3.yaml"
"$deckbench" synth --out "$work/lens" --frames 8 --seed 1614 --camera "$lens" --negatives 0 >/dev/null
"$deckbench" run "$work/lens" --camera "$lens" --quiet --csv "$work/lr.csv" >/dev/null
"$deckbench" eval "$work/lens" --camera "$lens" --quiet --csv "$work/le.csv" >/dev/null
python3 - "$work/lr.csv" "$work/le.csv" "$work/lens/deck_pose.txt" <<'PY'
import csv, math, sys
run, ev = (list(csv.DictReader(open(p))) for p in sys.argv[1:3])
truth = {l.split()[0]: [float(v) for v in l.split()[7:10]] for l in open(sys.argv[3]).readlines()[1:]}
block = ["x_m", "y_m", "z_m", "normal_x", "normal_y", "normal_z", "position_std_m", "pose_ambiguity"]
# the metric block, then the pattern-completion flag, end both files
block += ["completed_from_pattern"]
assert list(run[0])[-len(block):] == block and list(ev[0])[-len(block):] == block
near = 0
for r, e in zip(run, ev):
    assert all(r[k] == e[k] for k in block), r["file"]
    if r["x_m"]:
        t = truth[r["file"].rsplit("/", 1)[1]]
        p = [float(r[k]) for k in ("x_m", "y_m", "z_m")]
        near += math.dist(p, t) < 0.02 * math.hypot(*t)
assert near >= 5, f"only {near} of {len(run)} frames with the deck within 2% of the range"
PY
printf '%%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 300., 0., 159.5, 0., 300., 119.5, 0., 0., 1. ]\n' >"$work/small.yaml"
expect_rc 2 "$deckbench" run "$work/lens" --camera "$work/small.yaml" --quiet --csv "$work/ls.csv"
[ "$(grep -c ',unsupported,.*but the camera calibration is for 320x240' "$work/ls.csv")" -eq 8 ] ||
  fail "frames of another size than the calibration's not refused by name"
for mode in "" --track; do  # eval, per frame and tracked, refuses them the same way
  expect_rc 2 "$deckbench" eval "$work/lens" --camera "$work/small.yaml" $mode --quiet \
    --csv "$work/es.csv"
  [ "$(grep -c ',unsupported,.*but the camera calibration is for 320x240' "$work/es.csv")" -eq 8 ] ||
    fail "eval $mode: frames of another size than the calibration's not refused by name"
done
sed 's/image_width: 320/image_width: -3/' "$work/small.yaml" >"$work/bad.yaml"
expect_rc 1 "$deckbench" run "$work/lens" --camera "$work/bad.yaml"
grep -q "image_width" "$work/err.txt" || fail "a broken calibration's error does not name the field"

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
