#!/usr/bin/env bash
# Installs tethersim and uses it as a user would, from a folder outside the
# source tree, with nothing of the source tree on any path:
#   --prefix BUILD   cmake --install BUILD into a fresh temporary prefix (the
#                    ctest test Install.prefix, label install);
#   --deb BUILD      cpack -G DEB in BUILD (scripts/make_package.sh), then
#                    apt-get install ./tethersim_*.deb on this machine (CI).
# Then: tethersim run and view; Debian's python3 imports the installed
# module; examples/cpp, as installed, builds against the installed CMake
# package and its C++ velocity tracker converges at the settle time the CLI's
# built-in tracker gives; the versions of the CLI, the Python module, the
# CMake and pkg-config packages (and the .deb) agree.
set -euo pipefail
mode=${1:?usage: package_test.sh --prefix BUILD | --deb BUILD}
build=$(cd "${2:?the build folder}" && pwd)
source_dir=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/tethersim_package.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "package_test: $*" >&2; exit 1; }

case "$mode" in
  --prefix)
    prefix=$work/prefix
    cmake --install "$build" --prefix "$prefix" >/dev/null
    bin=$prefix/bin/tethersim
    pydir=$prefix/lib/python3/dist-packages
    share=$prefix/share
    cmake_args=(-DCMAKE_PREFIX_PATH="$prefix")
    export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
    python() { PYTHONPATH=$pydir /usr/bin/python3 "$@"; }
    ;;
  --deb)
    bash "$source_dir/scripts/make_package.sh" "$build"
    deb=$(ls "$build"/tethersim_*.deb)
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$deb" >/dev/null
    bin=/usr/bin/tethersim
    pydir=/usr/lib/python3/dist-packages
    share=/usr/share
    cmake_args=()
    [ "$(command -v tethersim)" = /usr/bin/tethersim ] || fail "tethersim on PATH is $(command -v tethersim), not /usr/bin/tethersim"
    # scripts/setup.sh's .pth names the build tree's module, which Python and
    # mypy would find first: it is moved aside while the installed one is used.
    pth=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')/tethersim.pth
    if [ -f "$pth" ]; then
      mv "$pth" "$work/tethersim.pth"
      trap 'mv "$work/tethersim.pth" "$pth"; rm -rf "$work"' EXIT
    fi
    python() { /usr/bin/python3 "$@"; }
    # Every declared dependency is a package of this Debian release.
    for dep in $(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed 's/(.*)//; s/|.*//; s/ //g'); do
      apt-cache show "$dep" >/dev/null 2>&1 || fail "the dependency $dep is not a package apt knows"
    done
    ;;
  *) fail "unknown mode $mode" ;;
esac

cd "$work"
echo "== $bin run, view"
"$bin" run --set duration_s=0.5 --out run >/dev/null
"$bin" view run >/dev/null
[ -s run/timeseries.csv ] && [ -s run/summary.json ] && [ -s run/replay.html ] || fail "run or view wrote no files"

echo "== python3: import the installed module"
cat > import_check.py <<PY
import os, sys
import tethersim
where = os.path.realpath(tethersim.__file__)
assert where.startswith(os.path.realpath("$pydir")), "tethersim imported from " + where
assert os.path.exists(os.path.join(os.path.dirname(where), "py.typed")) and os.path.exists(os.path.join(os.path.dirname(where), "__init__.pyi"))
s = tethersim.load({})
r = tethersim.Simulation(s).run(until=0.2)
assert r["complete"] and r["steps"] == 200, r
print(tethersim.__version__)
PY
py_version=$(python import_check.py)

echo "== the installed Python example, and mypy --strict on the examples with the installed stubs"
python "$share/tethersim/examples/velocity_tracker.py" --set control.stop_after_settled_s=2
if /usr/bin/python3 -c "import mypy" 2>/dev/null; then
  cp "$share"/tethersim/examples/*.py .
  # Under a prefix, mypy is shown the package; /usr/lib/python3/dist-packages it reads itself.
  env ${prefix:+MYPYPATH=$pydir} /usr/bin/python3 -m mypy --strict --no-incremental --cache-dir /dev/null ./*.py >mypy.txt ||
    fail "mypy --strict on the installed examples: $(cat mypy.txt)"
fi

echo "== examples/cpp against the installed CMake package"
cp -r "$share/tethersim/examples/cpp" example
cmake -S example -B example/build -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}" >/dev/null
cmake --build example/build -j "$(nproc)" >/dev/null
scene=$share/tethersim/scenarios/paper/rotate_velocity.yaml
hold=control.stop_after_settled_s=2
"$bin" run "$scene" --set "$hold" --out cli >/dev/null
cpp_line=$(./example/build/velocity_tracker "$scene" --set "$hold" --out cpp.csv)
echo "$cpp_line"
cli_settle=$(/usr/bin/python3 -c 'import json,sys; c = json.load(open(sys.argv[1]))["control"]; assert c["converged"]; print("%.3f" % c["settle_time_s"])' cli/summary.json)
case "$cpp_line" in
  *"converged: inside the tolerances from t = $cli_settle s"*) ;;
  *) fail "the C++ tracker's run ($cpp_line) does not settle at the CLI's $cli_settle s" ;;
esac
[ "$(head -1 cpp.csv)" = "$(head -1 cli/timeseries.csv)" ] || fail "the C++ example's CSV columns differ from the CLI's"

echo "== a program built with pkg-config alone"
cat > pc_check.cpp <<'CPP'
#include <tethersim/app/simulation.h>
#include <tethersim/scenario/scenario_loader.h>
int main() {
  tethersim::Simulation sim(tethersim::LoadScenario(""));
  for (int i = 0; i < 10; ++i) sim.Step();
  return sim.world().steps() == 10 && !sim.fault() ? 0 : 1;
}
CPP
g++ pc_check.cpp $(pkg-config --cflags --libs tethersim) -Wl,-rpath,"$(pkg-config --variable=libdir tethersim)" -o pc_check
./pc_check || fail "the pkg-config program did not step the default scenario"

echo "== every installed header compiles on its own"
incdir=$(pkg-config --variable=includedir tethersim)
for h in $(cd "$incdir" && find tethersim -name '*.h' | sort); do
  echo "#include <$h>" | g++ -std=c++20 -fsyntax-only $(pkg-config --cflags tethersim) -x c++ - || fail "$h does not compile alone"
done

echo "== one version everywhere"
cli_version=$("$bin" --version | awk '{print $2}')
config_version=$(find "${prefix:-/usr/lib}" -path '*/cmake/tethersim/tethersimConfigVersion.cmake' | head -1)
cmake_version=$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$config_version")
pc_version=$(pkg-config --modversion tethersim)
example_version=$(echo "$cpp_line" | awk '{print $2}' | tr -d ,)
versions="cli $cli_version, python $py_version, cmake $cmake_version, pkg-config $pc_version, example $example_version"
if [ "$mode" = --deb ]; then versions+=", deb $(dpkg-query -W -f='${Version}' tethersim)"; fi
echo "$versions"
for v in "$py_version" "$cmake_version" "$pc_version" "$example_version"; do
  [ "$v" = "$cli_version" ] || fail "versions disagree: $versions"
done
if [ "$mode" = --deb ]; then
  [ "$(dpkg-query -W -f='${Version}' tethersim)" = "$cli_version" ] || fail "versions disagree: $versions"
fi
echo "package_test $mode: passed"
