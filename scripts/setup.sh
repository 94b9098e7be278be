#!/usr/bin/env bash
# Installs what tethersim needs from Debian 12, builds it, and runs the
# embedded default scenario (the report's headline experiment: the block tipped
# to -0.5 rad and moved 0.3 m under control) into out/thesis_default/ with its
# replay page, ending with a line that says whether it converged. The Python
# module (build/python/tethersim*.so) is made importable by Debian's
# /usr/bin/python3 through a .pth file naming that folder: a rebuild is
# picked up at once, with no installed copy to go stale.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential dpkg-dev file cmake pkg-config libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libspdlog-dev nlohmann-json3-dev zlib1g-dev libassimp-dev coinor-libclp-dev libglpk-dev libgtest-dev libbenchmark-dev clang libclang-rt-14-dev
          python3-matplotlib python3-numpy python3-pil pybind11-dev python3-dev python3-pytest python3-mypy
          libjs-three libjs-dygraphs chromium chromium-driver python3-selenium)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTETHERSIM_BUILD_BENCHMARKS=ON -DTETHERSIM_BUILD_PYTHON=ON
cmake --build build -j "$(nproc)"
site_dir=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
mkdir -p "$site_dir"
echo "$PWD/build/python" > "$site_dir/tethersim.pth"
/usr/bin/python3 -c 'import tethersim; print("python3: import tethersim", tethersim.__version__, "from", tethersim.__file__)'
if [ "${1:-}" != "--no-run" ]; then
  ./build/tethersim run --set output.tether_links=true --view
  /usr/bin/python3 - out/thesis_default/summary.json <<'PY'
import json, sys
with open(sys.argv[1]) as f:
    s = json.load(f)
c = s["control"]
if c["converged"]:
    print("converged: inside the tolerances from t = %.1f s, held to %.1f s (angle error %+.3f rad, x error %+.3f m); "
          "open out/thesis_default/replay.html in a browser" % (c["settle_time_s"], s["simulated_s"],
                                                                c["final_angle_error_rad"], c["final_x_error_m"]))
else:
    print("NOT converged after %.1f s (angle error %+.3f rad, x error %+.3f m)"
          % (s["simulated_s"], c["final_angle_error_rad"], c["final_x_error_m"]))
    sys.exit(1)
PY
fi
