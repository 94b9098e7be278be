// Block-ground friction in every direction on the ground (the spatial issue's
// slides): thesis Example 2 (scenarios/statics/friction_onset.yaml, the pull
// ramped from 0 to 1 N over 20 s on the 0.1 kg block) with the pull turned
// about z. Coulomb friction is isotropic: the block must break away where the
// pull along its direction reaches mu (M g - f_z), then slide along the pull
// without turning, whichever way the pull points. The block as a multibody
// (block.body, the default) meets this at 200 iterations; as a rigid body only
// along the world's axes (docs/control.md, "ground friction"). The cases that
// do not meet it carry the label known_failing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "sim_fixture.h"
#include "validation_record.h"

namespace tethersim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Measured at 200 iterations, after the closed-form lag below: the multibody
// block in every direction, square or turned, onset -0.020 to -0.055 %; the
// rigid block along the axes -0.020 %. Headings and yaws: see the cases.
constexpr double kOnsetTol = 0.0005;       // relative to mu (M g - f_z): the rigid block
constexpr double kOnsetTolMultibody = 0.0008;   // the multibody block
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
  const char* body = "multibody";   // block.body
  bool isotropic = true;             // solver.isotropic_friction (a multibody block only)
};

void PrintTo(const Pull& p, std::ostream* os) {
  *os << p.angle_deg << " deg, " << p.iterations << " iterations, block (" << p.body << (p.isotropic ? "" : ", Bullet's friction rows")
      << ") at " << p.yaw_deg << " deg";
}

class GroundFriction : public ::testing::TestWithParam<Pull> {};
class GroundFrictionKnownFailing : public GroundFriction {};

void CheckIsotropic(const Pull& p) {
  const double angle_deg = p.angle_deg;
  const double a = angle_deg * kPi / 180.0;
  const Eigen::Vector3d u(std::cos(a), std::sin(a), 0.0);
  testing::Recorded r;
  r.scenario = LoadScenarioText(Scene(a, p.yaw_deg * kPi / 180.0), "friction_direction", 
                                {"solver.iterations=" + std::to_string(p.iterations), std::string("block.body=") + p.body,
                                 std::string("solver.isotropic_friction=") +
                                     (p.isotropic && std::string(p.body) == "multibody" ? "true" : "false")});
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
  const double tol = std::string(p.body) == "rigid" ? kOnsetTol : kOnsetTolMultibody;
  EXPECT_NEAR(f.dot(u), limit + late_N, tol * limit) << "onset at t = " << onset->t_s << " s";
  testing::RecordRelativeError("pull at breakaway, less the detection lag", "mu (M g - f_z)", f.dot(u) - late_N, limit,
                               tol, "N");
  const testing::Sample& last = r.samples.back();
  const Eigen::Vector3d d = last.block.p_WB_m - p0;
  ASSERT_GT(d.head<2>().norm(), 0.01) << "slid less than 1 cm by the end";
  const double heading = std::atan2(d.y(), d.x()) - a;
  EXPECT_LT(std::abs(std::remainder(heading, 2 * kPi)), kHeadingTol_rad) << "slid " << d.head<2>().norm() << " m";
  testing::RecordBound("slide's heading off the pull, 14 s", "0 (Coulomb: friction opposes the slip)",
                       std::abs(std::remainder(heading, 2 * kPi)), kHeadingTol_rad, "rad");
  const Eigen::Matrix3d R = last.block.R_WB.toRotationMatrix();
  EXPECT_LT(std::abs(std::remainder(std::atan2(R(1, 0), R(0, 0)) - p.yaw_deg * kPi / 180.0, 2 * kPi)), kYawTol_rad);
  testing::RecordBound("block's turn, 14 s", "0 (no moment about z)",
                       std::abs(std::remainder(std::atan2(R(1, 0), R(0, 0)) - p.yaw_deg * kPi / 180.0, 2 * kPi)),
                       kYawTol_rad, "rad");
}

TEST_P(GroundFriction, BreaksAwayAtMuNormalAndSlidesAlongThePull) { CheckIsotropic(GetParam()); }
TEST_P(GroundFrictionKnownFailing, BreaksAwayAtMuNormalAndSlidesAlongThePull) { CheckIsotropic(GetParam()); }

std::string Name(const ::testing::TestParamInfo<Pull>& i) {
  return "deg" + std::to_string(static_cast<int>(i.param.angle_deg)) + "_it" + std::to_string(i.param.iterations) +
         (i.param.yaw_deg != 0 ? "_block" + std::to_string(static_cast<int>(i.param.yaw_deg)) : "") + "_" + i.param.body +
         (i.param.isotropic ? "" : "_bullet_rows");
}

// The block as a multibody (block.body) with one step for both friction rows
// of a contact (solver.isotropic_friction): isotropic at 200 iterations, along
// the axes and between them, the block square to the world or turned; and at
// 50 iterations along x (-0.075 %) and, since the pins are solved directly,
// obliquely (known_failing before: the 225-degree pull turned 1.21e-5 rad
// against 1e-5 at 200 iterations).
INSTANTIATE_TEST_SUITE_P(Isotropic, GroundFriction,
                         ::testing::Values(Pull{0, 200}, Pull{30, 200}, Pull{45, 200}, Pull{90, 200}, Pull{135, 200},
                                           Pull{225, 200}, Pull{300, 200}, Pull{0, 200, 30}, Pull{0, 200, 45},
                                           Pull{30, 200, 45}, Pull{45, 200, 45}, Pull{30, 200, 30}, Pull{200, 200, 15},
                                           Pull{0, 50}, Pull{45, 50}, Pull{30, 50, 45}),
                         Name);
// Bullet's own rows meet it where the block is square to the world's axes;
// the rigid block along the world's axes only.
INSTANTIATE_TEST_SUITE_P(BulletRows, GroundFriction,
                         ::testing::Values(Pull{30, 200, 0, "multibody", false}, Pull{135, 200, 0, "multibody", false},
                                           Pull{0, 200, 30, "multibody", false}, Pull{0, 200, 0, "rigid"},
                                           Pull{90, 200, 0, "rigid"}, Pull{180, 200, 0, "rigid"},
                                           Pull{270, 200, 0, "rigid"}, Pull{0, 200, 45, "rigid"}),
                         Name);
// Known failing (docs/control.md, "ground friction"): the rigid block pulled
// obliquely (breakaway +8 to +11 %); with Bullet's rows, the multibody block
// turned and pulled obliquely (it slides turning toward the world's axes:
// breakaway -1.6 to -3.6 %, heading off by 0.04-0.07 rad); the rigid block
// at 50 iterations.
INSTANTIATE_TEST_SUITE_P(Oblique, GroundFrictionKnownFailing,
                         ::testing::Values(Pull{30, 200, 0, "rigid"}, Pull{45, 200, 0, "rigid"},
                                           Pull{135, 200, 0, "rigid"}, Pull{225, 200, 0, "rigid"},
                                           Pull{30, 200, 45, "multibody", false}, Pull{45, 200, 45, "multibody", false},
                                           Pull{30, 200, 30, "multibody", false}, Pull{90, 50, 0, "rigid"},
                                           Pull{45, 50, 0, "rigid"}),
                         Name);

}  // namespace
}  // namespace tethersim
