#!/usr/bin/env bash
# Installs the Debian packages dsmcl needs, only those missing; does nothing
# when all are there. Safe to run any number of times.
set -euo pipefail
packages=(build-essential cmake pkg-config ccache
          libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libyaml-cpp-dev
          libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
          libbz2-dev liblz4-dev libzstd-dev libsqlite3-dev  # bag readers (ROS 1, ROS 2 MCAP and SQLite3)
          python3                                    # the oracle tests' db3 writer (tests/oracles)
          libceres-dev                               # calibration's joint refinement and covariance (issue 32)
          libpng-dev                                 # PNG written without OpenCV's imgcodecs (start-up)
          libplplot-dev plplot-driver-cairo          # dsmcl plot
          slurmctld slurmd slurm-client munge)       # the Slurm test (a cluster on localhost)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node and npm for the oracle tests (tests/oracles, ctest label node): Debian's
# packages only where no node is on the PATH (a NodeSource node bundles npm,
# and Debian's npm package would conflict with it).
command -v node > /dev/null || missing+=(nodejs)
command -v npm > /dev/null || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
