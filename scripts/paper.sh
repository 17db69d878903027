#!/usr/bin/env bash
# Reproduces the experiments of the paper (Sections 4 and 5: Tables 1-8, the
# plane terrain of Section 5.1, the quadrilateral and graded meshes of
# Figure 9) on public inputs, and those of issue 9 (TD with tangent-plane and
# jet projection against CGAL's and OpenMesh's tangential smoothers, Tables 7-8
# extended, real meshes), and writes their tables and figures:
# installs what is missing (Debian 12), builds the driver
# benchmark/paper/paper_experiments (Release, SMI_BUILD_BENCHMARKS=ON),
# extracts the meshes it needs from Debian's libcgal-demo
# (/usr/share/doc/libcgal-demo/data.tar.gz), runs it, and copies RESULTS.md and
# the PNG figures into benchmark/paper/.
#
#   scripts/paper.sh [--no-deps] [--no-copy] [--committed]
#
#   --no-deps   do not check or install Debian packages
#   --no-copy   leave benchmark/paper/ alone (results only in out/paper/)
#   --committed build the committed HEAD (`git archive HEAD` in BUILD_DIR/source,
#               built in BUILD_DIR/build), not the working tree
#
# Writes out/paper/ (env OUT_DIR): RESULTS.md, one CSV and one JSON per table,
# figures/*.png, meshes/*.off (the start meshes and some results) and data/
# (the extracted libcgal-demo meshes). The optional real quad mesh
# ../shared/data/fandisk_quads.off (relative to the repository) is used when it
# exists and skipped otherwise.
# OpenMesh's column of issue 9 needs libopenmesh-dev, which is not installed by
# this script: without it the column is left out (RESULTS.md says so).
# Environment: BUILD_DIR (default build-paper), JOBS (default 2), OUT_DIR,
# SMI_SKIP_DEPS=1 (as --no-deps). Steps shared with scripts/features.sh are in
# scripts/experiments-common.sh.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SMI_EXPERIMENT=paper.sh
# shellcheck source=experiments-common.sh
source "$ROOT/scripts/experiments-common.sh"
smi_experiment_options "$@"

start=$SECONDS
smi_experiment_deps

BUILD_DIR="${BUILD_DIR:-build-paper}"
JOBS="${JOBS:-2}"
OUT_DIR="${OUT_DIR:-out/paper}"
EXTRA_QUADS=../shared/data/fandisk_quads.off
MESHES=(mannequin-devil.off elephant.off cow.off fandisk.off cylinder_locally_refined.off armadillo.off)

smi_experiment_build paper_experiments benchmark/paper
smi_experiment_extract "$OUT_DIR/data" "${MESHES[@]}"

extra=()
if [[ -f "$EXTRA_QUADS" ]]; then
  extra=(--extra-quads "$EXTRA_QUADS")
else
  echo "== $EXTRA_QUADS not found: the optional real quad mesh is skipped"
fi

label="$(smi_experiment_label)"

echo "== run"
"$SMI_DRIVER" --data "$OUT_DIR/data" --out "$OUT_DIR" "${extra[@]}" --command "scripts/paper.sh" --label "$label"

if [[ $SMI_COPY -eq 1 ]]; then
  echo "== copy RESULTS.md and figures into benchmark/paper/"
  mkdir -p benchmark/paper/figures
  rm -f benchmark/paper/figures/*.png
  cp "$OUT_DIR/RESULTS.md" benchmark/paper/RESULTS.md
  cp "$OUT_DIR"/figures/*.png benchmark/paper/figures/
fi
echo "== done in $((SECONDS - start)) s: $OUT_DIR/RESULTS.md"
