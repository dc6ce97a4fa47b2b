#!/usr/bin/env bash
# Installs what mvcs needs on Debian 12. Idempotent: it installs only packages that are
# missing, so a second run does nothing.
#
#   bash scripts/setup.sh           what building and running `mvcs` needs
#   bash scripts/setup.sh --tests   that, and what the test suite and benchmarks need
#                                   (GoogleTest, git and strace to compare and kill with,
#                                   python3-numpy for the shared test tools, Blender
#                                   3.4 to record workflows with its own operators and
#                                   test the add-on, Xvfb to run it in a window)
set -euo pipefail
usage() { echo "usage: bash scripts/setup.sh [--tests]" >&2; exit 2; }
tests=0
for arg in "$@"; do
  case "$arg" in
    --tests) tests=1 ;;
    -h|--help) echo "usage: bash scripts/setup.sh [--tests]"; exit 0 ;;
    *) usage ;;
  esac
done
packages=(
  build-essential cmake pkg-config
  liblmdb-dev libzstd-dev liblzma-dev libcrypto++-dev libxxhash-dev
  libopenmesh-dev libnanoflann-dev libeigen3-dev
  libcli11-dev libosmesa6-dev libpng-dev
  nlohmann-json3-dev
)
if [ "$tests" = 1 ]; then
  packages+=(libgtest-dev git zstd python3 python3-numpy strace blender xvfb xauth)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi
