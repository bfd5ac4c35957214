#!/usr/bin/env bash
# Installs the Debian packages dsmcl needs, only those missing; does nothing
# when all are there. Safe to run any number of times.
set -euo pipefail
packages=(build-essential cmake pkg-config ccache
          libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libyaml-cpp-dev
          libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
          libbz2-dev liblz4-dev
          libceres-dev                               # calibration's joint refinement and covariance (issue 32)
          libpng-dev                                 # PNG written without OpenCV's imgcodecs (start-up)
          libplplot-dev plplot-driver-cairo          # dsmcl plot
          slurmctld slurmd slurm-client munge)       # the Slurm test (a cluster on localhost)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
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
