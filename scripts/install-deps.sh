#!/usr/bin/env bash
# Installs lipwalk's build and test dependencies from Debian 12's own archive (nothing else is
# downloaded). Safe to run again: apt-get skips what is already installed.
set -euo pipefail
packages=(
  build-essential cmake
  libmujoco-dev            # MuJoCo 2.2.2: the simulator and our kinematics
  libqhull-dev             # headers that MuJoCo's CMake package names in its include path
  libeigen3-dev            # Eigen 3.4: fixed-size and dense linear algebra
  libyaml-cpp-dev          # yaml-cpp: the one configuration file
  libcli11-dev             # CLI11: subcommands and flags with typed validation
  nlohmann-json3-dev       # nlohmann-json: JSON outputs of every subcommand
  libgtest-dev             # GoogleTest: the test suite
  libbenchmark-dev         # Google Benchmark: timing of the IK tick and the loop
  libalglib-dev            # ALGLIB: independent QP oracle, tests only
  python3-matplotlib       # `lipwalk report` / `experiment`: the plots (scripts/report.py)
  python3-numpy            # arrays for the plots of scripts/report.py
  libglfw3-dev             # GLFW: OpenGL context/window for `lipwalk video` and `lipwalk view`
  ffmpeg                   # encodes `lipwalk video` frames to MP4, writes viewer screenshots
  xvfb                     # a virtual X display: video and viewer tests run headless under it
  pybind11-dev             # pybind11: the Python module lipwalk (python/)
  python3-dev              # Python.h and the extension suffix for that module
  python3-distributed      # Dask's distributed scheduler: lipwalk.sweep on local or cluster workers
  python3-pytest           # the Python tests (tests/python, run by ctest)
  libzstd-dev              # zstd for Agility's libartl: `cmake -DLIPWALK_LLAPI_DIR=...` builds only
)
if [ "${LIPWALK_EXTRA_PACKAGES:-}" != "" ]; then
  # shellcheck disable=SC2206
  packages+=(${LIPWALK_EXTRA_PACKAGES})
fi
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "lipwalk: installing Debian packages: ${missing[*]}" >&2
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
