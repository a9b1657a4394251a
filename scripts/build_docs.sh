#!/usr/bin/env bash
# Builds the API reference of the public headers (Doxyfile at the repository root) into
# build-doc/html. Installs doxygen from Debian's archive when it is missing. Fails on any
# doxygen warning (WARN_AS_ERROR = FAIL_ON_WARNINGS), after printing them all.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v doxygen >/dev/null 2>&1; then
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends doxygen
fi
rm -rf build-doc
doxygen Doxyfile
echo "build_docs: build-doc/html/index.html"
