#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages the project needs that are not
# installed yet. Used by scripts/test.sh and scripts/demo.sh; it can also be run
# on its own:
#   scripts/install-deps.sh [EXTRA_PACKAGE...]
# or sourced, after which `smi_install_deps [EXTRA_PACKAGE...]` is available.
#
# Nothing is installed when every package is present (checked with dpkg -s).
# Root installs directly, any other user through sudo.
# SMI_SKIP_DEPS=1 skips the whole step (for machines that are not Debian, or
# whose dependencies were installed another way).

SMI_REQUIRED_PACKAGES=(
  cmake g++ make
  libcgal-dev libeigen3-dev libtbb-dev libboost-dev libgmp-dev libmpfr-dev
  libgtest-dev libbenchmark-dev
  zlib1g-dev     # PNG output of meshimprove (render, --png) and of the paper driver, tested by cli_tests
  libcgal-demo   # /usr/share/doc/libcgal-demo/data.tar.gz: optional real test meshes
  clang libclang-rt-14-dev   # scripts/fuzz.sh: libFuzzer and the sanitizers' runtime for clang
)

smi_package_installed() {
  dpkg -s "$1" 2>/dev/null | grep -q '^Status: install ok installed'
}

smi_install_deps() {
  if [[ "${SMI_SKIP_DEPS:-0}" == 1 ]]; then
    echo "install-deps: SMI_SKIP_DEPS=1, not checking packages"
    return 0
  fi
  if ! command -v dpkg >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "install-deps: no dpkg/apt-get here (not Debian?); install by hand:" >&2
    echo "  ${SMI_REQUIRED_PACKAGES[*]} $*" >&2
    return 0
  fi

  local missing=() pkg
  for pkg in "${SMI_REQUIRED_PACKAGES[@]}" "$@"; do
    smi_package_installed "$pkg" || missing+=("$pkg")
  done
  if [[ ${#missing[@]} -eq 0 ]]; then
    echo "install-deps: all packages present"
    return 0
  fi

  local sudo=()
  if [[ "$(id -u)" -ne 0 ]]; then
    if ! command -v sudo >/dev/null 2>&1; then
      echo "install-deps: missing packages ${missing[*]}, and not root and no sudo" >&2
      return 1
    fi
    sudo=(sudo)
  fi
  echo "install-deps: installing ${missing[*]}"
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Run when executed, define only when sourced.
if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  set -euo pipefail
  smi_install_deps "$@"
fi
