#!/usr/bin/env bash
# Builds the libFuzzer target over every input reader (the scenario loader and
# --set parser, the sweep loader, sweep-merge's readers of plan.json,
# summary.json and error.json; see fuzz/scenario_fuzzer.cpp) with clang, ASan
# and UBSan, and runs it for SECONDS (default 600) from the seed corpus in
# fuzz/corpus. A crash, hang or sanitizer report fails the run
# and leaves the input in BUILD_DIR/artifacts/. Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
# BUILD_DIR (default build-fuzz, configured here), relative to the repository
# root: a build folder configured with -DTETHERSIM_FUZZ=ON (CI passes its
# sanitizer build, which is).
build=${2:-build-fuzz}
if [ "$build" = build-fuzz ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DTETHERSIM_FUZZ=ON -DTETHERSIM_BUILD_TESTS=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
elif ! grep -qx 'TETHERSIM_FUZZ:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
  echo "fuzz.sh: $build (from the repository root) is not a build folder configured with -DTETHERSIM_FUZZ=ON" >&2
  exit 2
fi
cmake --build "$build" -j "$(nproc)" --target scenario_fuzzer
mkdir -p "$build"/corpus "$build"/artifacts
"$build"/scenario_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build"/artifacts/ "$build"/corpus fuzz/corpus
