#!/usr/bin/env bash
# Installs every build, test and plotting dependency of capnmm from Debian (bookworm) packages.
# Idempotent: re-running only re-checks. The single place where the package list lives.
set -euo pipefail

PACKAGES=(
  g++ make cmake pkg-config       # toolchain
  libeigen3-dev                   # Eigen: small fixed-size vectors (Vec2)
  libpolyclipping-dev             # Clipper 6.4: integer boolean ops/offsets (water fusion)
  libboost-dev                    # Boost.Polygon: segment Voronoi diagram (air-disk fit test)
  nlohmann-json3-dev              # nlohmann-json: CLI input/output
  pybind11-dev python3-dev        # pybind11: the Python module _capnmm
  libgtest-dev python3-pytest     # GoogleTest and pytest: tests
  python3-numpy python3-matplotlib  # scripts and plots
  yade                            # YADE 2023.02a (/usr/bin/yade is its yade-double build): tests/python/test_yade_host.py runs capnmm inside real YADE
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "install_deps.sh: run as root (or install sudo)" >&2; exit 1; }
  SUDO="sudo"
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -eq 0 ]; then
  echo "install_deps.sh: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
echo "install_deps.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
