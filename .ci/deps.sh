#!/usr/bin/env bash
# Install the Debian 12 packages mdsph needs to build, test and run (as root). Installs only what
# is missing, so it is fast on a machine that already has everything.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libvtk9-dev libboost-program-options-dev liblua5.4-dev doctest-dev
  python3-vtk9 python3-numpy python3-matplotlib python3-scipy
  clang libclang-rt-dev libomp-dev llvm # the sanitizer stage (.ci/sanitize.sh) and tests/fuzz
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "deps: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
