#!/usr/bin/env bash
# Installs the Debian packages fibtree builds against, skipping those already present.
# Uses sudo when not root. Safe to run repeatedly. --fuzz: also clang-14 and libFuzzer (make fuzz);
# --slurm: also slurm-wlm and GNU parallel (make test-slurm).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libtbb-dev libeigen3-dev libfcl-dev libnanoflann-dev libompl-dev libbenchmark-dev
  libgtest-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev liburdfdom-dev libassimp-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  # Python module (python/): pybind11 and the system interpreter's numpy and pytest
  pybind11-dev python3-dev python3-numpy python3-pytest
  # URDF errors: urdfdom's console_bridge messages are captured into fibtree's line (issue 12)
  libconsole-bridge-dev
  # fibtree view: three.js r111 inlined into the pages; headless Chromium for the browser test
  libjs-three chromium-headless-shell
)
if [ "${1:-}" = "--fuzz" ]; then packages+=(clang-14 libclang-rt-14-dev); fi
# --slurm: a one-node Slurm cluster for make test-slurm; GNU parallel, the one-host campaign driver.
if [ "${1:-}" = "--slurm" ]; then packages+=(slurm-wlm parallel); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
