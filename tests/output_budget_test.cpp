// The output budget (output.timeseries, output.compress, output.rate_hz as
// decimation) on real runs of the binary: what each setting writes, the .gz
// holding the plain file's bytes and being the same bytes on every run, and
// EstimateRunOutput against the sizes of the files written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tethersim/app/gzip.h"
#include "tethersim/app/output_columns.h"
#include "tethersim/app/output_estimate.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/scenario_loader.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using tethersim::testing::Slurp;

const std::string kSrc = std::string(TETHERSIM_SOURCE_DIR) + "/";

int Tethersim(const std::string& args) {
  const int raw = std::system((std::string(TETHERSIM_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string Join(const std::vector<std::string>& sets) {
  std::string a;
  for (const std::string& s : sets) a += " --set " + s;
  return a;
}

std::vector<std::string> Files(const fs::path& dir) {
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "summary.json"));
  return j.at("files").get<std::vector<std::string>>();
}

class OutputBudget : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = tethersim::testing::FreshTempDir("output_budget", ::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputBudget, CompressedTablesHoldThePlainBytesAndRepeatByteForByte) {
  const std::string sets = Join({"duration_s=1", "output.tether_links=true"});
  ASSERT_EQ(Tethersim("run --quiet" + sets + " --out " + (dir_ / "plain").string()), 0);
  ASSERT_EQ(Tethersim("run --quiet" + sets + " --set output.compress=true --out " + (dir_ / "gz1").string()), 0);
  ASSERT_EQ(Tethersim("run --quiet" + sets + " --set output.compress=true --out " + (dir_ / "gz2").string()), 0);
  for (const char* stem : {"timeseries", "tether_links"}) {
    SCOPED_TRACE(stem);
    const fs::path gz = dir_ / "gz1" / (std::string(stem) + ".csv.gz");
    ASSERT_TRUE(fs::exists(gz));
    EXPECT_FALSE(fs::exists(dir_ / "gz1" / (std::string(stem) + ".csv")));
    const std::string plain = Slurp(dir_ / "plain" / (std::string(stem) + ".csv"));
    EXPECT_EQ(tethersim::ReadGzipInputFile(gz.string(), "a table", 1u << 30), plain);
    EXPECT_LT(fs::file_size(gz), plain.size() / 2);
    const std::string packed = Slurp(gz);
    EXPECT_EQ(packed, Slurp(dir_ / "gz2" / (std::string(stem) + ".csv.gz")));
    // The fixed header: gzip magic, deflate, no flags, mtime 0.
    ASSERT_GE(packed.size(), 10u);
    EXPECT_EQ(packed.substr(0, 8), std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00", 8));
  }
  EXPECT_EQ(Files(dir_ / "gz1"),
            (std::vector<std::string>{"timeseries.csv.gz", "tether_links.csv.gz", "scene.json", "resolved_scenario.yaml",
                                      "summary.json"}));
  // A run into the folder uncompressed replaces the .gz tables.
  ASSERT_EQ(Tethersim("run --quiet --set duration_s=0.2 --out " + (dir_ / "gz1").string()), 0);
  EXPECT_TRUE(fs::exists(dir_ / "gz1" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "gz1" / "timeseries.csv.gz"));
  EXPECT_FALSE(fs::exists(dir_ / "gz1" / "tether_links.csv.gz"));
}

TEST_F(OutputBudget, SummaryOnlyWritesNoTableAndViewRefusesIt) {
  ASSERT_EQ(Tethersim("run --quiet --set duration_s=0.5 --set output.timeseries=false --out " + dir_.string()), 0);
  for (const char* f : {"timeseries.csv", "timeseries.csv.gz", "timeseries.partial.csv", "tether_links.csv"})
    EXPECT_FALSE(fs::exists(dir_ / f)) << f;
  for (const char* f : {"summary.json", "scene.json", "resolved_scenario.yaml"}) EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  EXPECT_EQ(Files(dir_), (std::vector<std::string>{"scene.json", "resolved_scenario.yaml", "summary.json"}));
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir_ / "summary.json"));
  EXPECT_GT(j.at("steps").get<long>(), 0);   // it ran, and its metrics are there
  EXPECT_EQ(Tethersim("view " + dir_.string()), 2);
  EXPECT_FALSE(fs::exists(dir_ / "replay.html"));
}

TEST_F(OutputBudget, RateDecimatesTheRowsTheStepsWouldGive) {
  // output.rate_hz samples every n-th step: at 10 Hz the rows are the 100 Hz
  // run's every tenth row, the same bytes.
  const std::string sets = Join({"duration_s=1", "control.enabled=false"});
  ASSERT_EQ(Tethersim("run --quiet" + sets + " --set output.rate_hz=100 --out " + (dir_ / "fast").string()), 0);
  ASSERT_EQ(Tethersim("run --quiet" + sets + " --set output.rate_hz=10 --out " + (dir_ / "slow").string()), 0);
  auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t a = 0; a < text.size();) {
      const std::size_t b = text.find('\n', a);
      out.push_back(text.substr(a, b - a));
      a = b + 1;
    }
    return out;
  };
  const std::vector<std::string> fast = lines(Slurp(dir_ / "fast" / "timeseries.csv"));
  const std::vector<std::string> slow = lines(Slurp(dir_ / "slow" / "timeseries.csv"));
  ASSERT_EQ(fast.size(), 1u + 101u);
  ASSERT_EQ(slow.size(), 1u + 11u);
  EXPECT_EQ(slow[0], fast[0]);
  for (std::size_t k = 1; k < slow.size(); ++k) EXPECT_EQ(slow[k], fast[1 + 10 * (k - 1)]) << "row " << k;
}

