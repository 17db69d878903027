#!/usr/bin/env bash
# Speed and memory benchmark of issue 6: installs what is missing (Debian 12;
# libopenmesh-dev too, for the OpenMesh row), builds
# benchmark/smoother_comparison (Release, SMI_BUILD_BENCHMARKS=ON), extracts
# mannequin-devil.off from Debian's libcgal-demo
# (/usr/share/doc/libcgal-demo/data.tar.gz), describes the machine, and runs,
# in one run of the driver, the side-by-side comparison at 3 Loop subdivisions
# and the scaling series at 0 to 4 subdivisions (each size in its own child
# process). Prints the result as one Markdown block, ready to paste into
# benchmark/RESULTS.md.
#
#   scripts/bench.sh [--no-deps] [--committed] [--subdivisions S] [--scaling A..B] [--passes P]
#                    [--repeats N]
#
#   --no-deps          do not check or install Debian packages
#   --committed        measure the committed HEAD, not the working tree: `git archive HEAD`
#                      is unpacked into BUILD_DIR/source and built from there (for a
#                      working tree that holds other people's uncommitted changes)
#   --subdivisions S   size of the side-by-side comparison (default 3: 828,673 vertices)
#   --scaling A..B     sizes of the scaling series (default 0..4: 12,977 to 3.3 M vertices)
#   --passes P         passes of every smoother (default 5)
#   --repeats N        every timing is the fastest of N runs (default 3; the jet row runs once)
#
# Writes out/bench/ (env OUT_DIR): data/mannequin-devil.off, machine.md,
# comparison.md, scaling.md, targets.md, run.log (everything the driver
# printed) and RESULTS.md (machine + tables + targets, what this script prints
# at the end). About 6 minutes on a 2-core machine (the jet projection's fits
# take about 1.5 of them), plus the build; the largest size needs about 2.3 GiB
# of memory.
# Environment: BUILD_DIR (default build-bench), JOBS (build jobs, default 2),
# OUT_DIR, SMI_SKIP_DEPS=1 (as --no-deps). Shares its build, extraction and
# labelling steps with paper.sh and features.sh (scripts/experiments-common.sh).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

SMI_EXPERIMENT=bench.sh
# shellcheck source=experiments-common.sh
source "$ROOT/scripts/experiments-common.sh"

script_args="$*"
SMI_COMMITTED=0
subdivisions=3
scaling=0..4
passes=5
repeats=3
while [[ $# -gt 0 ]]; do
  case "$1" in
    --no-deps) export SMI_SKIP_DEPS=1 ;;
    --committed) SMI_COMMITTED=1 ;;
    --subdivisions) subdivisions="${2:?--subdivisions needs a value}"; shift ;;
    --scaling) scaling="${2:?--scaling needs A..B}"; shift ;;
    --passes) passes="${2:?--passes needs a value}"; shift ;;
    --repeats) repeats="${2:?--repeats needs a value}"; shift ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) smi_experiment_fail "unknown option '$1' (see --help)" ;;
  esac
  shift
done

start=$SECONDS
smi_experiment_deps
smi_install_deps libopenmesh-dev

BUILD_DIR="${BUILD_DIR:-build-bench}"
JOBS="${JOBS:-2}"
OUT_DIR="${OUT_DIR:-out/bench}"
MESH=mannequin-devil.off

smi_experiment_build smoother_comparison benchmark
driver="$SMI_DRIVER"
smi_experiment_extract "$OUT_DIR/data" "$MESH"
rm -f "$OUT_DIR"/{machine,comparison,scaling,targets}.md "$OUT_DIR/RESULTS.md" "$OUT_DIR/run.log"

package_version() {
  dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo "unknown"
}

cpu="$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null || true)"
memory="$(awk '/^MemTotal/ { printf "%.1f GiB", $2 / 1048576; exit }' /proc/meminfo 2>/dev/null || true)"
{
  echo "Machine: $(nproc) cores online (${cpu:-unknown CPU}), ${memory:-unknown} memory, $(uname -sr);"
  echo "$(g++ --version | head -n 1), CGAL $(package_version libcgal-dev), TBB $(package_version libtbb-dev),"
  echo "Eigen $(package_version libeigen3-dev), OpenMesh $(package_version libopenmesh-dev); $(smi_experiment_label) (driver included);"
  echo "run on $(date -u '+%Y-%m-%d %H:%M UTC'), load average before the run $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min)."
} >"$OUT_DIR/machine.md"

command=("$driver" "$OUT_DIR/data/$MESH" --subdivisions "$subdivisions" --passes "$passes" --repeats "$repeats"
         --scaling "$scaling" --out "$OUT_DIR")
echo "== run: ${command[*]}"
if ! "${command[@]}" 2>&1 | tee "$OUT_DIR/run.log"; then
  echo "bench.sh: the driver failed (see $OUT_DIR/run.log)" >&2
  exit 1
fi

{
  echo "Command: \`scripts/bench.sh${script_args:+ $script_args}\` (driver: \`smoother_comparison $MESH --subdivisions $subdivisions --passes $passes --repeats $repeats --scaling $scaling\`)."
  echo
  cat "$OUT_DIR/machine.md"
  echo
  for table in comparison scaling targets; do
    [[ -f "$OUT_DIR/$table.md" ]] && cat "$OUT_DIR/$table.md"
  done
  echo "Load average after the run: $(cut -d' ' -f1-3 /proc/loadavg)."
} >"$OUT_DIR/RESULTS.md"

echo
echo "== $OUT_DIR/RESULTS.md (paste into benchmark/RESULTS.md), $((SECONDS - start)) s in all"
echo "-------------------------------------------------------------------------------"
cat "$OUT_DIR/RESULTS.md"
echo "-------------------------------------------------------------------------------"
