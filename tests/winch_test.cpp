// The winch end against closed forms: a hanging block reeled in at a
// constant speed, reeled in by a constant motor torque (the acceleration
// term, with the drum's inertia), lowered on the brake, and held by the
// ratchet. Each a real simulation through Simulation, as `tethersim run` does.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim_fixture.h"
#include "validation_record.h"

namespace tethersim {
namespace {

using testing::RecordBound;
using testing::RecordRelativeError;
using testing::RunAndRecord;
using testing::StatOf;

// Measured (multibody chain, 50 iterations, before the pins were solved
// directly): at a constant speed the drum-end tension within 2.3e-5 of the
// closed form (the speed row's residual), under a constant torque or the
// brake the accelerations and tensions within 5e-9; stretch 1.1e-5, no noise
// (docs/winches.md). The accelerating drums run with their rows iterated to
// convergence (testing::kConvergedRows): at the default 10 iterations the
// drum's rope and limit rows, iterated, leave 1.5e-6 on the torque-driven
// acceleration, 2.7e-6 on the brake's descent and 1.6e-7 to 2.7e-6 on the
// robot's (known_failing below). Whether pin_erp 0.1 alone would do for the
// two below was not measured; they keep 0.2. The constant-speed case runs at
// the defaults; its 0.23 % was measured at 50 iterations.
constexpr double kTensionTol = 2e-4;     // relative, against the closed form at a constant speed
constexpr double kExactTol = 1e-6;       // relative, accelerating under a torque or the brake
constexpr double kNoiseTol = 1e-3;       // std/mean after the start
constexpr double kStretchTol = 5e-5;     // of the tether's length
constexpr double kStart_s = 0.2;         // samples before this are the start
// The two tests of an accelerating drum on a lowered or a rolling load run with
// the pins' error reduction at 0.2 too: at 0.02 (the defaults of commit
// 4dffcdf) the chain's end pins lagged while the drum accelerated, 3.3e-6 off
// the brake's closed form and, on the robot, 1.3e-4 on the acceleration,
// 1.5e-4 on the tensions, stretch 4.8e-5 (docs/winches.md). That is the solver's drift, not the winch model
// these test; the same tests at the defaults are known_failing.
const std::string kPinsCorrected = "solver.pin_erp=0.2";

struct Masses {
  double block_kg, tether_kg, reflected_kg, g;
};
Masses MassesOf(const Scenario& s) {
  const WinchConfig& w = s.tethers[0].end.winch;
  return {s.block.mass_kg, s.tether.mass_kg, w.rotor_inertia_kg_m2 / (w.drum_radius_m * w.drum_radius_m),
          s.gravity_m_s2};
}

// Acceleration of the rising block from the block's vertical speed at two samples.
double Acceleration(const testing::Recorded& r, double t0, double t1) {
  const testing::Sample* a = nullptr;
  const testing::Sample* b = nullptr;
  for (const auto& s : r.samples) {
    if (!a && s.t_s >= t0) a = &s;
    if (!b && s.t_s >= t1) b = &s;
  }
  return (b->block.v_WB_m_s.z() - a->block.v_WB_m_s.z()) / (b->t_s - a->t_s);
}

TEST(Winch, HoistAtConstantSpeedReadsTheWeights) {
  const auto r = RunAndRecord("scenarios/winch/hoist.yaml");
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const Masses m = MassesOf(r.scenario);
  const WinchConfig& w = r.scenario.tethers[0].end.winch;
  const double v = w.speed_rad_s * w.drum_radius_m;
  // At a constant speed the block end carries the block's weight; the drum
  // end the tether's too and the links' drag (tether.damping_1_s x mass x v).
  const auto block = StatOf(r, kStart_s, [](const auto& s) { return s.tethers[0].block_end_N; });
  const auto drum = StatOf(r, kStart_s, [](const auto& s) { return s.tethers[0].far_end_N; });
  const auto speed = StatOf(r, kStart_s, [](const auto& s) { return s.tethers[0].winch_speed_m_s; });
  const auto rise = StatOf(r, kStart_s, [](const auto& s) { return s.block.v_WB_m_s.z(); });
  const auto stretch = StatOf(r, 0.0, [](const auto& s) { return s.tethers[0].stretch; });
  const double drum_exact = (m.block_kg + m.tether_kg) * m.g + r.scenario.tether.damping_1_s * m.tether_kg * speed.mean;
  EXPECT_NEAR(block.mean, m.block_kg * m.g, kTensionTol * m.block_kg * m.g);
  EXPECT_NEAR(drum.mean, drum_exact, kTensionTol * drum_exact);
  EXPECT_LT(block.rel_std, kNoiseTol);
  EXPECT_LT(drum.rel_std, kNoiseTol);
  EXPECT_LT(stretch.max, kStretchTol);
  RecordRelativeError("block-end tension", "m_block g", block.mean, m.block_kg * m.g, kTensionTol, "N");
  RecordRelativeError("drum-end tension", "(m_block + m_tether) g + drag", drum.mean, drum_exact, kTensionTol, "N");
  RecordBound("largest stretch", "0 (inextensible)", stretch.max, kStretchTol, "of the length");
  // The speed servo is a solver row: at 50 iterations it holds 0.23 % below
  // the command (0.0004 % at 200).
  EXPECT_NEAR(speed.mean, v, 0.004 * v);
  RecordRelativeError("rope speed", "the commanded r omega", speed.mean, v, 0.004, "m/s");
  EXPECT_NEAR(rise.mean, speed.mean, 1e-4 * v);
  // The tether is shorter by what was reeled in.
  const auto& last = r.samples.back();
  EXPECT_NEAR(last.tethers[0].winch_length_m, r.scenario.tethers[0].length_m - (last.block.p_WB_m.z() - r.samples.front().block.p_WB_m.z()),
              1e-4);
  // The motor's torque carries the drum-end tension and the friction.
  const auto torque = StatOf(r, kStart_s, [](const auto& s) { return s.tethers[0].winch_torque_N_m; });
  EXPECT_NEAR(torque.mean, drum.mean * w.drum_radius_m + w.friction_N_m, 1e-6);
}

TEST(Winch, TreeConstructionReadsTheSameWeights) {
  // The tether as a branch of the block's tree: the rope row joins its last link.
  const auto r = RunAndRecord("scenarios/winch/hoist.yaml", {"tether.construction=tree"});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const Masses m = MassesOf(r.scenario);
  const auto block = StatOf(r, kStart_s, [](const auto& s) { return s.tethers[0].block_end_N; });
  EXPECT_NEAR(block.mean, m.block_kg * m.g, kTensionTol * m.block_kg * m.g);
  RecordRelativeError("block-end tension (tree)", "m_block g", block.mean, m.block_kg * m.g, kTensionTol, "N");
  EXPECT_LT(block.rel_std, kNoiseTol);
  EXPECT_GT(r.samples.back().block.p_WB_m.z(), r.samples.front().block.p_WB_m.z() + 0.1) << "reeled in";
}

// (m + J / r^2) a = tau / r - friction / r - m g, with m the block's and the
// tether's mass; the block end carries m_block (g + a).
void ExpectConstantTorqueAcceleratesAsTheClosedForm(const std::vector<std::string>& solver) {
  std::vector<std::string> set = {"duration_s=0.3", "tether.damping_1_s=0", "tethers[0].end.winch.mode=torque",
                                  "tethers[0].end.winch.torque_N_m=0.02", "tethers[0].end.winch.max_speed_rad_s=1000"};
  set.insert(set.end(), solver.begin(), solver.end());
  const auto r = RunAndRecord("scenarios/winch/hoist.yaml", set);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const Masses m = MassesOf(r.scenario);
  const WinchConfig& w = r.scenario.tethers[0].end.winch;
  const double mass = m.block_kg + m.tether_kg;
  const double a = (w.torque_N_m / w.drum_radius_m - w.friction_N_m / w.drum_radius_m - mass * m.g) / (mass + m.reflected_kg);
  EXPECT_NEAR(Acceleration(r, 0.05, 0.3), a, kExactTol * a);
  RecordRelativeError("acceleration", "(tau/r - f/r - m g) / (m + J/r^2)", Acceleration(r, 0.05, 0.3), a, kExactTol,
                      "m/s^2");
  const auto block = StatOf(r, 0.05, [](const auto& s) { return s.tethers[0].block_end_N; });
  const auto drum = StatOf(r, 0.05, [](const auto& s) { return s.tethers[0].far_end_N; });
  EXPECT_NEAR(block.mean, m.block_kg * (m.g + a), kExactTol * m.block_kg * (m.g + a));
  EXPECT_NEAR(drum.mean, mass * (m.g + a), kExactTol * mass * (m.g + a));
  RecordRelativeError("block-end tension", "m_block (g + a)", block.mean, m.block_kg * (m.g + a), kExactTol, "N");
  RecordRelativeError("drum-end tension", "(m_block + m_tether) (g + a)", drum.mean, mass * (m.g + a), kExactTol, "N");
  EXPECT_LT(block.rel_std, kNoiseTol);
}

TEST(Winch, ConstantTorqueAcceleratesAsTheClosedForm) {
  ExpectConstantTorqueAcceleratesAsTheClosedForm({testing::kConvergedRows});
}
TEST(WinchKnownFailing, ConstantTorqueAcceleratesAsTheClosedFormAtTheDefaults) {
  ExpectConstantTorqueAcceleratesAsTheClosedForm({});
}

// (m + J / r^2) a_down = m g - (brake + friction) / r.
void ExpectBrakeLowersAsTheClosedForm(const std::vector<std::string>& solver) {
  const auto r = RunAndRecord("scenarios/winch/lower_on_brake.yaml", solver);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const Masses m = MassesOf(r.scenario);
  const WinchConfig& w = r.scenario.tethers[0].end.winch;
  const double mass = m.block_kg + m.tether_kg;
  const double a_down = (mass * m.g - (w.brake_torque_N_m + w.friction_N_m) / w.drum_radius_m) / (mass + m.reflected_kg);
  EXPECT_NEAR(-Acceleration(r, 0.05, 0.6), a_down, kExactTol * a_down);
  RecordRelativeError("descent's acceleration", "(m g - (brake + f)/r) / (m + J/r^2)", -Acceleration(r, 0.05, 0.6),
                      a_down, kExactTol, "m/s^2");
  const auto block = StatOf(r, 0.05, [](const auto& s) { return s.tethers[0].block_end_N; });
  EXPECT_NEAR(block.mean, m.block_kg * (m.g - a_down), kExactTol * m.block_kg * (m.g - a_down));
  RecordRelativeError("block-end tension", "m_block (g - a)", block.mean, m.block_kg * (m.g - a_down), kExactTol, "N");
  const auto& last = r.samples.back();
  EXPECT_GT(last.tethers[0].winch_length_m, r.scenario.tethers[0].length_m + 0.05) << "paid out as it lowered";
  const auto stretch = StatOf(r, 0.0, [](const auto& s) { return s.tethers[0].stretch; });
  EXPECT_LT(stretch.max, kStretchTol);
}

TEST(Winch, BrakeLowersAsTheClosedForm) { ExpectBrakeLowersAsTheClosedForm({kPinsCorrected, testing::kConvergedRows}); }
TEST(WinchKnownFailing, BrakeLowersAsTheClosedFormAtTheDefaults) { ExpectBrakeLowersAsTheClosedForm({}); }

// The block's sinking speed over [t0, end] of a run.
double SinkRate_m_s(const testing::Recorded& r, double t0) {
  const testing::Sample* a = nullptr;
  for (const auto& s : r.samples)
    if (!a && s.t_s >= t0) a = &s;
  const testing::Sample& b = r.samples.back();
  return (a->block.p_WB_m.z() - b.block.p_WB_m.z()) / (b.t_s - a->t_s);
}

TEST(Winch, RatchetHoldsWithTheMotorOffAndReleasesWithout) {
  const std::vector<std::string> off = {"duration_s=5", "tethers[0].end.winch.mode=torque",
                                        "tethers[0].end.winch.torque_N_m=0", "tethers[0].end.winch.friction_N_m=0"};
  std::vector<std::string> held = off;
  held.push_back("tethers[0].end.winch.ratchet=true");
  const auto r = RunAndRecord("scenarios/winch/hoist.yaml", held);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const Masses m = MassesOf(r.scenario);
  const auto block = StatOf(r, kStart_s, [](const auto& s) { return s.tethers[0].block_end_N; });
  EXPECT_NEAR(block.mean, m.block_kg * m.g, kTensionTol * m.block_kg * m.g);
  // The pawl's row corrects its own position error (DrumLimit): measured no
  // sinking at all from 0.5 s to 5 s (Bullet's joint limit, whose error goes
  // to the split impulse, let it sink 0.117 mm/s).
  EXPECT_LT(SinkRate_m_s(r, 0.5), 1e-8);
  RecordRelativeError("held block-end tension", "m_block g", block.mean, m.block_kg * m.g, kTensionTol, "N");
  RecordBound("sinking speed on the ratchet, 0.5-5 s", "0", SinkRate_m_s(r, 0.5), 1e-8, "m/s");
  // Without the pawl the block falls, turning the free drum: a = m g / (m + J / r^2).
  std::vector<std::string> free = off;
  free[0] = "duration_s=0.3";
  free.push_back("tether.damping_1_s=0");
  const auto f = RunAndRecord("scenarios/winch/hoist.yaml", free);
  ASSERT_FALSE(f.result.fault) << f.result.fault->ToString();
  const double mass = m.block_kg + m.tether_kg;
  const double a = mass * m.g / (mass + m.reflected_kg);
  EXPECT_NEAR(-Acceleration(f, 0.05, 0.3), a, kExactTol * a);
  RecordRelativeError("free drum: acceleration", "m g / (m + J/r^2)", -Acceleration(f, 0.05, 0.3), a, kExactTol,
                      "m/s^2");
}

TEST(Winch, EndStopHoldsTheChainAtTheDrum) {
  // Reeled in past its rope: the drum stops with the chain's end at its rim
  // and the motor stalls, holding the block.
  const auto r = RunAndRecord("scenarios/winch/hoist.yaml", {"duration_s=10"});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const auto& s = r.scenario;
  const WinchConfig& w = s.tethers[0].end.winch;
  const auto& last = r.samples.back();
  EXPECT_NEAR(last.tethers[0].winch_length_m, s.tethers[0].length_m - w.reel_in_max_m + w.drum_radius_m, 1e-4);
  testing::RecordAbsoluteError("tether length at the end stop", "the chain plus the drum's radius",
                               last.tethers[0].winch_length_m,
                               s.tethers[0].length_m - w.reel_in_max_m + w.drum_radius_m, 1e-4, "m");
  EXPECT_NEAR(last.tethers[0].winch_speed_m_s, 0.0, 1e-3);
  EXPECT_NEAR(last.tethers[0].block_end_N, s.block.mass_kg * s.gravity_m_s2, 1e-3);
}

void ExpectDrumOnARobotReelsItInAsTheClosedForm(const std::vector<std::string>& solver) {
  // A drum on a robot on free wheels, its chain straight on frictionless
  // ground to a block too heavy to move: the robot is the load. With M the
  // robot's and the housing's mass and the wheels' rolling inertia
  // (4 x m_w r_w^2 / 2 / r_w^2), (M + J / r^2) a = tau / r, and the rope
  // carries M a. Measured (docs/winches.md): the acceleration within 4e-9,
  // the drum end within 5.6e-8, no noise (2e-8), stretch 2.8e-6; the block end
  // 4.4e-6 high (the first link's weight shared between pin and ground).
  constexpr double kAccelTol = 5e-8;
  constexpr double kDrumEndTol = 2e-7;
  constexpr double kBlockEndTol = 2e-5;     // the block end, the chain lying on the ground
  const auto r = RunAndRecord("scenarios/winch/robot_reel.yaml", solver);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const Scenario& s = r.scenario;
  const WinchConfig& w = s.tethers[0].end.winch;
  const double M = s.robot.chassis_mass_kg + 4.0 * s.robot.wheel_mass_kg + w.mount_mass_kg + 2.0 * s.robot.wheel_mass_kg;
  const double a = (w.torque_N_m / w.drum_radius_m) / (M + w.rotor_inertia_kg_m2 / (w.drum_radius_m * w.drum_radius_m));
  auto accel_of = [](const testing::Recorded& rec) {
    const testing::Sample* s0 = nullptr;
    for (const auto& x : rec.samples)
      if (!s0 && x.t_s >= 0.05) s0 = &x;
    const testing::Sample& s1 = rec.samples.back();
    // The robot faces away from the block: it is pulled backwards.
    return -(s1.robots[0].forward_speed_m_s - s0->robots[0].forward_speed_m_s) / (s1.t_s - s0->t_s);
  };
  EXPECT_NEAR(accel_of(r), a, kAccelTol * a);
  const auto drum = StatOf(r, 0.05, [](const auto& x) { return x.tethers[0].far_end_N; });
  const auto block = StatOf(r, 0.05, [](const auto& x) { return x.tethers[0].block_end_N; });
  EXPECT_NEAR(drum.mean, M * a, kDrumEndTol * M * a);
  EXPECT_NEAR(block.mean, M * a, kBlockEndTol * M * a);
  RecordRelativeError("robot's acceleration", "(tau/r) / (M + J/r^2)", accel_of(r), a, kAccelTol, "m/s^2");
  RecordRelativeError("rope tension at the drum", "M a", drum.mean, M * a, kDrumEndTol, "N");
  RecordRelativeError("block-end tension", "M a", block.mean, M * a, kBlockEndTol, "N");
  EXPECT_LT(drum.rel_std, 1e-6);
  // The rope is reeled in as fast as the robot comes: the chain stays put.
  const testing::Sample& last = r.samples.back();
  EXPECT_NEAR(last.tethers[0].winch_speed_m_s, -last.robots[0].forward_speed_m_s, 1e-6 * a);
  const auto stretch = StatOf(r, 0.0, [](const auto& x) { return x.tethers[0].stretch; });
  EXPECT_LT(stretch.max, 1e-5);
  RecordBound("largest stretch", "0 (inextensible)", stretch.max, 1e-5, "of the length");

  // The tether as a branch of the block's tree: the same motion. Its block
  // end, from the branch's momentum balance with the ground contacts, is
  // 4.1e-4 high.
  std::vector<std::string> tree_set = solver;
  tree_set.push_back("tether.construction=tree");
  const auto tree = RunAndRecord("scenarios/winch/robot_reel.yaml", tree_set);
  ASSERT_FALSE(tree.result.fault) << tree.result.fault->ToString();
  EXPECT_NEAR(accel_of(tree), a, kAccelTol * a);
  const auto tree_block = StatOf(tree, 0.05, [](const auto& x) { return x.tethers[0].block_end_N; });
  EXPECT_NEAR(tree_block.mean, M * a, 1e-3 * M * a);
  RecordRelativeError("tree: robot's acceleration", "(tau/r) / (M + J/r^2)", accel_of(tree), a, kAccelTol, "m/s^2");
  RecordRelativeError("tree: block-end tension (momentum balance)", "M a", tree_block.mean, M * a, 1e-3, "N");
}

TEST(Winch, DrumOnARobotReelsItInAsTheClosedForm) {
  ExpectDrumOnARobotReelsItInAsTheClosedForm({kPinsCorrected, testing::kConvergedRows});
}
TEST(WinchKnownFailing, DrumOnARobotReelsItInAsTheClosedFormAtTheDefaults) {
  ExpectDrumOnARobotReelsItInAsTheClosedForm({});
}

}  // namespace
}  // namespace tethersim
