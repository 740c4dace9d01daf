#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a running IA Studio:
# installs the Debian packages that are missing (idempotent, no prompts), configures and builds
# Release into build/, then opens the GUI ("gui [MODEL]") or runs every test through ctest ("test").
set -euo pipefail

mode=${1:-}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build"

packages=(
  cmake ninja-build g++ pkg-config git
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev libocct-data-exchange-dev
  libvtk9-dev qt6-base-dev libqt6opengl6-dev
  liblpsolve55-dev libgtest-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libboost-dev liblemon-dev
  libeigen3-dev libsuitesparse-dev
  libosmesa6-dev libegl-dev libgl-dev xvfb xauth
  gmsh gmsh-doc clang-format coinor-cbc python3
)

case "$mode" in
  gui | test) ;;
  *)
    echo "usage: cmake/setup.sh gui [MODEL] | test" >&2
    exit 2
    ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
# CI sets IASTUDIO_WERROR=ON (.ci/run); a user's build only warns.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DIASTUDIO_WERROR="${IASTUDIO_WERROR:-OFF}"
cmake --build "$build" --parallel "$jobs"

if [ "$mode" = gui ]; then
  model=${2:-example:cam-shaft}
  if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "setup: no display (DISPLAY is not set); the GUI needs one, e.g. run: xvfb-run -a $build/app/iastudio $model" >&2
    exit 1
  fi
  exec "$build/app/iastudio" "$model"
fi

cd "$build"
exec ctest --output-on-failure --parallel "$jobs"
