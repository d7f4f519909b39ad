#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer on):
# builds build-asan with DECK_SANITIZE=ON (libraries, tools and tests; no benchmarks) and runs
# every ctest there. Idempotent and incremental: the folder is reused across runs.
#   scripts/sanitize.sh [build-dir]      (default: build-asan)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-asan}"
start=$(date +%s)

# Configured every run (idempotent; ninja rebuilds only what the flags change).
# -O1: fast enough to run the suite, keeps stacks readable; -g1: line tables only.
# EIGEN_MALLOC_ALREADY_ALIGNED=1: under ASan, Eigen switches to its hand-made aligned malloc
# (it sees __SANITIZE_ADDRESS__), while the prebuilt libceres uses plain malloc; Eigen objects
# allocated in one and freed in the other (ceres::GradientChecker results) then corrupt the
# heap. glibc's and ASan's malloc are both 16-byte aligned on x86-64, so the release-build
# setting is right here too.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG -DEIGEN_MALLOC_ALREADY_ALIGNED=1" \
  -DDECK_SANITIZE=ON -DDECK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
built=$(date +%s)

export DECK_DATASET_DIR="${DECK_DATASET_DIR:-$root/../shared/datasets/mbzirc}"
# Any finding fails the test that produced it; leaks are reported at exit of each test.
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
# OpenCV offers a file it cannot open to its gPhoto2 backend, which probes USB cameras and
# leaks libusb device lists on every attempt (third-party, not deck's; see docs/robustness.md).
export OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0
# install_consumer builds a project against the installed (sanitized) libraries: it links
# with the sanitizer runtimes too (CMake takes LDFLAGS on the consumer's first configure).
export LDFLAGS="-fsanitize=address,undefined ${LDFLAGS:-}"
(cd "$build" && ctest --output-on-failure -j"$(nproc)" --timeout 1800)
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
