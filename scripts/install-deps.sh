#!/usr/bin/env bash
# Installs the Debian 12 packages categorize needs. Idempotent: quick when all are present.
set -euo pipefail
packages=(
  cmake g++ make pkg-config git
  libode-dev libeigen3-dev
  libopencv-dev
  libnlopt-cxx-dev libtomlplusplus-dev libcli11-dev libfmt-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
  slurm-wlm munge  # for the Slurm array test (tests/batch/slurm.sh)
  file  # the report test checks image sizes
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
