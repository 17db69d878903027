#!/usr/bin/env bash
# Steps shared by the experiment scripts (scripts/paper.sh, scripts/features.sh),
# which source this file after setting ROOT (the repository root, their working
# directory) and SMI_EXPERIMENT (their name, for messages):
#
#   smi_experiment_options "$@"      --no-deps, --no-copy, --committed, -h/--help; sets
#                                    SMI_COPY and SMI_COMMITTED (1 or 0)
#   smi_experiment_deps              installs what is missing (Debian), zlib1g-dev included
#   smi_experiment_build TARGET DIR  configures BUILD_DIR (Release, SMI_BUILD_BENCHMARKS=ON)
#                                    and builds TARGET with JOBS jobs; sets SMI_DRIVER to
#                                    BUILD_DIR/DIR/TARGET. With --committed the sources are
#                                    `git archive HEAD` in BUILD_DIR/source, built in
#                                    BUILD_DIR/build: the committed code, not the working
#                                    tree (which may hold other people's uncommitted changes)
#   smi_experiment_label             prints which library code was built, for RESULTS.md
#   smi_experiment_extract DEST M... extracts the meshes M... of Debian's libcgal-demo
#                                    (folder data/meshes/ of SMI_DEMO_DATA) into DEST
#
# The help text of a script is its first comment block, printed by --help.

SMI_DEMO_DATA="${SMI_DEMO_DATA:-/usr/share/doc/libcgal-demo/data.tar.gz}"

smi_experiment_fail() {
  echo "$SMI_EXPERIMENT: $*" >&2
  exit 1
}

# Prints the first comment block of the script that sourced this file (the
# outermost one of the call stack, whichever function of this file calls this).
smi_experiment_help() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[${#BASH_SOURCE[@]} - 1]}"
}

smi_experiment_options() {
  SMI_COPY=1
  SMI_COMMITTED=0
  while [[ $# -gt 0 ]]; do
    case "$1" in
      --no-deps) export SMI_SKIP_DEPS=1 ;;
      --no-copy) SMI_COPY=0 ;;
      --committed) SMI_COMMITTED=1 ;;
      -h|--help) smi_experiment_help; exit 0 ;;
      *) smi_experiment_fail "unknown option '$1' (see --help)" ;;
    esac
    shift
  done
}

smi_experiment_deps() {
  # shellcheck source=install-deps.sh
  source "$ROOT/scripts/install-deps.sh"
  # zlib: benchmark/paper/ (configured with every benchmark) writes PNG files with it.
  smi_install_deps zlib1g-dev
}

smi_experiment_build() {
  local target="$1" dir="$2" source_dir="$ROOT" build_dir="$BUILD_DIR"
  if [[ $SMI_COMMITTED -eq 1 ]]; then
    source_dir="$BUILD_DIR/source"
    build_dir="$BUILD_DIR/build"
    echo "== git archive HEAD into $source_dir"
    rm -rf "$source_dir"
    mkdir -p "$source_dir"
    git -C "$ROOT" archive HEAD | tar -x -C "$source_dir"
  fi
  echo "== build $target (Release, $build_dir, -j$JOBS)"
  cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSMI_BUILD_BENCHMARKS=ON \
        -DSMI_BUILD_TESTS=OFF -DSMI_BUILD_EXAMPLES=OFF -DSMI_BUILD_APPS=OFF >/dev/null
  cmake --build "$build_dir" --parallel "$JOBS" --target "$target"
  SMI_DRIVER="$build_dir/$dir/$target"
  [[ -x "$SMI_DRIVER" ]] || smi_experiment_fail "$SMI_DRIVER was not built"
}

smi_experiment_extract() {
  local dest="$1"
  shift
  echo "== meshes from $SMI_DEMO_DATA into $dest"
  [[ -f "$SMI_DEMO_DATA" ]] || smi_experiment_fail "$SMI_DEMO_DATA is missing (Debian package libcgal-demo)"
  mkdir -p "$dest"
  local members=() m
  for m in "$@"; do members+=("data/meshes/$m"); done
  tar -xzf "$SMI_DEMO_DATA" -C "$dest" --strip-components=2 "${members[@]}"
}

smi_experiment_label() {
  local commit
  if ! commit="$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null)"; then
    echo "library code of an unknown commit"
  elif [[ $SMI_COMMITTED -eq 1 ]]; then
    echo "library code of commit $commit (built from git archive HEAD)"
  elif ! git -C "$ROOT" diff --quiet HEAD -- include benchmark 2>/dev/null; then
    echo "library code of commit $commit with uncommitted changes in include/ or benchmark/"
  else
    echo "library code of commit $commit"
  fi
}
