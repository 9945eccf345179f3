#!/usr/bin/env bash
# Installs the Debian 12 packages Tino builds and tests with. A no-op when they
# are all present; it never downloads anything but Debian packages.
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config
  libboost-dev          # Spirit X3 (KB grammar), Asio (Pioneer link, simulator)
  libfmt-dev            # formatting everywhere
  libcli11-dev          # command-line tools
  doctest-dev           # unit tests
  nlohmann-json3-dev    # FOE/plan JSON output, calibration files
  graphviz              # renders the FOE DOT in a test
  libopencv-dev         # stereo: StereoBM, image I/O
  libfuzzylite-dev      # Saphira-style fuzzy behaviors
  libeigen3-dev         # localisation: the pose filter's matrices
  clang libclang-rt-14-dev  # libFuzzer targets
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "setup: installing ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
