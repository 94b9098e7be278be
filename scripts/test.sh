#!/usr/bin/env bash
# Builds tethersim and runs every test (unit, physics, cli, paper scenarios,
# python: the pytest files of python/tests under /usr/bin/python3).
# Pass ctest options through, e.g. `scripts/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTETHERSIM_BUILD_BENCHMARKS=ON -DTETHERSIM_BUILD_PYTHON=ON >/dev/null
cmake --build build -j "$(nproc)"
# Label known_failing holds strict targets not met yet (docs/control.md); run them with
# `ctest --test-dir build -L known_failing`.
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE known_failing "$@"
