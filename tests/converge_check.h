// The check every scene test makes of a controlled run: no fault, a feasible
// task, converged (entered the tolerances and stayed to the end), the final
// errors within them, and (unless check_stall is false) no stall.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim_fixture.h"
#include "tethersim/control/task_feasibility.h"

namespace tethersim::testing {

inline void ExpectConvergesAndStays(const Recorded& r, const std::string& file, bool check_stall = true) {
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  EXPECT_TRUE(AnalyzeTask(r.scenario).feasible) << file;
  const ControlMetrics& c = r.result.metrics.control;
  const double rot = std::hypot(c.final_rotation_error_rad[0], c.final_rotation_error_rad[1], c.final_rotation_error_rad[2]);
  const double pos = std::hypot(c.final_position_error_m[0], c.final_position_error_m[1]);
  EXPECT_TRUE(c.converged) << file << ": rotation error " << rot << " rad, position error " << pos << " m";
  EXPECT_LE(rot, r.scenario.control.angle_tolerance_rad) << file;
  EXPECT_LE(pos, r.scenario.control.x_tolerance_m) << file;
  if (check_stall) {
    EXPECT_LT(c.stall_s, 0.0) << file << ": stalled: " << c.stall_reason;
  }
}

}  // namespace tethersim::testing
