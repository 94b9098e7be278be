// The plot and animation scripts on a short real run and a small real sweep:
// each image exists, is a PNG or GIF, and is not trivially small.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

int Sh(const std::string& cmd) {
  const int raw = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string Head(const fs::path& p, std::size_t n) {
  std::ifstream in(p, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  return s;
}

void ExpectImage(const fs::path& p, const std::string& magic, std::uintmax_t min_bytes) {
  ASSERT_TRUE(fs::exists(p)) << p;
  EXPECT_EQ(Head(p, magic.size()), magic) << p;
  EXPECT_GT(fs::file_size(p), min_bytes) << p;
}

const std::string kPng = "\x89PNG";
const std::string kBin = TETHERSIM_BINARY;
const std::string kScripts = std::string(TETHERSIM_SOURCE_DIR) + "/scripts/";

TEST(Plots, RunFiguresAndAnimation) {
  const fs::path d = fs::temp_directory_path() / ("tethersim_plots_" + std::to_string(::getpid()));
  fs::remove_all(d);
  ASSERT_EQ(Sh(kBin + " run " + TETHERSIM_SOURCE_DIR + "/scenarios/paper/rotate_velocity.yaml --quiet --set duration_s=3 "
               "--set output.rate_hz=20 --set output.tether_links=true --out " + d.string()),
            0);
  ASSERT_EQ(Sh("python3 " + kScripts + "plot_run.py " + d.string()), 0);
  for (const char* f : {"tensions.png", "block.png", "robots.png"}) ExpectImage(d / f, kPng, 10000);
  ASSERT_EQ(Sh("python3 " + kScripts + "animate_run.py " + d.string() + " --fps 10"), 0);
  ExpectImage(d / "animation.gif", "GIF8", 20000);
  ExpectImage(d / "animation_first.png", kPng, 5000);
  fs::remove_all(d);
}

TEST(Plots, AWinchOnARobotWithControlOff) {
  // scene.json's control is null and the drum rides on its robot.
  const fs::path d = fs::temp_directory_path() / ("tethersim_plots_reel_" + std::to_string(::getpid()));
  fs::remove_all(d);
  ASSERT_EQ(Sh(kBin + " run " + TETHERSIM_SOURCE_DIR + "/scenarios/winch/robot_reel.yaml --quiet "
               "--set output.tether_links=true --out " + d.string()),
            0);
  ASSERT_EQ(Sh("python3 " + kScripts + "plot_run.py " + d.string()), 0);
  ExpectImage(d / "topview.png", kPng, 10000);
  ASSERT_EQ(Sh("python3 " + kScripts + "animate_run.py " + d.string() + " --fps 10"), 0);
  ExpectImage(d / "animation.gif", "GIF8", 10000);
  fs::remove_all(d);
}

TEST(Plots, SweepLineAndHeatMap) {
  const fs::path d = fs::temp_directory_path() / ("tethersim_plots_sweep_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "sweep.yaml") << "name: plot_sweep\nscenario: " << TETHERSIM_SOURCE_DIR
                                  << "/scenarios/paper/rotate_velocity.yaml\nset: [\"duration_s=1\"]\n"
                                     "parameters:\n  - {key: control.accel_time_s, values: [0.5, 1.0]}\n"
                                     "  - {key: block.mass_kg, values: [0.1, 0.2]}\n";
  ASSERT_EQ(Sh(kBin + " sweep " + (d / "sweep.yaml").string() + " --out " + (d / "out").string()), 0);
  ASSERT_EQ(Sh("python3 " + kScripts + "plot_sweep.py " + (d / "out").string() +
               " --metric max_tension_N --out " + (d / "heat.png").string()),
            0);
  ExpectImage(d / "heat.png", kPng, 10000);
  ASSERT_EQ(Sh("python3 " + kScripts + "plot_sweep.py " + (d / "out").string() +
               " --metric max_tension_N --x block.mass_kg --out " + (d / "line.png").string()),
            0);
  ExpectImage(d / "line.png", kPng, 10000);
  fs::remove_all(d);
}

}  // namespace
