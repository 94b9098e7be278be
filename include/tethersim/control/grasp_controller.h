// The grasp controller (thesis ch. 3.2, made spatial and general in the number
// of tethers): each control step it estimates the block's state, updates its
// modes, asks the wrench rule for the wrench about the pivot, puts the ground
// support in the modes of the asked motion, and allocates the tensions with
// the LP (math/wrench_allocation.h) within each tether's bounds (its robot's
// traction and motors). Pure computation over plain state; no physics.
// World frame W (z up); wrenches about the pivot in N and N m, tensions in N.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tethersim/control/control_mode.h"
#include "tethersim/control/object_estimate.h"
#include "tethersim/control/pose_target.h"
#include "tethersim/control/progress_monitor.h"
#include "tethersim/control/wrench_law.h"
#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/wrench_allocation.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"

namespace tethersim {

// What a control step's allocation met (the CSV's control_status, the
// summary's allocation counts).
enum class GraspStatus {
  kMet = 0,              // the asked wrench, within the LP's residual tolerance
  kOutOfReach = 1,       // a wrench the tethers within their bounds and the ground's full friction cones cannot produce
  kFailed = 2,           // the solver failed
  kWithinReach = 3,      // not met as the asked motion's contact model has it (sliding friction at mu N, lifted
                         // points), but within reach of the tethers and the ground's whole friction cones: the
                         // residual of an over-determined request, not a wrench the grasp cannot make
};

struct GraspCommand {
  Eigen::VectorXd desired_N;   // per controlled tether
  bool holding = false;
  bool engaged = false;
  bool sliding_first = false;
  int waypoint = 0;
  Wrench wrench = Wrench::Zero();   // asked of tethers and ground, about the pivot, world frame
  GraspStatus status = GraspStatus::kMet;
  double residual_N = 0.0;          // the allocation's unmet force
  double residual_N_m = 0.0;        // and moment
  PoseError error;                  // toward the current waypoint
  int ground_contacts = 0;          // support points from the physics (before the lift-off modes)
  bool stalled = false;
  bool support_held = false;        // the tip guard held the support (control.tip_guard_rad): this step's
                                    // allocation is the re-solve with no support point sliding
};

class GraspController {
 public:
  // tethers: indices (into the scenario's tethers) of the tethers it commands.
  GraspController(const Scenario& s, std::vector<int> tethers, double control_dt_s);

  GraspCommand Update(double t_s, const BlockState& block, const std::vector<GroundContact>& contacts,
                      const std::vector<TetherReading>& readings);

  // The share of the yaw error the wrench rule sees from the next Update on
  // (control/repositioner.h: the object turns no faster than its robots
  // follow); 1 by default.
  void SetTurnShare(double share) { turn_share_ = share; }

  const std::vector<TargetPose>& targets() const { return targets_; }
  const ControlMode& mode() const { return mode_; }
  const ProgressMonitor& progress() const { return progress_; }
  const Eigen::VectorXd& upper_N() const { return upper_N_; }

 private:
  // The pose the rule steers toward now, and whether it has stiffness.
  TargetPose Setpoint(const TargetPose& target, const ObjectEstimate& est, bool* stiffness);
  // ground_out: the support points in the modes of the asked motion;
  // hold_support: none of them slides (the tip guard's fallback).
  AllocationProblem Problem(const ObjectEstimate& est, const GraspCommand& cmd, bool hold_support,
                            std::vector<SpatialContact>* ground_out) const;
  // The step's status from its allocation: met, failed, or (with a
  // residual) within reach or out of reach.
  GraspStatus Classify(const WrenchAllocation& a, const AllocationProblem& p, const std::vector<SpatialContact>& ground) const;

  Scenario s_;
  ControlConfig cfg_;
  std::vector<int> tethers_;
  std::vector<std::string> names_;
  Eigen::VectorXd upper_N_;        // per tether: min(max_tension_N, traction_use x its robot's pull)
  std::vector<bool> traction_bound_;
  std::vector<std::string> pull_limit_;   // what bounds each tether below control.max_tension_N, for the stall reason
  std::vector<TargetPose> targets_;
  double roll_r_m_;   // the radius the block rolls on as it tilts (a lying cylinder), else 0
  ObjectEstimator estimator_;
  ControlMode mode_;
  WrenchLaw law_;
  ProgressMonitor progress_;
  Eigen::VectorXd last_N_;
  bool was_holding_ = false;
  double turn_share_ = 1.0;
  TargetPose hold_pose_;           // where holding began (control.hold: entry)
  YawUnwrapper yaw_;               // the object's turn so far, not wrapped
};

}  // namespace tethersim
