// The spatial scenes of scenarios/spatial/ through the code path of `run`:
// each converges (enters its tolerances and stays to the end of the run),
// and a task the robots' traction cannot do is refused up front with the
// reason. Label `spatial`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <string>
#include <vector>

#include "converge_check.h"
#include "sim_fixture.h"
#include "tethersim/control/task_feasibility.h"
#include "test_files.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;

class SpatialConverges : public ::testing::TestWithParam<std::string> {};

TEST_P(SpatialConverges, AndStaysWithinItsTolerances) {
  const std::string file = "scenarios/spatial/" + GetParam() + ".yaml";
  const auto r = RunAndRecord(file);
  testing::ExpectConvergesAndStays(r, file);
  const ControlMetrics& c = r.result.metrics.control;
  // Every waypoint before the last was reached (held inside its settle band), in order.
  double last = -1.0;
  for (std::size_t k = 0; k + 1 < c.waypoint_reached_s.size(); ++k) {
    EXPECT_GT(c.waypoint_reached_s[k], last) << file << ": waypoint " << k;
    last = c.waypoint_reached_s[k];
  }
}

const std::vector<std::string> kScenes = {"turn_three_velocity",       "turn_three_torque",      "tip_edge45_velocity",
                                          "tip_edge45_torque",         "path_l_velocity",        "path_l_torque",
                                          "slide_diagonal_4_velocity", "slide_diagonal_4_torque"};
std::string Name(const ::testing::TestParamInfo<std::string>& i) { return i.param; }
INSTANTIATE_TEST_SUITE_P(Spatial, SpatialConverges, ::testing::ValuesIn(kScenes), Name);

TEST(Spatial, TwoRobotsCannotSlideTheHeavyBlockAndAreRefusedUpFront) {
  for (const char* tracker : {"velocity", "torque"}) {
    const std::string file = testing::SourcePath(std::string("scenarios/spatial/slide_diagonal_2_") + tracker + ".yaml");
    const TaskFeasibility f = AnalyzeTask(LoadScenario(file));
    EXPECT_FALSE(f.feasible);
    EXPECT_NE(f.reason.find("slide toward waypoint 0"), std::string::npos) << f.reason;
    EXPECT_NE(f.reason.find("pull limit"), std::string::npos) << f.reason;
    // The CLI refuses it: exit 2, one line, nothing written.
    const auto out = tethersim::testing::FreshTempDir("spatial", tracker);
    const std::string cmd = std::string(TETHERSIM_BINARY) + " run " + file + " --out " + out.string() + " 2>" +
                            (out.string() + ".err") + " >/dev/null";
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 2);
    const std::string err = tethersim::testing::Slurp(out.string() + ".err");
    EXPECT_NE(err.find("the task is infeasible from its start"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace tethersim
