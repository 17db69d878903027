#!/usr/bin/env bash
# Paired timing of two revisions of the package's headers (issue 6): a default
# trapezium_drawing() call of revision A and of revision B, in one process,
# in rounds of one call of each, on copies of mannequin-devil.off
# (Debian's libcgal-demo data) Loop-subdivided S times. Prints the fastest and
# median time of each, the median of the per-round ratios B / A, and whether
# both give the same positions to the bit. For a change of a few percent on a
# machine whose speed drifts (a VM): runs of scripts/bench.sh one after the
# other differ by more than that. Not a substitute for scripts/bench.sh,
# which measures the targets.
#
#   scripts/compare.sh [--no-deps] [--subdivisions S] [--threads T] [--calls N] [--passes P] REV_A [REV_B]
#
#   REV_A, REV_B       git revisions (anything `git archive` takes); REV_B defaults to
#                      the working tree (its include/, committed or not)
#   --subdivisions S   Loop subdivisions of the mesh (default 3: 828,673 vertices)
#   --threads T        1 (default) or more: CGAL::Parallel_tag under tbb::global_control
#   --calls N          rounds (default 12)
#   --passes P         passes of every call (default 5)
#   --no-deps          do not check or install Debian packages
#
# Writes out/compare/ (env OUT_DIR): the two header trees, the driver and
# result.txt. Environment: CXX (default g++), CXXFLAGS (default -O3 -DNDEBUG,
# as a Release build). Both revisions must build against the driver's call
# (trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(P))).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

SMI_EXPERIMENT=compare.sh
# shellcheck source=experiments-common.sh
source "$ROOT/scripts/experiments-common.sh"

subdivisions=3
threads=1
calls=12
passes=5
revisions=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --no-deps) export SMI_SKIP_DEPS=1 ;;
    --subdivisions) subdivisions="${2:?--subdivisions needs a value}"; shift ;;
    --threads) threads="${2:?--threads needs a value}"; shift ;;
    --calls) calls="${2:?--calls needs a value}"; shift ;;
    --passes) passes="${2:?--passes needs a value}"; shift ;;
    -h|--help) smi_experiment_help; exit 0 ;;
    -*) smi_experiment_fail "unknown option '$1' (see --help)" ;;
    *) revisions+=("$1") ;;
  esac
  shift
done
[[ ${#revisions[@]} -ge 1 && ${#revisions[@]} -le 2 ]] || smi_experiment_fail "give one or two revisions (see --help)"
for value in "$subdivisions" "$threads" "$calls" "$passes"; do
  [[ "$value" =~ ^[0-9]+$ ]] || smi_experiment_fail "'$value' is not a whole number"
done
[[ $threads -ge 1 && $calls -ge 1 ]] || smi_experiment_fail "--threads and --calls must be at least 1"

smi_experiment_deps

OUT_DIR="${OUT_DIR:-out/compare}"
CXX="${CXX:-g++}"
CXXFLAGS="${CXXFLAGS:--O3 -DNDEBUG}"
MESH=mannequin-devil.off
mkdir -p "$OUT_DIR"

# The include/ of a revision, or of the working tree, into $OUT_DIR/$2.
headers_of() {
  local revision="$1" dest="$OUT_DIR/$2"
  rm -rf "$dest"
  mkdir -p "$dest"
  if [[ "$revision" == worktree ]]; then
    cp -r include "$dest/"
  else
    git rev-parse --verify --quiet "$revision^{commit}" >/dev/null || smi_experiment_fail "unknown revision '$revision'"
    git archive "$revision" include | tar -x -C "$dest"
  fi
}
label_a="${revisions[0]}"
label_b="${revisions[1]:-worktree}"
headers_of "$label_a" side_a
headers_of "$label_b" side_b
smi_experiment_extract "$OUT_DIR/data" "$MESH"

echo "== building the driver ($CXX $CXXFLAGS)"
common=(-std=c++17 $CXXFLAGS -DCGAL_LINKED_WITH_TBB -I benchmark/compare)
"$CXX" "${common[@]}" -I "$OUT_DIR/side_a/include" -c benchmark/compare/compare_side.cpp -o "$OUT_DIR/side_a.o" &
pid_a=$!
"$CXX" "${common[@]}" -DSMI_COMPARE_SIDE_B -I "$OUT_DIR/side_b/include" -c benchmark/compare/compare_side.cpp \
  -o "$OUT_DIR/side_b.o" &
pid_b=$!
"$CXX" "${common[@]}" -c benchmark/compare/compare_driver.cpp -o "$OUT_DIR/driver.o"
wait "$pid_a" || smi_experiment_fail "side A ($label_a) did not build"
wait "$pid_b" || smi_experiment_fail "side B ($label_b) did not build"
"$CXX" "$OUT_DIR/driver.o" "$OUT_DIR/side_a.o" "$OUT_DIR/side_b.o" -o "$OUT_DIR/compare_driver" -ltbb -lgmp -lmpfr

{
  echo "A: $label_a, B: $label_b; $(date -u '+%Y-%m-%d %H:%M UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
  "$OUT_DIR/compare_driver" "$OUT_DIR/data/$MESH" "$subdivisions" "$threads" "$calls" "$passes"
} | tee "$OUT_DIR/result.txt"
