#!/usr/bin/env bash
# Installs TriMPS's build and run dependencies from Debian 12's archive.
# Idempotent: packages already present are not touched and nothing is downloaded.
# The per-package Trilinos -dev packages leave CMake configs unresolved, hence trilinos-all-dev;
# the scotch -dev packages are needed at link time; HDF5 must be the OpenMPI build that Trilinos
# links (never libhdf5-dev alongside: two HDF5 libraries in one process clash). clang-format (14 on
# Debian 12) is what scripts/check-format.sh checks the C++ style with.
set -euo pipefail

packages=(
  build-essential cmake git clang-format
  trilinos-all-dev libptscotch-dev libscotch-dev libhdf5-openmpi-dev
  openmpi-bin libgtest-dev libpng-dev nlohmann-json3-dev libyaml-cpp-dev
  python3-matplotlib python3-h5py python3-numpy python3-yaml
)
# ParaView (pvpython) is optional: the output test uses it as a real client when present.
# It is installed without recommends, as measured on Debian 12.
viewer_packages=()
if [[ "${TRIMPS_WITH_PARAVIEW:-0}" == "1" ]]; then
  viewer_packages=(paraview python3-paraview)
fi

missing_of() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(missing_of "${packages[@]}")
mapfile -t missing_viewer < <(missing_of "${viewer_packages[@]}")

if [[ ${#missing[@]} -eq 0 && ${#missing_viewer[@]} -eq 0 ]]; then
  echo "install-dependencies: all packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "install-dependencies: installing ${missing[*]}"
  $SUDO apt-get install -y -q "${missing[@]}"
fi
if [[ ${#missing_viewer[@]} -gt 0 ]]; then
  echo "install-dependencies: installing ${missing_viewer[*]}"
  $SUDO apt-get install -y -q --no-install-recommends "${missing_viewer[@]}"
fi
