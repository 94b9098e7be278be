// Block-ground friction in every direction on the ground (the spatial issue's
// slides): thesis Example 2 (scenarios/statics/friction_onset.yaml, the pull
// ramped from 0 to 1 N over 20 s on the 0.1 kg block) with the pull turned
// about z. Coulomb friction is isotropic: the block must break away where the
// pull along its direction reaches mu (M g - f_z), then slide along the pull
// without turning, whichever way the pull points. Along the world axes Bullet
// meets this; along oblique directions it does not (docs/control.md, "ground
// friction"), so those cases carry the label known_failing. What counts is
// the pull's direction in the world: a block turned 45 degrees and pulled
// along x passes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "sim_fixture.h"

namespace tethersim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Measured along the axes at 200 iterations: onset -0.020 % after the
// closed-form lag below, heading below 4e-8 rad, yaw below 2e-6 rad.
constexpr double kOnsetTol = 0.0005;       // relative to mu (M g - f_z)
constexpr double kHeadingTol_rad = 1e-5;   // slide direction against the pull, at the end (14 s)
constexpr double kYawTol_rad = 1e-5;       // the block's turn by the end
constexpr double kMoved_m = 5e-4;         // onset: the block has moved this far

// The onset scenario with the pull along angle_rad from +x: the tether leaves
// the bottom of the block's face on the line through its centre, so the pull
// has no moment about the vertical.
// The block turned by yaw_rad about z first.
std::string Scene(double angle_rad, double yaw_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const double cb = std::cos(angle_rad - yaw_rad), sb = std::sin(angle_rad - yaw_rad);   // in the block's frame
  const double k = 0.15 / std::max(std::abs(cb), std::abs(sb));
  const double L = 0.3;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "name: friction_direction\n"
                "duration_s: 14.0\n"
                "block: {yaw_rad: %.15f}\n"
                "tether: {collide_with_ground: false}\n"
                "tethers:\n"
                "  - name: pull\n"
                "    length_m: %.12f\n"
                "    block_point_m: [%.12f, %.12f, -0.25]\n"
                "    end: {type: force, force_N: [%.12f, %.12f, 0.0], ramp_s: 20.0, point_m: [%.12f, %.12f, 0.0]}\n",
                yaw_rad, L * (1 + 1e-10), k * cb, k * sb, c, s, k * c + L * c, k * s + L * s);
  return buf;
}

struct Pull {
  double angle_deg;   // world direction, from +x toward +y
  int iterations;     // solver.iterations
  double yaw_deg = 0;  // the block's heading
};

void PrintTo(const Pull& p, std::ostream* os) {
  *os << p.angle_deg << " deg, " << p.iterations << " iterations, block at " << p.yaw_deg << " deg";
}

class GroundFriction : public ::testing::TestWithParam<Pull> {};
class GroundFrictionKnownFailing : public GroundFriction {};

void CheckIsotropic(const Pull& p) {
  const double angle_deg = p.angle_deg;
  const double a = angle_deg * kPi / 180.0;
  const Eigen::Vector3d u(std::cos(a), std::sin(a), 0.0);
  testing::Recorded r;
  r.scenario = LoadScenarioText(Scene(a, p.yaw_deg * kPi / 180.0), "friction_direction", {"solver.iterations=" + std::to_string(p.iterations)});
  Simulation sim(r.scenario);
  World& w = sim.world();
  r.result = sim.Run(
      [&](const std::vector<double>&) {
        testing::Sample s{w.time_s(), w.Block(), {w.Tether(0)}};
        r.samples.push_back(s);
      },
      {}, {});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const double mu = r.scenario.block.ground_mu, M = r.scenario.block.mass_kg, g = r.scenario.gravity_m_s2;
  const Eigen::Vector3d p0 = r.samples.front().block.p_WB_m;
  const testing::Sample* onset = nullptr;
  for (const auto& s : r.samples) {
    if ((s.block.p_WB_m - p0).head<2>().norm() > kMoved_m) {
      onset = &s;
      break;
    }
  }
  ASSERT_NE(onset, nullptr) << "the block never slid";
  const Eigen::Vector3d f = onset->tethers[0].f_block_N;
  const double limit = mu * (M * g - f.z());
  // The pull grows at rate; after breakaway the block moves d = rate t^3 / (6 M) in t, so at the
  // sample that first shows the block moved, by d, the pull exceeds the limit by rate t.
  const TetherEnd& end = r.scenario.tethers[0].end;
  const double rate_N_s = end.force_N.norm() / end.ramp_s;
  const double d_onset = (onset->block.p_WB_m - p0).head<2>().norm();
  const double late_N = rate_N_s * std::cbrt(6.0 * M * d_onset / rate_N_s);
  EXPECT_NEAR(f.dot(u), limit + late_N, kOnsetTol * limit) << "onset at t = " << onset->t_s << " s";
  const testing::Sample& last = r.samples.back();
  const Eigen::Vector3d d = last.block.p_WB_m - p0;
  ASSERT_GT(d.head<2>().norm(), 0.01) << "slid less than 1 cm by the end";
  const double heading = std::atan2(d.y(), d.x()) - a;
  EXPECT_LT(std::abs(std::remainder(heading, 2 * kPi)), kHeadingTol_rad) << "slid " << d.head<2>().norm() << " m";
  const Eigen::Matrix3d R = last.block.R_WB.toRotationMatrix();
  EXPECT_LT(std::abs(std::remainder(std::atan2(R(1, 0), R(0, 0)) - p.yaw_deg * kPi / 180.0, 2 * kPi)), kYawTol_rad);
}

TEST_P(GroundFriction, BreaksAwayAtMuNormalAndSlidesAlongThePull) { CheckIsotropic(GetParam()); }
TEST_P(GroundFrictionKnownFailing, BreaksAwayAtMuNormalAndSlidesAlongThePull) { CheckIsotropic(GetParam()); }

std::string Name(const ::testing::TestParamInfo<Pull>& i) {
  return "deg" + std::to_string(static_cast<int>(i.param.angle_deg)) + "_it" + std::to_string(i.param.iterations) +
         (i.param.yaw_deg != 0 ? "_block" + std::to_string(static_cast<int>(i.param.yaw_deg)) : "");
}

// Along the world axes at 200 iterations, the block square to them or turned
// by 45 or 30 degrees: the direction that matters is the pull's in the world
// (Bullet's resting friction directions are the world's x and y), not the
// block's. Measured at the default 50: onset up to +4.3 % (+y), headings off
// by up to 0.10 rad (-y), yaw up to 0.094 rad.
INSTANTIATE_TEST_SUITE_P(Axes, GroundFriction,
                         ::testing::Values(Pull{0, 200}, Pull{90, 200}, Pull{180, 200}, Pull{270, 200},
                                           Pull{0, 200, 45}, Pull{90, 200, 30}),
                         Name);
// Oblique pulls, and the axes at the default iterations. Measured at 200:
// onset +8.0 to +11.0 %, headings off by 0.012-0.29 rad, yaw 0.04-0.46 rad.
INSTANTIATE_TEST_SUITE_P(Oblique, GroundFrictionKnownFailing,
                         ::testing::Values(Pull{30, 200}, Pull{45, 200}, Pull{135, 200}, Pull{225, 200}, Pull{0, 50},
                                           Pull{90, 50}, Pull{180, 50}, Pull{270, 50}),
                         Name);

}  // namespace
}  // namespace tethersim
