#!/usr/bin/env bash
# Installs every Debian 12 package Waterline needs to build, test and run.
# Idempotent: packages already present are skipped by apt. Works as root (no sudo
# needed) or as a user with sudo.
#   packaging/install-deps.sh          build + test dependencies
#   packaging/install-deps.sh --bench  also the peers benchmarked in bench/
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates file
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6opengl6-dev qt6-qpa-plugins libqt6svg6 libgl-dev libglx-mesa0 libgl1-mesa-dri
  libvtk9-dev libpcl-dev liboctomap-dev libcgal-dev libgmp-dev libmpfr-dev
  libeigen3-dev libtbb-dev libembree-dev libnanoflann-dev libpcap-dev
  nlohmann-json3-dev libcli11-dev
  xvfb xauth fonts-dejavu-core clang-format-14
  help2man appstream desktop-file-utils man-db dpkg-dev poppler-utils
)
bench_packages=(python3 python3-open3d python3-numpy colmap pcl-tools octomap-tools meshlab hyperfine time)

if [[ "${1:-}" == "--bench" ]]; then packages+=("${bench_packages[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [[ "$(id -u)" != 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
