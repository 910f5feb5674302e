#!/usr/bin/env bash
# Install every Debian 12 package rockfrac needs to build, test and make its figures.
# Idempotent: packages already installed are skipped, and apt is not touched at all
# when nothing is missing, so a second run takes well under a second.
#
#   bash scripts/install-deps.sh             # as root (or with sudo available)
#   bash scripts/install-deps.sh --with-mpi  # also OpenMPI, for `mpirun -np N rockfrac sweep`
#
# Why each package is here:
#   g++ cmake make pkg-config   the toolchain (C++20, CMake >= 3.25)
#   libcgal-dev                 Voronoi tessellation of the grain seeds (one source file)
#   libosmesa6-dev              offscreen OpenGL (llvmpipe) for the frame renderer
#   libimgui-dev                Dear ImGui for the headless overlay (backend compiled from third_party/)
#   libpng-dev                  PNG frames and image diffs
#   zlib1g-dev                  crc32 checksums of checkpoint.bin and of PNG chunks read
#   libgtest-dev libgmock-dev   GoogleTest
#   libtomlplusplus-dev         the TOML parser for scenario files (toml++ 3.3, header-only)
#   nlohmann-json3-dev          summary.json written and read back by sweeps (header-only)
#   ffmpeg                      animation.mp4 / .gif from the PNG frames (optional at run time)
#   gnuplot-nox                 the reproduction figures (force-displacement, DIF plots)
#   fonts-dejavu-core           the font gnuplot's pngcairo terminal draws its labels with
#   ccache                      faster rebuilds on 2 cores (used automatically when present)
#   libcpp-httplib-dev          the HTTP server of `--serve`, the live web view (a shared library)
#   chromium                    the headless browser of the live-view page test (large, ~300 MB)
# Only with --with-mpi (an optional extra: without it everything but the MPI sweep builds and
# tests, and a cluster brings its own MPI; docs/scaling.md):
#   openmpi-bin libopenmpi-dev  mpirun and the MPI library of the MPI sweep (app/study/sweep_mpi.h)
set -euo pipefail

with_mpi=0
for arg in "$@"; do
  case "$arg" in
    --with-mpi) with_mpi=1 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-deps: unknown option '$arg' (--with-mpi, --help)" >&2; exit 2 ;;
  esac
done

packages=(
  g++ cmake make pkg-config
  libcgal-dev libosmesa6-dev libimgui-dev libpng-dev zlib1g-dev
  libgtest-dev libgmock-dev libtomlplusplus-dev nlohmann-json3-dev
  ffmpeg gnuplot-nox fonts-dejavu-core ccache
  libcpp-httplib-dev chromium
)
if [ "$with_mpi" -eq 1 ]; then packages+=(openmpi-bin libopenmpi-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# --no-install-recommends keeps ffmpeg and gnuplot from pulling in desktop stacks.
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
