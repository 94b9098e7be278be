// The quasi-static grasp controller (thesis ch. 3.2 with Example 4's grasp):
// from the block's pose and the tethers' measured directions to the tension
// each tether should carry. Pure computation over plain state; no physics.
//
// It works in the vertical x-z plane seen from -y, as the thesis's 2-D frame
// (x, y up): planar angles are counter-clockwise, so the planar block angle is
// minus block_angle_rad. Moments are taken about the pivot edge the block tips
// on; the pivot is a frictionless point contact pushing up.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tethersim/math/grasp_map.h"
#include "tethersim/math/wrench_rule.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/world/world_state.h"

namespace tethersim {

struct GraspCommand {
  Eigen::VectorXd desired_N;   // per controlled tether
  bool holding = false;        // inside the goal tolerance: hold against gravity only
  bool engaged = false;        // every tether has been taut (pretension reached)
  bool sliding_first = false;  // translate_first: still sliding at the tilt, before rotating
  Eigen::Vector3d wrench;      // W = (F_x [N], F_y [N], tau [N m]) about the pivot
  double integral_tau_N_m = 0.0;  // the integral parts of tau and F_x
  double integral_fx_N = 0.0;
  ForceStatus status = ForceStatus::kOk;
  bool clamped = false;
  bool pivot_friction = false;   // the tensions rely on the pivot's static friction (control.pivot_friction_use)
  double condition = 0.0;
  double angle_error_rad = 0.0;  // target minus current, as block_angle_rad
  double x_error_m = 0.0;        // target minus current reference x
};

class GraspController {
 public:
  // tethers: indices (into the scenario's tethers) of the tethers it commands.
  // x_start_m: the reference point's x at the start; the target is x_start + target_dx.
  GraspController(const Scenario& s, std::vector<int> tethers, double x_start_m, double control_dt_s);

  GraspCommand Update(const BlockState& block, const std::vector<TetherReading>& readings);

  // The x of the controlled reference point (pivot or centre) for a block state.
  static double ReferenceX(const Scenario& s, const BlockState& block);

 private:
  ControlConfig cfg_;
  WrenchRuleParams rule_;
  double mass_kg_, gravity_, ground_mu_;
  Eigen::Vector3d half_m_;
  std::vector<int> tethers_;
  double x_target_m_;
  Eigen::VectorXd last_good_;
  double control_dt_s_;
  double integral_tau_N_m_ = 0.0;   // planar, CCW
  double integral_fx_N_ = 0.0;
  bool engaged_ = false;
  // First-order low-pass (time constant control.state_filter_s) of a measurement.
  template <typename T>
  T Smooth(T* state, const T& value) const;

  bool holding_ = false;
  bool filter_started_ = false;
  std::vector<Eigen::Vector2d> direction_;  // smoothed planar tether directions at the block
  double vx_ = 0.0;                         // smoothed x speed of the reference point [m/s]
  double rate_ = 0.0;                       // smoothed planar angular rate [rad/s]
  bool sliding_first_;           // translate_first, before x is first reached
  double hold_angle_rad_ = 0.0;  // pose at which holding began
  double hold_x_m_ = 0.0;
};

}  // namespace tethersim
