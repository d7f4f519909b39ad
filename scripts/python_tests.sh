#!/usr/bin/env bash
# Builds and installs the Python package `deck` into a project-local venv and runs its pytest
# suite (which also executes the notebooks). Incremental: the venv (.venv) and the CMake build
# folder (build/py) are reused, and ccache caches the C++ objects.
#
#   scripts/python_tests.sh              # install + all Python tests
#   scripts/python_tests.sh -k detector  # extra args go to pytest
#   scripts/python_tests.sh python/tests/test_sweep.py   # only these test files
#   DECK_PY_SKIP_NOTEBOOKS=1 scripts/python_tests.sh   # skip the notebook runs
#   DECK_DATASET_DIR=/data/mbzirc scripts/python_tests.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${DECK_VENV:-$ROOT/.venv}"
PY="${PYTHON:-python3}"

if [[ ! -x "$VENV/bin/python" ]]; then
  echo "== creating $VENV"
  "$PY" -m venv "$VENV"
fi
VPY="$VENV/bin/python"

# Build requirements are installed in the venv and the build runs without isolation, so
# that the CMake cache (which records where pybind11 lives) stays valid between runs.
need=()
"$VPY" -c "import scikit_build_core" 2>/dev/null || need+=("scikit-build-core>=0.10")
"$VPY" -c "import pybind11" 2>/dev/null || need+=("pybind11>=2.12")
"$VPY" -c "import numpy, pytest, nbclient, nbformat, ipykernel, matplotlib" 2>/dev/null ||
  need+=(numpy pytest nbclient nbformat ipykernel matplotlib)
# RotorPy: the outside cross-check of the simulator's quadrotor (python/tests/test_rotorpy.py).
"$VPY" -c "import rotorpy" 2>/dev/null || need+=("rotorpy==3.0.0")
# pymavlink: the independent MAVLink decoder of the companion tests (test_mavlink_companion.py).
"$VPY" -c "import pymavlink" 2>/dev/null || need+=("pymavlink==2.4.50")
# ray, pyarrow, tqdm: deck sweep / deck.scale on Ray, its Parquet table and progress bar
# (test_sweep.py, test_scale_ray.py, test_scale_cluster.py). Optional for the package itself.
"$VPY" -c "import ray" 2>/dev/null || need+=("ray==2.60.0")
"$VPY" -c "import pyarrow, tqdm" 2>/dev/null || need+=(pyarrow tqdm)
if ((${#need[@]})); then
  echo "== installing ${need[*]}"
  "$VPY" -m pip install -q --disable-pip-version-check "${need[@]}"
fi

echo "== pip install $ROOT (build folder $ROOT/build/py)"
CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-2}" \
  "$VPY" -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps "$ROOT"

# Test files among the arguments (FILE.py or FILE.py::TEST, relative to where the script was
# called or to the repository root) run alone; without any, the whole suite runs.
args=() paths=0
for a in "$@"; do
  f=${a%%::*}
  if [[ $f == *.py ]]; then
    if [[ $f != /* && -e $f ]]; then a="$PWD/$a"; elif [[ $f != /* && -e $ROOT/$f ]]; then a="$ROOT/$a"; fi
    paths=1
  fi
  args+=("$a")
done
((paths)) || args=("$ROOT/python/tests" "${args[@]}")

# Run from outside the source tree so that the installed package is imported, not python/.
cd "$ROOT/python/tests"
export DECK_REPO_ROOT="$ROOT"
echo "== pytest"
exec "$VPY" -m pytest -c "$ROOT/pyproject.toml" --rootdir "$ROOT" "${args[@]}"
