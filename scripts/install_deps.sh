#!/usr/bin/env bash
# Installs the Debian 12 packages formation-bench builds against, only those that are missing.
# Runs apt-get as root, or through sudo when not root. Safe to run again: it does nothing when all
# packages are present.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  libbullet-dev libfcl-dev libccd-dev libeigen3-dev
  libtorch-dev libopenblas0-pthread libblas-dev libdnnl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcairo2-dev zlib1g-dev
  python3
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-torch
  clang libclang-rt-14-dev
  ompl-demos sqlite3 libsqlite3-dev
  slurm-wlm munge
  strace
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "install_deps: missing packages (${missing[*]}) and neither root nor sudo is available" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
