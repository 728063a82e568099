#!/usr/bin/env bash
# Installs claydem's build and run dependencies from Debian 12's packages.
# Idempotent: packages already present are left alone; safe to run repeatedly.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev        # provides bullet-float64.pc (BT_USE_DOUBLE_PRECISION)
  libeigen3-dev
  libyaml-cpp-dev
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  python3-matplotlib   # plots, run with /usr/bin/python3
  python3-numpy python3-yaml  # the independent reference test (tests/reference)
  # Hardening (docs/hardening.md): clang with libFuzzer and the sanitizer runtimes, and
  # LLVM's OpenMP runtime with its Archer tool, which ThreadSanitizer understands.
  clang-14 libclang-rt-14-dev libomp-14-dev
  # a single-node Slurm for the sweep tests (tests/sweep, scripts/slurm-single-node.sh)
  slurmctld slurmd slurm-client munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
pkg-config --exists bullet-float64 || { echo "install-deps: bullet-float64.pc not found" >&2; exit 1; }
