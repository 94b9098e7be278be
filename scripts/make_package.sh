#!/usr/bin/env bash
# Builds the Debian package tethersim_<version>_<arch>.deb in a build folder
# (default build/) with CPack; its dependencies are Debian 12's packages
# (cmake/install.cmake). Install it with apt-get install ./build/tethersim_*.deb.
set -euo pipefail
build=${1:-build}
cmake --build "$build" -j "$(nproc)"
(cd "$build" && rm -f tethersim_*.deb && cpack -G DEB >/dev/null)
ls "$build"/tethersim_*.deb
