#!/usr/bin/env bash
# Installs every Debian package hribench needs. Idempotent: quiet when all are present.
# Usage: scripts/setup.sh [--slurm]   (--slurm also installs the one-node Slurm test cluster)
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git ca-certificates
  libeigen3-dev
  libopencv-dev libpcl-dev libsvm-dev libceres-dev
  libyaml-cpp-dev libcli11-dev catch2
  gnuplot-nox
  libvlfeat-dev libembree-dev libtbb-dev
  libcgal-demo
  nlohmann-json3-dev zlib1g-dev libpng-dev libjpeg-dev libssl-dev
  clang libclang-rt-14-dev clang-format ccache
  sctk libpocketsphinx-dev pocketsphinx-en-us espeak-ng flite festival festvox-kallpc16k festvox-us-slt-hts
  wordnet-dev wordnet-base
  # Only for the browser check of the reports (browser_check_test, `hribench report --check`,
  # make screenshots): headless Chromium and the font the reports and plots use.
  chromium fonts-dejavu-core
)
if [[ "${1:-}" == "--slurm" ]]; then
  PACKAGES+=(slurmctld slurmd slurm-client munge)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then SUDO="sudo"; else
    echo "setup.sh: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
  fi
fi
echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
log=$(mktemp)
if ! $SUDO apt-get update -qq >"$log" 2>&1; then
  echo "setup.sh: 'apt-get update' failed:" >&2; tail -n 20 "$log" >&2; exit 1
fi
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$log" 2>&1; then
  echo "setup.sh: 'apt-get install' failed for: ${missing[*]}" >&2; tail -n 30 "$log" >&2; exit 1
fi
rm -f "$log"
echo "setup.sh: done"
