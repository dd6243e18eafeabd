#!/usr/bin/env bash
# The ASan + UBSan build (Debian's clang, into ${BUILD_DIR:-build-sanitize}; RelWithDebInfo,
# -fsanitize=address,undefined on every target, libFuzzer coverage in every library) and its
# two uses:
#   tools/sanitize.sh test [ctest arguments]   build the test binaries, run ctest under the
#                                              sanitizers (e.g. -R '^core/scene/' for a subset)
#   tools/sanitize.sh fuzz [seconds] [names]   build the libFuzzer targets of test/fuzz and run
#                                              each for `seconds` (default 600) from a copy of its
#                                              corpus (test/fuzz/corpus/<name>); new crashing
#                                              inputs land in ${BUILD_DIR}/fuzz/<name>/
# It is CPU heavy: run it under nice (nice -n 10 tools/sanitize.sh ...) on a shared machine.
# DEFORMPLAN_FUZZ_DEPS=1 tools/install_deps.sh installs clang and libFuzzer if missing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
MODE="${1:-test}"
shift || true
BUILD_DIR="${BUILD_DIR:-build-sanitize}"
JOBS="${JOBS:-$(getconf _NPROCESSORS_ONLN)}"
DEFORMPLAN_FUZZ_DEPS=1 bash tools/install_deps.sh
mkdir -p "$BUILD_DIR"
# shellcheck disable=SC2086  # CMAKE_ARGS is word-split on purpose
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DDEFORMPLAN_SANITIZE=address,undefined -DDEFORMPLAN_FUZZ=ON -DDEFORMPLAN_BUILD_BENCHMARKS=OFF \
  ${CMAKE_ARGS:-} > "$BUILD_DIR/configure.log" 2>&1 || { cat "$BUILD_DIR/configure.log"; exit 1; }
# Leaks are reported (detect_leaks); UBSan stops at the first finding like ASan does.
[ -n "${ASAN_OPTIONS:-}" ] && ASAN_OPTIONS_SET_BY_USER=1
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export GLOG_logtostderr=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
FUZZERS=(scene body controller trajectory checkpoint mesh)

case "$MODE" in
  test)
    # The crash-handling tests make children segfault on purpose and check the signal they die
    # of; ASan's SEGV handler would turn it into an abort (an ASan report), so in test mode it
    # is off: a real segfault still fails its test, without ASan's report. One test cannot
    # pass under ASan: ChildProcess.MemoryLimitTurnsRunawayAllocationIntoAnError sets an
    # address-space limit, and ASan's shadow memory does not fit under it.
    [ "${ASAN_OPTIONS_SET_BY_USER:-}" = 1 ] || export ASAN_OPTIONS="$ASAN_OPTIONS:handle_segv=0"
    # No TARGETS: every test binary and the tools the tool tests run.
    cmake --build "$BUILD_DIR" -j "$JOBS" ${TARGETS:+--target $TARGETS}
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 1800 "$@"
    ;;
  fuzz)
    SECONDS_EACH="${1:-600}"
    shift || true
    [ "$#" -gt 0 ] && FUZZERS=("$@")
    cmake --build "$BUILD_DIR" -j "$JOBS" --target "${FUZZERS[@]/%/_fuzzer}"
    # A finding ends that target's run, not the others'; the script fails at the end.
    found=()
    for name in "${FUZZERS[@]}"; do
      work="$BUILD_DIR/fuzz/$name"
      mkdir -p "$work/corpus"
      cp -n "test/fuzz/corpus/$name"/* "$work/corpus/" 2>/dev/null || true
      echo "== fuzz $name for ${SECONDS_EACH}s"
      (cd "$work" && "../../test/fuzz/${name}_fuzzer" -max_total_time="$SECONDS_EACH" \
         -rss_limit_mb=2048 -timeout=30 -print_final_stats=1 corpus) 2>&1 | tail -n 25 ||
        found+=("$name")
    done
    if [ "${#found[@]}" -gt 0 ]; then
      echo "== findings in: ${found[*]} (inputs in $BUILD_DIR/fuzz/<name>/)" >&2
      exit 1
    fi
    ;;
  *)
    echo "usage: tools/sanitize.sh test [ctest args] | fuzz [seconds] [names...]" >&2
    exit 2
    ;;
esac
