#!/usr/bin/env bash
# Installs what is missing (Debian 12, apt-get), configures, builds and runs the
# whole test suite: library tests, the example, the command-line tool's tests
# and the install / find_package test; the benchmark driver is built too
# (compile check only).
#
#   scripts/test.sh [--sanitize] [--no-benchmarks] [--no-install-test] [--no-deps]
#                   [-- EXTRA_CMAKE_ARGS...]
#
#   --sanitize          build with -fsanitize=address,undefined (any finding
#                       fails the run) in the build folder build-sanitize
#   --no-benchmarks     do not build the benchmark drivers
#   --no-install-test   skip the install / find_package test (ctest label install)
#   --no-deps           do not check or install Debian packages
#
# Environment: BUILD_DIR (build folder, default build, or build-sanitize with
# --sanitize; relative paths are taken from the repository root), JOBS
# (parallel build and test jobs, default 2), SMI_SKIP_DEPS=1 (as --no-deps).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

sanitize=0
benchmarks=ON
ctest_args=()
extra_cmake_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sanitize) sanitize=1 ;;
    --no-benchmarks) benchmarks=OFF ;;
    --no-install-test) ctest_args=(-LE install) ;;
    --no-deps) export SMI_SKIP_DEPS=1 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; exit 0 ;;
    --) shift; extra_cmake_args=("$@"); break ;;
    *) echo "test.sh: unknown option '$1' (see --help)" >&2; exit 1 ;;
  esac
  shift
done

start=$SECONDS
# shellcheck source=install-deps.sh
source "$ROOT/scripts/install-deps.sh"
smi_install_deps

JOBS="${JOBS:-2}"
cmake_args=(-DCMAKE_BUILD_TYPE=Release "-DSMI_BUILD_BENCHMARKS=$benchmarks")
if [[ $sanitize -eq 1 ]]; then
  BUILD_DIR="${BUILD_DIR:-build-sanitize}"
  san_flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1"
  # -O0: the compiler's optimisations of the instrumented CGAL-heavy tests were
  # most of this build (the larger unity source of the library suite: 13 min 18 s
  # at -O1, 5 min 24 s at -O0, on the 2-core CI machine), much more than the
  # slower tests cost. -g1 (line tables only) is all the sanitizers' reports
  # need, and compiles much faster than full debug information (-g: 1095 s for
  # this build at -O1).
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DSMI_BUILD_BENCHMARKS=$benchmarks"
              "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O0 -g1"
              "-DCMAKE_CXX_FLAGS=$san_flags"
              "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
else
  BUILD_DIR="${BUILD_DIR:-build}"
fi

echo "== configure ($BUILD_DIR)"
cmake -S "$ROOT" -B "$BUILD_DIR" "${cmake_args[@]}" "${extra_cmake_args[@]}"
echo "== build (-j$JOBS)"
cmake --build "$BUILD_DIR" --parallel "$JOBS"
echo "== test"
(cd "$BUILD_DIR" && ctest --output-on-failure --no-tests=error -j "$JOBS" "${ctest_args[@]}")
echo "== scripts/test.sh: all tests passed in $((SECONDS - start)) s (build folder $BUILD_DIR)"
