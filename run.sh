#!/usr/bin/env bash
# seeksim set-up, build and run.
#   ./run.sh            install missing Debian packages, build, run the default demo
#                       (every scene rendered, then the closed-loop green-box search)
#   ./run.sh test       same set-up, then the whole test suite with ctest
#   ./run.sh bench ...  same set-up, then `seeksim bench ...`
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config ccache
  libmujoco-dev libosmesa6-dev libegl-dev libgl-dev libegl1 libgl1-mesa-dri
  libeigen3-dev libopencv-dev libpcl-dev libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libtbb-dev gnuplot-nox)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run.sh: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build build -j"$(nproc)"
}

install_missing
[ "${1:-}" = "--install-only" ] && exit 0
build
case "${1:-demo}" in
  demo) ./build/seeksim demo --out out/demo ;;
  test) cd build && ctest --output-on-failure -j"$(nproc)" ;;
  bench) shift; ./build/seeksim bench "$@" ;;
  *) echo "run.sh: unknown command '$1' (use: ./run.sh, ./run.sh test, ./run.sh bench render)" >&2; exit 2 ;;
esac
