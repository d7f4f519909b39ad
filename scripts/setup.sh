#!/usr/bin/env bash
# Installs what deck needs on a Debian machine (only what is missing) and builds it.
# Idempotent: a second run installs nothing and rebuilds only what changed.
#   scripts/setup.sh [build-dir]      (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"

packages=(
  build-essential cmake ninja-build ccache pkg-config python3 python3-venv python3-dev
  libopencv-dev libvisp-dev libceres-dev libeigen3-dev libapriltag-dev libbenchmark-dev
  libgtest-dev pybind11-dev libcli11-dev nlohmann-json3-dev clang-format
  libjpeg-dev libavformat-dev libavcodec-dev libswscale-dev libavutil-dev
  clang libclang-rt-14-dev libomp-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

# The build runs mavgen (pymavlink's MAVLink generator) to make the MAVLink C headers: a small
# venv of its own, next to the sources, which cmake/DeckMavlink.cmake picks up.
venv_build="$root/.venv-build"
if ! cmp -s "$root/scripts/requirements-build.txt" "$venv_build/requirements-build.txt" ||
  ! "$venv_build/bin/python" -c "import pymavlink" 2>/dev/null; then
  echo "setup: $venv_build (pymavlink for mavgen)"
  [ -x "$venv_build/bin/python" ] || python3 -m venv "$venv_build"
  "$venv_build/bin/python" -m pip install -q --disable-pip-version-check \
    -r "$root/scripts/requirements-build.txt"
  cp "$root/scripts/requirements-build.txt" "$venv_build/requirements-build.txt"
fi

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -j"$(nproc)"
