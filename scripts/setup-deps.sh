#!/usr/bin/env bash
# Installs the Debian 12 packages OriStudio builds and runs with.
# Idempotent: prints nothing and exits 0 when every package is already installed.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config git
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev
  libvtk9-dev
  libyaml-cpp-dev catch2
  libspectra-dev libsuitesparse-dev
  libmumps-seq-dev libopenblas-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libsvgpp-dev libboost-dev libcgal-dev libgmp-dev libmpfr-dev libtinyobjloader-dev
  mpi-default-dev mpi-default-bin   # VTK needs MPI::MPI_C; mpirun runs ensembles on MPI ranks (docs/ensembles.md)
  xvfb xauth mesa-utils libgl1-mesa-dri
  ffmpeg
  clang libclang-rt-14-dev llvm
  clang-format                      # ctest arch:format checks the layout of every C++ file
  # chromium   # optional, not for CI: scripts/check-origami-simulator.sh opens FOLD exports in Origami Simulator
)
missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "setup-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup-deps: done"
