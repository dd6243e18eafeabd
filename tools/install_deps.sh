#!/usr/bin/env bash
# Installs the Debian 12 packages deformplan needs that are missing (works as root, or as a
# user with sudo; with DEFORMPLAN_FUZZ_DEPS=1 also clang and libFuzzer for tools/sanitize.sh),
# then the npm packages of the report page (tools/report: three.js, esbuild, playwright-core;
# `npm ci` from package-lock.json) and builds its player bundle. Prints nothing from apt when
# everything is already installed.
set -euo pipefail

DEPS=(cmake g++ make pkg-config
      libceres-dev libeigen3-dev libgoogle-glog-dev libgflags-dev
      libembree-dev libtbb-dev libassimp-dev assimp-testmodels
      libspectra-dev libtet1.5-dev nlohmann-json3-dev libtinygltf-dev libpng-dev
      chromium  # The report page's browser test (driven by playwright-core, never downloaded).
      libgtest-dev libgmock-dev libbenchmark-dev
      coinor-libipopt-dev  # Ipopt: test-only reference solver for the QCQP.
      slurmctld slurmd slurm-client munge)  # The sweep's test on a private one-node Slurm.
# The sanitizer and libFuzzer build (tools/sanitize.sh) only: Debian's clang and its runtimes.
if [ "${DEFORMPLAN_FUZZ_DEPS:-0}" = 1 ]; then
  DEPS+=(clang libclang-rt-dev)
fi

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

# The report page's player (tools/report/dist/report_viewer.js, which report.html inlines) and
# the browser test's driver. npm is part of Node.js; without it report.html cannot be written.
REPORT="$(dirname "${BASH_SOURCE[0]}")/report"
if command -v npm >/dev/null; then
  if [ ! -f "$REPORT/dist/report_viewer.js" ] || [ "$REPORT/package-lock.json" -nt "$REPORT/dist/report_viewer.js" ] \
     || [ "$REPORT/viewer.js" -nt "$REPORT/dist/report_viewer.js" ]; then
    echo "== deformplan: npm ci and npm run build in tools/report"
    (cd "$REPORT" && npm ci --no-audit --no-fund --loglevel=error && npm run --silent build)
  fi
else
  echo "warning: npm not found; report.html (deformplan_export --format=report) needs Node.js and npm" >&2
fi
