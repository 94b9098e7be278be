// The spatial wrench rule against hand-computed values: the thesis's rule
// about the pivot edge, gravity's moment from the actual geometry (its sign
// flips past the balance angle), the error caps, damping and the integral.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tethersim/control/tip_guard.h"
#include "tethersim/control/wrench_law.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace {

constexpr double kTol = 1e-12;
constexpr double M = 0.1, g = 9.81, r = 0.15, d = 0.25;

WrenchLawParams Params(double T) {
  WrenchLawParams p;
  p.mass_kg = M;
  BlockConfig box{};
  box.shape = ObjectShape::kBox;
  box.mass_kg = M;
  box.size_m = Eigen::Vector3d(2 * r, 0.3, 2 * d);
  p.inertia_com_B = ObjectInertia_B(box);
  p.gravity_m_s2 = g;
  p.accel_time_s = T;
  return p;
}

// The block tilted by `angle` about +y on its -x bottom edge at the origin.
ObjectEstimate At(double angle) {
  ObjectEstimate e;
  e.R_WB = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  e.p_pivot_W.setZero();
  e.p_ref_W.setZero();
  e.p_com_W = -e.R_WB * Eigen::Vector3d(-r, 0, -d);
  return e;
}

PoseError Error(double dtheta_y, double dx) {
  PoseError e;
  e.rotation_W = Eigen::Vector3d(0, dtheta_y, 0);
  e.position_xy = Eigen::Vector2d(dx, 0);
  return e;
}

TEST(WrenchLaw, IsTheThesisRuleAboutThePivotEdge) {
  WrenchLaw law(Params(15.0), 0.01);
  // dtheta = 0.5 rad, dx = 0.3 m, T = 15 s: alpha = 2/225, a = 1.2/225; I about the edge = M ((2r)^2 + (2d)^2) / 3.
  const double I = M * (4 * r * r + 4 * d * d) / 3.0;
  const Wrench W = law.Update(At(0.0), Error(-0.5, 0.3), true, false);
  EXPECT_NEAR(W(0), M * 1.2 / 225.0, kTol);
  EXPECT_NEAR(W(1), 0.0, kTol);
  EXPECT_NEAR(W(2), M * g, kTol);
  // Upright, the centre is r beside the pivot: gravity's moment about +y is -M g r to be held.
  EXPECT_NEAR(W(4), -I * 2.0 / 225.0 - M * g * r, 1e-12);
  EXPECT_NEAR(W(3), 0.0, kTol);
  EXPECT_NEAR(W(5), 0.0, kTol);
}

TEST(WrenchLaw, GravitysMomentFlipsPastTheBalanceAngle) {
  WrenchLaw law(Params(0.5), 0.01);
  const double balance = std::atan(r / d);
  EXPECT_LT(law.Update(At(-balance + 0.05), Error(0, 0), true, false)(4), 0.0);
  EXPECT_NEAR(law.Update(At(-balance), Error(0, 0), true, false)(4), 0.0, 1e-12);
  const Wrench past = law.Update(At(-0.6), Error(0, 0), true, false);
  EXPECT_NEAR(past(4), M * g * -(r * std::cos(-0.6) + d * std::sin(-0.6)), 1e-12);
  EXPECT_GT(past(4), 0.0);
}

TEST(WrenchLaw, CapsDampsAndIntegrates) {
  WrenchLawParams p = Params(0.5);
  const double I_edge = M * (4 * r * r + 4 * d * d) / 3.0;
  // Damping 0.2 N m s/rad at 0.1 rad/s: the stiffness term stops growing at 0.02 N m.
  const double cap = ErrorCapForRate(I_edge, 0.5, 0.2, 0.1);
  EXPECT_NEAR(4 * I_edge * cap / 0.25, 0.02, kTol);
  EXPECT_EQ(ErrorCapForRate(I_edge, 0.5, 0.0, 0.1), 0.0);
  p.max_rotation_rad = cap;
  p.max_position_m = 0.05;
  p.angle_damping_N_m_s_rad = 0.2;
  p.x_damping_N_s_m = 5.0;
  p.angle_integral_N_m_rad_s = 0.05;
  p.integral_window_rad = 0.3;
  p.integral_torque_limit_N_m = 0.1;
  WrenchLaw law(p, 0.01);
  ObjectEstimate e = At(0.0);
  e.w_W = Eigen::Vector3d(0, -0.1, 0);
  e.v_ref_W = Eigen::Vector3d(0.02, 0, 0);
  const Wrench far = law.Update(e, Error(-0.5, 0.3), true, true);
  EXPECT_NEAR(far(4), -0.02 - M * g * r + 0.2 * 0.1, 1e-12);         // capped; outside the window: no integral
  EXPECT_NEAR(far(0), M * 4 * 0.05 / 0.25 - 5.0 * 0.02, kTol);
  const Wrench near = law.Update(At(0.0), Error(-0.1, 0.0), true, true);
  EXPECT_NEAR(law.integral_torque_N_m().y(), -0.05 * 0.1 * 0.01, kTol);
  EXPECT_NEAR(near(4), -I_edge * 4 * 0.1 / 0.25 - M * g * r - 0.05 * 0.1 * 0.01, 1e-12);
  // Without stiffness (gravity-only holding) only gravity, the integral and damping remain.
  EXPECT_NEAR(law.Update(At(0.0), Error(-0.1, 0.0), false, false)(4), -M * g * r - 0.05 * 0.1 * 0.01, 1e-12);
}

