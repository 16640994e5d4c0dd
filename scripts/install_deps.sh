#!/usr/bin/env bash
# Installs the Debian packages mrm-ftc needs that are not installed yet (apt-get; root or sudo).
# gcc-arm-none-eabi to qemu-system-arm are the joint modules' firmware (docs/embedded.md): the ARM cross compiler with
# newlib and its C++ library, and QEMU's Cortex-M machines. linux-perf is for bench/lockstep_profile.sh.
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libxsimd-dev libyaml-cpp-dev libmuparser-dev libcli11-dev
          nlohmann-json3-dev libfmt-dev googletest libgtest-dev libgmock-dev libbenchmark-dev libmujoco-dev liburdfdom-dev
          libboost-math-dev libpagmo-dev libopenmpi-dev openmpi-bin
          python3 python3-matplotlib python3-numpy
          python3-dev pybind11-dev python3-pybind11 python3-pytest python3-pandas python3-yaml
          clang-14 libclang-rt-14-dev clang-format-14 clang-tidy-14
          gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm linux-perf)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
