#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) in build-fuzz and runs each one for
# a fixed time on the committed seed corpus, then replays the committed regression inputs.
# New inputs go to build-fuzz/corpus/<target> (kept across runs, never committed); a crash,
# leak or timeout leaves its input in build-fuzz/artifacts/ and fails the script.
#   scripts/fuzz.sh [seconds-per-target]      (default: $DECK_FUZZ_SECONDS or 100; see
#   docs/robustness.md for the CI budget behind it)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
seconds="${1:-${DECK_FUZZ_SECONDS:-100}}"
targets=(detector annotations image video mavlink)
start=$(date +%s)

command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (scripts/setup.sh installs it)"; exit 1; }
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$root/fuzz" -B "$build" -G Ninja >/dev/null
fi
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
built=$(date +%s)

export OPENCV_LOG_LEVEL=ERROR
status=0
mkdir -p "$build/artifacts" "$build/logs"
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t"
  t0=$(date +%s)
  set +e
  "$build/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -seed=1 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" \
    "$build/corpus/$t" "$root/fuzz/corpus/$t" >"$build/logs/$t.log" 2>&1
  rc=$?
  set -e
  runs=$(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/logs/$t.log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$build/logs/$t.log" | tail -1 || true)
  if [ "$rc" -ne 0 ]; then
    echo "fuzz_$t: FAILED (exit $rc) after $(($(date +%s) - t0)) s; log $build/logs/$t.log:"
    grep -E -A12 'ERROR: |runtime error|deadly signal|Test unit written' "$build/logs/$t.log" \
      | grep -v '^\[ WARN' | head -40
    status=1
  else
    echo "fuzz_$t: ok, $runs runs in $(($(date +%s) - t0)) s ($cov)"
  fi
done

# Inputs that once failed stay as regression checks (run once each).
for dir in "$root"/fuzz/regressions/*/; do
  [ -d "$dir" ] || continue
  t=$(basename "$dir")
  if ! "$build/fuzz_$t" "$dir"* >"$build/logs/regressions_$t.log" 2>&1; then
    echo "fuzz_$t: a regression input fails again; log $build/logs/regressions_$t.log:"
    grep -E -A8 'ERROR: |runtime error|deadly signal' "$build/logs/regressions_$t.log" | head -20
    status=1
  fi
done
echo "fuzz: build $((built - start)) s, runs $(($(date +%s) - built)) s"
exit "$status"