TEST(WrenchLaw, IntegratesOnlyAboutTheTiltAxisAndYawWhenTheBlockCanTurn) {
  WrenchLawParams p = Params(0.5);
  p.angle_integral_N_m_rad_s = 1.0;
  p.integral_window_rad = 1.0;
  p.integral_torque_limit_N_m = 1.0;
  PoseError e;
  e.rotation_W = Eigen::Vector3d(0.1, -0.2, 0.3);   // roll, tilt and yaw errors
  p.integrate_yaw = false;
  WrenchLaw planar(p, 0.01);
  planar.Update(At(0.0), e, true, true);
  EXPECT_NEAR(planar.integral_torque_N_m().x(), 0.0, kTol);   // no authority about x: no windup
  EXPECT_NEAR(planar.integral_torque_N_m().y(), -0.2 * 0.01, kTol);
  EXPECT_NEAR(planar.integral_torque_N_m().z(), 0.0, kTol);
  p.integrate_yaw = true;
  WrenchLaw turning(p, 0.01);
  turning.Update(At(0.0), e, true, true);
  EXPECT_NEAR(turning.integral_torque_N_m().z(), 0.3 * 0.01, kTol);
  EXPECT_NEAR(turning.integral_torque_N_m().x(), 0.0, kTol);
}

// The block of At(angle) standing on its -x bottom edge (along y through the origin).
ObjectEstimate OnEdge(double angle) {
  ObjectEstimate e = At(angle);
  e.support.type = SupportType::kEdge;
  e.support.p_W = {Eigen::Vector3d(0, -0.15, 0), Eigen::Vector3d(0, 0.15, 0)};
  e.support.axis_W = Eigen::Vector3d::UnitY();
  return e;
}

TEST(TipGuard, GravitysTippingStiffnessIsTheWeightTimesTheHeightOverTheEdge) {
  for (double angle : {0.0, -0.3, -0.54, -0.7}) {
    const ObjectEstimate e = OnEdge(angle);
    const double height = -r * std::sin(angle) + d * std::cos(angle);
    EXPECT_NEAR(GravityTipStiffness(M, g, e.p_com_W, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()), M * g * height,
                1e-12);
    EXPECT_NEAR(GravityTipStiffness(M, g, e.p_com_W, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitY()), M * g * height,
                1e-12);
    // d(moment)/d(angle) by central differences of gravity's moment about +y.
    const double h = 1e-6;
    const auto moment = [&](double a) { return OnEdge(a).p_com_W.cross(Eigen::Vector3d(0, 0, -M * g)).y(); };
    EXPECT_NEAR((moment(angle + h) - moment(angle - h)) / (2 * h), M * g * height, 1e-7);
  }
}

TEST(TipGuard, MeasuresTheAngleToBalanceAndTheWayOver) {
  const double balance = std::atan(r / d);
  const TipGuard upright = TipGuardFor(OnEdge(0.0), M, g, 0.2);
  EXPECT_TRUE(upright.on_edge);
  EXPECT_NEAR(upright.to_balance_rad, balance, 1e-12);
  EXPECT_EQ(upright.share, 0.0);   // 0.540 rad from balance, beyond twice the guard
  const TipGuard near = TipGuardFor(OnEdge(-balance + 0.1), M, g, 0.2);
  EXPECT_NEAR(near.to_balance_rad, 0.1, 1e-12);
  EXPECT_EQ(near.share, 1.0);
  EXPECT_NEAR(TipGuardFor(OnEdge(-balance + 0.3), M, g, 0.2).share, 0.5, 1e-12);   // fading between 0.2 and 0.4 rad
  EXPECT_NEAR(TipGuardFor(OnEdge(-balance - 0.1), M, g, 0.2).to_balance_rad, 0.1, 1e-12);   // past it, the same
  // Tilted toward -x, a turn about -y tips it further.
  EXPECT_NEAR((near.over_W - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(TipGuardFor(OnEdge(-0.3), M, g, 0.0).share, 0.0);   // no guard
  EXPECT_FALSE(TipGuardFor(At(-0.3), M, g, 0.2).on_edge);       // no edge support
}

TEST(TipGuard, NearTheBalanceAngleTheRulesStiffnessAboutTheEdgeIsARatioOfGravitys) {
  WrenchLawParams p = Params(0.5);
  p.tip_stiffness_ratio = 2.0;
  p.tip_guard_rad = 0.2;
  WrenchLaw guarded(p, 0.01);
  p.tip_stiffness_ratio = 0.0;
  WrenchLaw plain(p, 0.01);
  const double balance = std::atan(r / d);
  const double angle = -balance + 0.05;
  const double I_edge = M * (4 * r * r + 4 * d * d) / 3.0;   // about the edge, as the pivot's
  const double k_tip = M * g * (-r * std::sin(angle) + d * std::cos(angle));
  ASSERT_GT(2.0 * k_tip, 4 * I_edge / 0.25);   // gravity's stiffness x 2 exceeds the rule's 16 I
  const double de = 0.03;
  const double extra = guarded.Update(OnEdge(angle), Error(de, 0), true, false)(4) -
                       plain.Update(OnEdge(angle), Error(de, 0), true, false)(4);
  EXPECT_NEAR(extra, (2.0 * k_tip - 4 * I_edge / 0.25) * de, 1e-12);
  // Far from the balance angle (upright on the edge) it does nothing.
  EXPECT_NEAR(guarded.Update(OnEdge(0.0), Error(de, 0), true, false)(4),
              plain.Update(OnEdge(0.0), Error(de, 0), true, false)(4), 1e-15);
}

}  // namespace
}  // namespace tethersim
