#!/usr/bin/env bash
# Installs what tethersim needs from Debian 12, builds it, and runs the
# embedded default scenario (the thesis's set-up) into out/thesis_default/.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libspdlog-dev nlohmann-json3-dev coinor-libclp-dev libgtest-dev libbenchmark-dev clang libclang-rt-14-dev
          python3-matplotlib python3-numpy)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTETHERSIM_BUILD_BENCHMARKS=ON
cmake --build build -j "$(nproc)"
if [ "${1:-}" != "--no-run" ]; then
  ./build/tethersim run
fi