TEST(Gzip, ABombStopsAtTheLimitAndDamageIsAnInputError) {
  const fs::path dir = tethersim::testing::FreshTempDir("output_budget", "gzip");
  fs::create_directories(dir);
  tethersim::GzipEncoder z;
  std::string packed;
  const std::string zeros(1 << 20, '0');
  for (int i = 0; i < 64; ++i) z.Compress(zeros.data(), zeros.size(), &packed);   // 64 MiB
  z.Finish(&packed);
  EXPECT_LT(packed.size(), 200000u);
  const fs::path bomb = dir / "bomb.csv.gz";
  std::ofstream(bomb, std::ios::binary) << packed;
  EXPECT_EQ(tethersim::ReadGzipInputFile(bomb.string(), "a table", 64u << 20).size(), 64u << 20);
  try {
    tethersim::ReadGzipInputFile(bomb.string(), "a table", 1u << 20);
    ADD_FAILURE() << "a bomb was read";
  } catch (const tethersim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bomb.csv.gz: decompresses to more than 1 MiB"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "cut.csv.gz", std::ios::binary) << packed.substr(0, packed.size() - 4);
  EXPECT_THROW(tethersim::ReadGzipInputFile((dir / "cut.csv.gz").string(), "a table", 128u << 20), tethersim::InputError);
  // Two members one after another read as one text.
  std::ofstream(dir / "two.csv.gz", std::ios::binary) << packed << packed;
  EXPECT_EQ(tethersim::ReadGzipInputFile((dir / "two.csv.gz").string(), "a table", 128u << 20).size(), 128u << 20);
  fs::remove_all(dir);
}

// EstimateRunOutput against what runs write. The runs are short (3 s), so
// the headers weigh more than in a long run; the per-cell constants were
// measured on 5 s runs of every shipped scenario (output_estimate.cpp).
// Measured at commit a81d497 + this change, on these 3 s runs (estimate over
// file): plain tables -2.7 % .. -0.8 %, gzip tables -5.2 % .. +1.4 %, the
// other files -0.7 % .. +2.1 %.
constexpr double kPlainTol = 0.035;
constexpr double kGzTol = 0.07;
constexpr double kOtherTol = 0.03;
struct EstimateCase {
  const char* name;
  const char* scenario;   // "" for the embedded default
  std::vector<std::string> sets;
};

TEST_F(OutputBudget, EstimateMatchesTheFilesWritten) {
  const std::vector<EstimateCase> cases = {
      {"default", "", {}},
      {"default_links", "", {"output.tether_links=true"}},
      {"paper_links_compressed", "scenarios/paper/rotate_translate_05_torque.yaml", {"output.tether_links=true", "output.compress=true"}},
      {"winch_compressed", "scenarios/winch/heavy_rotate_winches.yaml", {"output.compress=true"}},
      {"passive_summary_only", "scenarios/passive.yaml", {"output.timeseries=false"}},
      {"spatial_20hz", "scenarios/spatial/turn_three_torque.yaml", {"output.rate_hz=20"}},
      {"cylinder_256_sides", "scenarios/shapes/cylinder_roll_velocity.yaml", {"block.cylinder_sides=256"}},
  };
  for (const EstimateCase& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::string> sets = c.sets;
    sets.push_back("duration_s=3");
    const std::string scenario = *c.scenario ? kSrc + c.scenario : "";
    const fs::path out = dir_ / c.name;
    ASSERT_EQ(Tethersim("run --quiet " + scenario + Join(sets) + " --out " + out.string()), 0);
    const tethersim::Scenario s = tethersim::LoadScenario(scenario, sets);
    const tethersim::OutputEstimate e = tethersim::EstimateRunOutput(s);
    auto size = [&](const std::vector<const char*>& names) {
      double n = 0;
      for (const char* f : names)
        if (fs::exists(out / f)) n += static_cast<double>(fs::file_size(out / f));
      return n;
    };
    const double series = size({"timeseries.csv", "timeseries.csv.gz"});
    const double links = size({"tether_links.csv", "tether_links.csv.gz"});
    double other = size({"summary.json", "scene.json", "resolved_scenario.yaml"});
    for (const fs::directory_entry& f : fs::directory_iterator(out))
      if (f.path().filename().string().starts_with("block_mesh.")) other += static_cast<double>(f.file_size());
    const bool gz = s.output.compress;
    if (s.output.timeseries) {
      EXPECT_NEAR(e.timeseries_bytes / series, 1.0, gz ? kGzTol : kPlainTol) << e.timeseries_bytes << " vs " << series;
    } else {
      EXPECT_EQ(series, 0.0);
      EXPECT_EQ(e.timeseries_bytes, 0.0);
    }
    if (s.output.tether_links) {
      EXPECT_NEAR(e.links_bytes / links, 1.0, gz ? kGzTol : kPlainTol) << e.links_bytes << " vs " << links;
    } else {
      EXPECT_EQ(e.links_bytes, 0.0);
    }
    EXPECT_NEAR(e.other_bytes / other, 1.0, kOtherTol) << e.other_bytes << " vs " << other;
    EXPECT_NEAR(e.total_bytes() / (series + links + other), 1.0, gz ? kGzTol : kPlainTol);
  }
}

TEST(OutputColumns, CountTheRowsAndColumnsARunWrites) {
  const tethersim::Scenario s = tethersim::LoadScenario("", {"duration_s=2", "output.rate_hz=25"});
  EXPECT_EQ(tethersim::OutputRows(s), 51);
  EXPECT_EQ(tethersim::TimeseriesColumns(s).front(), "time_s");
  EXPECT_EQ(tethersim::LinkColumns(s).size(), 1 + s.tethers.size() * static_cast<std::size_t>(s.tether.links + 1) * 3);
}

}  // namespace
