#!/usr/bin/env bash
# Installs the Debian 12 packages deformplan needs that are missing. Works as root, or as a
# user with sudo. Prints nothing when everything is already installed.
set -euo pipefail

DEPS=(cmake g++ make pkg-config
      libceres-dev libeigen3-dev libgoogle-glog-dev libgflags-dev
      libembree-dev libtbb-dev libassimp-dev assimp-testmodels
      libspectra-dev libtet1.5-dev nlohmann-json3-dev libpng-dev
      libgtest-dev libgmock-dev libbenchmark-dev
      coinor-libipopt-dev)  # Ipopt: test-only reference solver for the QCQP.

missing=()
for p in "${DEPS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "== deformplan: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: not root and no sudo to install: ${missing[*]}" >&2; exit 1; }
    SUDO="sudo"
  fi
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
