#!/usr/bin/env bash
# Builds the libFuzzer target test/fuzz/fuzz_read_smooth (meshimprove's reader,
# then three passes of TD, then the invariants of the quality check) with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer, and runs it:
#
#   scripts/fuzz.sh [SECONDS] [--no-deps]
#
# SECONDS (default 60) is the fuzzing time. The build folder is build-fuzz
# (BUILD_DIR overrides it); the seed corpus test/fuzz/corpus is copied to
# BUILD_DIR/corpus, which the fuzzer grows, and crashing inputs are written to
# BUILD_DIR/artifacts: nothing is written into the repository. Any crash,
# sanitizer finding, violated invariant, leak, timeout (FUZZ_TIMEOUT seconds
# for one input, default 10) or out-of-memory fails the run.
# Environment: BUILD_DIR, FUZZ_TIMEOUT, FUZZ_MAX_LEN (longest input, default
# 4096 bytes), SMI_SKIP_DEPS=1 (as --no-deps).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

seconds=60
for arg in "$@"; do
  case "$arg" in
    --no-deps) export SMI_SKIP_DEPS=1 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; exit 0 ;;
    *[!0-9]*|'') echo "fuzz.sh: SECONDS must be a whole number, got '$arg' (see --help)" >&2; exit 1 ;;
    *) seconds="$arg" ;;
  esac
done

# shellcheck source=install-deps.sh
source "$ROOT/scripts/install-deps.sh"
smi_install_deps clang libclang-rt-14-dev

CLANGXX="${CLANGXX:-$(command -v clang++ || command -v clang++-14 || true)}"
if [[ -z "$CLANGXX" ]]; then
  echo "fuzz.sh: clang++ not found (install clang and libclang-rt-14-dev)" >&2
  exit 1
fi

BUILD_DIR="${BUILD_DIR:-build-fuzz}"
[[ "$BUILD_DIR" = /* ]] || BUILD_DIR="$ROOT/$BUILD_DIR"
start=$SECONDS
mkdir -p "$BUILD_DIR"
echo "== configure ($BUILD_DIR, $CLANGXX)"
# -O1 without NDEBUG: CGAL's assertions stay on, the sanitizers stay fast.
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_CXX_COMPILER="$CLANGXX" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DSMI_BUILD_FUZZERS=ON -DSMI_BUILD_EXAMPLES=OFF \
      -DSMI_BUILD_APPS=OFF -DSMI_BUILD_BENCHMARKS=OFF > "$BUILD_DIR/configure.log" 2>&1 ||
  { cat "$BUILD_DIR/configure.log" >&2; exit 1; }
echo "== build fuzz_read_smooth"
cmake --build "$BUILD_DIR" --target fuzz_read_smooth --parallel "${JOBS:-2}"
echo "== build took $((SECONDS - start)) s"

corpus="$BUILD_DIR/corpus" artifacts="$BUILD_DIR/artifacts"
mkdir -p "$corpus" "$artifacts"
cp -n "$ROOT"/test/fuzz/corpus/* "$corpus"/ 2>/dev/null || true
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
echo "== fuzz for $seconds s (corpus $corpus, artifacts $artifacts)"
fuzz_start=$SECONDS
status=0
"$BUILD_DIR/test/fuzz/fuzz_read_smooth" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" \
  -max_len="${FUZZ_MAX_LEN:-4096}" -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "$corpus" > "$BUILD_DIR/fuzz.log" 2>&1 || status=$?
tail -n 40 "$BUILD_DIR/fuzz.log"
if [[ $status -ne 0 ]]; then
  echo "fuzz.sh: the fuzzer failed (exit $status) after $((SECONDS - fuzz_start)) s; log $BUILD_DIR/fuzz.log, input in $artifacts:" >&2
  ls -1 "$artifacts" >&2
  exit 1
fi
echo "== scripts/fuzz.sh: no crash in $seconds s of fuzzing ($((SECONDS - start)) s in all)"
