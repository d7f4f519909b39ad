#!/usr/bin/env bash
# What a new user trips over (issue #12), end to end on deckbench: results that must not pass,
# outputs that must not be lost, bad input named, everyday use.
#   deckbench_new_user.sh DECKBENCH WORK_DIR
set -eu
deckbench="$1" work="$2"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
run_rc() {  # run_rc CMD...: runs, stdout in out.txt, stderr in err.txt, sets rc
  set +e; "$@" >out.txt 2>err.txt; rc=$?; set -e
}
expect_rc() {  # expect_rc CODE CMD...
  local want="$1"; shift
  run_rc "$@"
  [ "$rc" -eq "$want" ] || { cat err.txt; fail "'$*' exited $rc, expected $want"; }
}

"$deckbench" synth --out seq --frames 12 --seed 3 >/dev/null

# --- Results that must not pass -------------------------------------------------------------
# A folder without ground_truth.txt: nothing scored, no 1.000, exit 2 (no usable input).
mkdir -p noann && cp seq/*.jpg noann/
expect_rc 2 "$deckbench" eval noann --min-f1 0.5 --quiet
if grep -q "1\.000" out.txt err.txt; then cat out.txt; fail "eval printed 1.000 with nothing scored"; fi
grep -q "n/a" out.txt || fail "eval does not print n/a for metrics without a value"
grep -q "^deckbench eval: no usable input" err.txt || fail "no 'no usable input' message"
mkdir -p empty
expect_rc 2 "$deckbench" eval empty --min-f1 0.5 --quiet
# Only negative frames, none detected: F1 has no value, border-cut recall is n/a (not 0.000),
# and --min-f1 cannot be met.
mkdir -p neg
printf 'Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\tTargetAngle\n' >neg/ground_truth.txt
python3 - <<'PY'
import struct, zlib
def png(path, w, h, depth=8, value=128):  # a plain grey PNG without any image library
    raw = b"".join(b"\0" + (bytes([value]) * w if depth == 8 else struct.pack(">H", value * 257) * w)
                   for _ in range(h))
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
for i in range(3):
    png(f"neg/blank{i}.png", 64, 36)
    open("neg/ground_truth.txt", "a").write(f"blank{i}.png\t0\t0\t0\t0\t0\t0\n")
png("deep16.png", 32, 32, depth=16)
PY
expect_rc 0 "$deckbench" eval neg --quiet --json neg.json
grep -q "recall n/a (0 found)" out.txt || { cat out.txt; fail "border-cut recall without border-cut frames is not n/a"; }
python3 - <<'PY' || fail "eval JSON: ratios without a denominator must be null"
import json
m = json.load(open("neg.json"))["overall"]
assert m["frames"] == 3 and m["tn"] == 3, m
for k in ("f1", "precision", "recall", "recall_border_cut", "center_error_px_median"):
    assert m[k] is None, (k, m[k])
assert m["fp_rate_no_target"] == 0.0
PY
expect_rc 4 "$deckbench" eval neg --quiet --min-f1 0.5
# run on a single file it cannot use: no usable input.
expect_rc 2 "$deckbench" run deep16.png --quiet
grep -q "deep16.png" err.txt || fail "the unusable file is not named"

# --- Outputs that must not be lost ----------------------------------------------------------
# A video's overlays: one image per frame.
"$deckbench" run seq --quiet --video seq.avi >/dev/null
expect_rc 0 "$deckbench" run seq.avi --quiet --overlays ov_video --csv video.csv
frames=$(($(wc -l <video.csv) - 1))
[ "$frames" -eq 12 ] || fail "video read back with $frames frames, expected 12"
images=$(find ov_video -name '*.jpg' | wc -l)
[ "$images" -eq "$frames" ] || fail "$images overlays for a $frames-frame video"
# Two input folders with the same name: both kept, told apart by their parents.
mkdir -p a/seq b/seq
cp seq/frame000[0-2].jpg a/seq/ && cp seq/frame000[3-5].jpg b/seq/
expect_rc 0 "$deckbench" run a/seq b/seq --quiet --overlays ov_two --csv two.csv
[ "$(find ov_two -name '*.jpg' | wc -l)" -eq 6 ] || { find ov_two; fail "overlays of same-named inputs overwrote each other"; }
[ -d ov_two/a_seq ] && [ -d ov_two/b_seq ] || { ls ov_two; fail "same-named inputs not told apart by their parent folder"; }
# A folder with a ground_truth.txt that lists only some frames: run processes every image and
# does not read the annotations.
mkdir -p part && cp seq/*.jpg part/
head -3 seq/ground_truth.txt >part/ground_truth.txt
printf 'gone.jpg\t0\t0\t0\t0\t0\t0\n' >>part/ground_truth.txt
expect_rc 0 "$deckbench" run part --quiet --csv part.csv
[ "$(($(wc -l <part.csv) - 1))" -eq 12 ] || fail "run dropped frames the annotation file does not list"
if grep -q "listed but not found\|has no row" err.txt; then fail "run warned about annotations"; fi
# '-' is standard output, not a file named '-'.
expect_rc 0 "$deckbench" run seq --quiet --csv -
[ ! -e ./- ] || fail "--csv - created a file named '-'"
head -1 out.txt | grep -q "^file,found,cx,cy,width,height,angle_deg,confidence,ms,error" || fail "--csv - did not write the CSV on stdout"
[ "$(($(wc -l <out.txt) - 1))" -eq 12 ] || fail "stdout holds more than the CSV"
expect_rc 0 "$deckbench" run seq --quiet --json -
python3 -c "import json,sys; j=json.load(open('out.txt')); assert len(j['frames'])==12" || fail "--json - is not JSON on stdout"
[ ! -e ./- ] || fail "--json - created a file named '-'"
expect_rc 1 "$deckbench" run seq --quiet --json - --csv -

# --- Bad input named, not hidden ------------------------------------------------------------
mkdir -p bad && cp seq/frame000[0-3].jpg bad/
python3 - <<'PY'
data = open("bad/frame0001.jpg", "rb").read()
open("bad/frame0001.jpg", "wb").write(data[: len(data) * 6 // 10])        # truncated
data = open("bad/frame0002.jpg", "rb").read()
sos = data.find(b"\xff\xda")
open("bad/frame0002.jpg", "wb").write(data[:sos] + b"\x01\x02\x03" + data[sos:])  # corrupt
PY
expect_rc 0 "$deckbench" run bad --quiet --csv bad.csv
python3 - <<'PY' || fail "decoder warnings not in the CSV error column"
import csv
rows = {r["file"].split("/")[-1]: r for r in csv.DictReader(open("bad.csv"))}
assert rows["frame0001.jpg"]["error"] == "truncated", rows["frame0001.jpg"]
assert rows["frame0002.jpg"]["error"] == "corrupt", rows["frame0002.jpg"]
assert "Corrupt JPEG data" in rows["frame0002.jpg"]["error_message"]
assert rows["frame0000.jpg"]["error"] == "" and rows["frame0003.jpg"]["error"] == ""
PY
grep -q "bad/frame0001.jpg: Premature end of JPEG file" err.txt || { cat err.txt; fail "truncated JPEG not named"; }
grep -q "bad/frame0002.jpg: Corrupt JPEG data" err.txt || fail "corrupt JPEG not named"
if grep -q "^Corrupt JPEG data" err.txt; then fail "libjpeg printed an anonymous warning"; fi
grep -Eq "truncated 1, corrupt 1; decoder warnings [2-9]" out.txt || { cat out.txt; fail "summary does not count the decoder warnings"; }

# --- Everyday use ---------------------------------------------------------------------------
expect_rc 0 "$deckbench" run seq/frame0001.jpg
grep -Eq "frame0001.jpg: (deck at \([0-9.]+, [0-9.]+\) px, axes [0-9.]+ x [0-9.]+ px, angle -?[0-9.]+ deg, confidence [0-9.]+|no deck found) \([0-9.]+ ms\)" out.txt || { cat out.txt; fail "a single image does not print the deck found"; }
# --track on a video, and --jobs N gives the output of --jobs 1.
expect_rc 0 "$deckbench" run seq.avi --quiet --track --csv track.csv
python3 - <<'PY' || fail "--track CSV"
import csv
rows = list(csv.DictReader(open("track.csv")))
assert len(rows) == 12
assert all(r["track_status"] in ("detected", "predicted", "lost") for r in rows), rows[0]
assert any(r["track_status"] == "detected" for r in rows)
t = [float(r["t_s"]) for r in rows]
assert all(b > a for a, b in zip(t, t[1:])), t
PY
for j in 1 3; do
  expect_rc 0 "$deckbench" run seq a/seq b/seq seq.avi --quiet --track --jobs $j --csv jobs$j.csv --print
  cut -d, -f9 --complement jobs$j.csv >jobs$j.noms
  sed -E 's/\(([0-9.]+) ms\)//' out.txt >print$j.txt
done
cmp -s jobs1.noms jobs3.noms || { diff jobs1.noms jobs3.noms | head; fail "--jobs 3 output differs from --jobs 1"; }
cmp -s print1.txt print3.txt || { diff print1.txt print3.txt | head; fail "--jobs 3 printed lines differ from --jobs 1"; }
# help, help CMD, errors prefixed with the command, readable ranges.
expect_rc 0 "$deckbench" help
for c in eval run synth sim; do
  grep -Eq "^  $c +[A-Z]" out.txt || { cat out.txt; fail "deckbench help does not list the command $c"; }
done
expect_rc 0 "$deckbench" help run
grep -q -- "--track" out.txt || fail "deckbench help run does not show run's options"
expect_rc 1 "$deckbench" help nosuch
grep -q "^deckbench help: no command 'nosuch'" err.txt || fail "help on an unknown command"
expect_rc 1 "$deckbench" eval seq --jobs 0
grep -q "^deckbench eval: --jobs: 0 is not in \[1, 256\]" err.txt || { cat err.txt; fail "CLI error not prefixed with the command or range unreadable"; }
expect_rc 1 "$deckbench" run seq --no-such-flag
grep -q "^deckbench run: " err.txt || { cat err.txt; fail "run's CLI error not prefixed"; }
"$deckbench" help eval >help.txt
grep -q -- "--min-f1.*\[0, 1\]" help.txt || fail "help does not show --min-f1's range as [0, 1]"
if grep -q "in \[[0-9.e-]* - " help.txt; then fail "help still shows CLI11's 'in [a - b]' ranges"; fi

# --- Pictures a person can read -------------------------------------------------------------
cat >png.py <<'PY'
import struct, sys, zlib
def read_png(path):  # 8-bit RGB PNGs as OpenCV writes them: (w, h, rows of (r, g, b))
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype == 2, (depth, ctype)
        idat += body if kind == b"IDAT" else b""
        pos += 12 + n
    raw, rows, prev, stride = zlib.decompress(idat), [], bytearray(w * 3), w * 3
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b, c = prev[i], prev[i - 3] if i >= 3 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[3 * x:3 * x + 3]) for x in range(w)])
        prev = line
    return w, h, rows
PY
# Contact sheet: a legend band (its red "wrong" swatch) above the tiles, a caption under each.
expect_rc 0 "$deckbench" eval seq --quiet --overlays ov_eval
python3 - <<'PY' || fail "contact sheet without a legend or captions"
from png import read_png
w, h, rows = read_png("ov_eval/seq_sheet.png")
tile_h, pad = 108, 4  # one row of 12 tiles here
assert h >= tile_h + 2 * pad + 50, (w, h)  # a legend band above, a caption row below
legend = [px for row in rows[:h - tile_h - 2 * pad - 16] for px in row]
assert (255, 0, 0) in legend, "no red swatch in the legend band"
band = rows[h - 16:]  # the captions under the tiles
dark = sum(1 for row in band for px in row[:190] if max(px) < 90)
assert dark > 20, f"no caption text under the first tile ({dark} dark pixels)"
PY
# Sim: the touchdown vertical speed in the summary, units in the trace's columns, s and s* in
# the onboard video.
expect_rc 0 "$deckbench" sim --runs 1 --seed 1 --trace trace.csv --video sim.avi --frames-dir simfr --plot-opencv --plot sim.png
grep -Eq "touchdown v_rel horiz med [0-9.]+ m/s, vert med [0-9.]+ p95 [0-9.]+ m/s" out.txt || { cat out.txt; fail "sim summary without the touchdown vertical speed"; }
head -1 trace.csv | grep -q "^t_s,state,track,servo_ok,dx_m,dy_m,dz_m,vrx_m_s,vry_m_s,vrz_m_s,pitch_deg,cmd_vx_m_s" || fail "trace columns without units"
python3 - <<'PY' || fail "sim video frames do not show s* beside s"
import glob
from png import read_png
frames = sorted(glob.glob("simfr/frame*.png"))
assert len(frames) > 20
w, h, rows = read_png(frames[len(frames) // 2])
inset = [px for row in rows[h - 136:h - 6] for px in row[w - 206:w - 6]]
cyan = sum(1 for r, g, b in inset if b > 200 and g > 200 and r < 60)
yellow = sum(1 for r, g, b in inset if r > 200 and g > 180 and b < 60)
assert cyan > 30 and yellow > 10, (cyan, yellow)
PY
echo "deckbench new-user checks: all passed"
