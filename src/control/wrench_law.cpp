#include "tethersim/control/wrench_law.h"

#include <Eigen/Geometry>

#include "tethersim/control/tip_guard.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace {

template <typename V>
V CapNorm(const V& v, double cap) {
  const double n = v.norm();
  return cap > 0 && n > cap ? V(v * (cap / n)) : v;
}

// Anti-windup: the norm bounded by limit (0: no integral at all).
template <typename V>
V ClampNorm(const V& v, double limit) {
  if (!(limit > 0)) return V::Zero();
  const double n = v.norm();
  return n > limit ? V(v * (limit / n)) : v;
}

}  // namespace

double ErrorCapForRate(double inertia_or_mass, double accel_time_s, double damping, double rate) {
  if (rate <= 0 || damping <= 0) return 0.0;
  return rate * damping * accel_time_s * accel_time_s / (4.0 * inertia_or_mass);
}

WrenchLawParams WrenchLawFromScenario(const Scenario& s) {
  const ControlConfig& c = s.control;
  WrenchLawParams p;
  p.mass_kg = s.block.mass_kg;
  p.inertia_com_B = ObjectInertia_B(s.block);
  p.gravity_m_s2 = s.gravity_m_s2;
  p.accel_time_s = c.accel_time_s;
  p.tilt_axis_B = TiltAxis_B(c.tilt_axis);
  // The caps use the inertia about the pivot edge, as the planar rule did.
  const Eigen::Vector3d r = PivotPoint_B(s);
  const Eigen::Vector3d& a = p.tilt_axis_B;
  const double tip_inertia = a.dot(p.inertia_com_B * a) + s.block.mass_kg * (r - r.dot(a) * a).squaredNorm();
  p.max_rotation_rad = ErrorCapForRate(tip_inertia, c.accel_time_s, c.angle_damping_N_m_s_rad, c.max_angle_rate_rad_s);
  p.max_position_m = ErrorCapForRate(s.block.mass_kg, c.accel_time_s, c.x_damping_N_s_m, c.max_x_speed_m_s);
  p.angle_damping_N_m_s_rad = c.angle_damping_N_m_s_rad;
  p.x_damping_N_s_m = c.x_damping_N_s_m;
  p.angle_integral_N_m_rad_s = c.angle_integral_N_m_rad_s;
  p.x_integral_N_m_s = c.x_integral_N_m_s;
  p.integral_window_rad = c.integral_window_rad;
  p.integral_window_m = c.integral_window_m;
  p.integral_torque_limit_N_m = c.integral_torque_limit_N_m;
  p.integral_force_limit_N = c.integral_force_limit_N;
  // A body that rolls as it tilts (a lying cylinder) has no balance angle.
  p.tip_stiffness_ratio = RollingRadius(s.block, p.tilt_axis_B) > 0 ? 0.0 : c.tip_stiffness_ratio;
  p.tip_guard_rad = c.tip_guard_rad;
  return p;
}

Wrench WrenchLaw::Update(const ObjectEstimate& est, const PoseError& e, bool stiffness, bool grow_integral) {
  const double T2 = p_.accel_time_s * p_.accel_time_s;
  const Eigen::Vector3d r = est.p_com_W - est.p_pivot_W;
  const Eigen::Matrix3d I_com = est.R_WB * p_.inertia_com_B * est.R_WB.transpose();
  const Eigen::Matrix3d I_pivot = I_com + p_.mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  const Eigen::Vector3d g(0.0, 0.0, -p_.gravity_m_s2);

  Wrench W = Wrench::Zero();
  if (stiffness) {
    const Eigen::Vector3d alpha = 4.0 * CapNorm(e.rotation_W, p_.max_rotation_rad) / T2;
    const Eigen::Vector2d a = 4.0 * CapNorm(e.position_xy, p_.max_position_m) / T2;
    W.head<2>() = p_.mass_kg * a;
    W.tail<3>() = I_pivot * alpha;
    if (p_.tip_stiffness_ratio > 0) {
      const TipGuard guard = TipGuardFor(est, p_.mass_kg, p_.gravity_m_s2, p_.tip_guard_rad);
      // On an edge gravity pushes a tilt on (an inverted pendulum) and the
      // tensions lag the rule: near the balance angle the stiffness about the
      // edge is at least tip_stiffness_ratio x gravity's.
      const Eigen::Vector3d& axis = guard.over_W;
      const Eigen::Vector3d r_e = est.p_com_W - guard.p_edge_W;
      const Eigen::Matrix3d I_edge =
          I_com + p_.mass_kg * (r_e.squaredNorm() * Eigen::Matrix3d::Identity() - r_e * r_e.transpose());
      const double rule = 4.0 * axis.dot(I_edge * axis) / T2;
      const double need = guard.share * p_.tip_stiffness_ratio * guard.k_tip_N_m_rad;
      if (guard.on_edge && need > rule)
        W.tail<3>() += (need - rule) * CapNorm(e.rotation_W, p_.max_rotation_rad).dot(axis) * axis;
    }
  }
  W(2) = p_.mass_kg * p_.gravity_m_s2;
  W.tail<3>() -= r.cross(p_.mass_kg * g);
  if (grow_integral) {
    if (e.rotation_W.norm() <= p_.integral_window_rad) {
      const Eigen::Vector3d a = est.R_WB * p_.tilt_axis_B;
      Eigen::Vector3d grow = e.rotation_W.dot(a) * a;
      if (p_.integrate_yaw) grow.z() += e.rotation_W.z() - grow.z();
      integral_tau_ = ClampNorm(Eigen::Vector3d(integral_tau_ + p_.angle_integral_N_m_rad_s * grow * dt_s_),
                                p_.integral_torque_limit_N_m);
    }
    if (e.position_xy.norm() <= p_.integral_window_m)
      integral_f_ = ClampNorm(Eigen::Vector2d(integral_f_ + p_.x_integral_N_m_s * e.position_xy * dt_s_),
                              p_.integral_force_limit_N);
  }
  W.head<2>() += integral_f_ - p_.x_damping_N_s_m * est.v_ref_W.head<2>();
  W.tail<3>() += integral_tau_ - p_.angle_damping_N_m_s_rad * est.w_W;
  return W;
}

}  // namespace tethersim
