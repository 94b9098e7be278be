#!/usr/bin/env bash
# Builds the libFuzzer target over every input reader (the scenario loader and
# --set parser, the sweep loader, sweep-merge's readers of plan.json,
# summary.json and error.json; see fuzz/scenario_fuzzer.cpp) with clang, ASan
# and UBSan, and runs it for SECONDS (default 600) from the seed corpus in
# fuzz/corpus. A crash, hang or sanitizer report fails the run
# and leaves the input in build-fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DTETHERSIM_FUZZ=ON -DTETHERSIM_BUILD_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target scenario_fuzzer
mkdir -p build-fuzz/corpus build-fuzz/artifacts
build-fuzz/scenario_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus fuzz/corpus
