#!/usr/bin/env bash
# Installs what mvcs needs to build, test and benchmark on Debian 12. Idempotent: it
# installs only packages that are missing, so a second run does nothing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  liblmdb-dev libzstd-dev libcrypto++-dev libxxhash-dev
  libopenmesh-dev libnanoflann-dev libeigen3-dev
  libcli11-dev libosmesa6-dev libpng-dev libgtest-dev
  git zstd python3 python3-numpy strace
  nlohmann-json3-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi
