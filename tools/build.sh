#!/usr/bin/env bash
# Configures and builds deformplan into ${BUILD_DIR:-build} (Release) on all cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# getconf, not nproc: GNU nproc honours OMP_NUM_THREADS and would serialize the build.
JOBS="$(getconf _NPROCESSORS_ONLN)"
BUILD_DIR="${BUILD_DIR:-build}"
# shellcheck disable=SC2086  # CMAKE_ARGS is word-split on purpose
mkdir -p "$BUILD_DIR"
# The configure output (Ceres' FindSuiteSparse chatter) goes to a log; shown only on failure.
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} > "$BUILD_DIR/configure.log" 2>&1 \
  || { cat "$BUILD_DIR/configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "$JOBS"
