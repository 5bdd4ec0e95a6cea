#!/usr/bin/env bash
# Installs every Debian 12 package flock2 needs to build, test and run. Idempotent: quiet and
# quick when everything is already there. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev       # Bullet 3.24, single precision (pkg-config: bullet)
  libeigen3-dev       # Eigen 3.4, the model's vector math
  libgtest-dev        # GoogleTest, the test suite
  libcli11-dev        # CLI11, the command line
  libtomlplusplus-dev # toml++, scene files
  gnuplot-nox         # PNG figures (flock2 energy, spectra)
  libfftw3-dev        # FFTW3, the STFT of the frequency analysis
  libassimp-dev       # assimp, mesh files (OBJ, glTF, STL, PLY, FBX) for obstacles
  libosmesa6-dev      # OSMesa: off-screen OpenGL 3.3 core on llvmpipe (flock2 render)
  libpng-dev          # libpng: rendered frames as PNG
  ffmpeg              # frames -> MP4 (flock2 render)
  libhdf5-dev         # HDF5 1.10 (C API), H5MD trajectories (output.trajectory_format)
  python3-dev         # Python 3.11 headers, the Python module flock2
  pybind11-dev        # pybind11, the Python module's bindings
  python3-numpy       # NumPy, the module's arrays
  python3-pytest      # pytest, the Python tests (run by ctest)
  python3-h5py        # h5py, the tests and example that read H5MD trajectories
  python3-matplotlib  # matplotlib, the Python quickstart's figures
)
# Optional extras a tool asks for (tools/fuzz.sh: clang and its OpenMP runtime).
read -r -a extra <<<"${FLOCK2_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
