#!/usr/bin/env bash
# Measures how Trapezium Drawing keeps feature edges, what step control
# (step_halvings) buys, and how far it untangles pushed meshes (issue 7):
# builds the driver benchmark/features/feature_experiments (Release,
# SMI_BUILD_BENCHMARKS=ON), extracts the meshes it needs from Debian's
# libcgal-demo (/usr/share/doc/libcgal-demo/data.tar.gz, folder data/meshes/),
# runs it, and copies RESULTS.md into benchmark/features/.
#
#   scripts/features.sh [--no-deps] [--no-copy] [--committed]
#
#   --no-deps   do not check or install Debian packages
#   --no-copy   leave benchmark/features/RESULTS.md alone (results only in out/features/)
#   --committed build the committed HEAD (`git archive HEAD` in BUILD_DIR/source,
#               built in BUILD_DIR/build), not the working tree
#
# Writes out/features/ (env OUT_DIR): RESULTS.md, the CSV tables and data/
# (the extracted meshes). Environment: BUILD_DIR (default build-feat), JOBS
# (default 2), OUT_DIR, SMI_SKIP_DEPS=1 (as --no-deps). Steps shared with
# scripts/paper.sh are in scripts/experiments-common.sh.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SMI_EXPERIMENT=features.sh
# shellcheck source=experiments-common.sh
source "$ROOT/scripts/experiments-common.sh"
smi_experiment_options "$@"

start=$SECONDS
smi_experiment_deps

BUILD_DIR="${BUILD_DIR:-build-feat}"
JOBS="${JOBS:-2}"
OUT_DIR="${OUT_DIR:-out/features}"
MESHES=(fandisk.off rotor_small.off couplingdown.off mannequin-devil.off elephant.off)

smi_experiment_build feature_experiments benchmark/features
smi_experiment_extract "$OUT_DIR/data" "${MESHES[@]}"

echo "== run"
"$SMI_DRIVER" --data "$OUT_DIR/data" --out "$OUT_DIR" --command "scripts/features.sh"

if [[ $SMI_COPY -eq 1 ]]; then
  echo "== copy RESULTS.md into benchmark/features/"
  cp "$OUT_DIR/RESULTS.md" benchmark/features/RESULTS.md
fi
echo "== done in $((SECONDS - start)) s: $OUT_DIR/RESULTS.md"
