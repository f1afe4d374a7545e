#!/usr/bin/env bash
# Installs the Debian packages viscon needs to build, test and run its demo.
# Idempotent: when every package is already installed it prints nothing and exits at once;
# otherwise it runs `apt-get update` once and installs only what is missing.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config git ccache
  clang libclang-rt-14-dev
  libeigen3-dev
  libcgal-dev libgmp-dev libmpfr-dev
  liborocos-kdl-dev
  libopencv-dev
  libvisp-dev
  libcairo2-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libtbb-dev libgoogle-perftools-dev
  libmujoco-dev libqhull-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  libgtest-dev googletest libgmock-dev libbenchmark-dev python3-matplotlib
  chromium
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml
  python3-distributed slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
