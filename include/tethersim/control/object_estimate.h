// What the grasp controller knows of the object at a control step: its pose,
// low-passed rates, the pivot and reference points, its ground support (from
// the physics' contacts) and each controlled tether's attachment and
// low-passed direction. World frame, SI units. Pure computation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tethersim/math/support_set.h"
#include "tethersim/state/sim_state.h"

namespace tethersim {

struct TetherEstimate {
  Eigen::Vector3d p_attach_W = Eigen::Vector3d::Zero();   // attachment on the block
  Eigen::Vector3d u_W = Eigen::Vector3d::Zero();          // unit direction of the pull on the block, low-passed
  double tension_N = 0.0;       // as measured (the mean of the end sensors)
};

struct ObjectEstimate {
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_com_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();        // angular velocity, low-passed [rad/s]
  Eigen::Vector3d p_pivot_W = Eigen::Vector3d::Zero();  // the pivot edge's midpoint
  Eigen::Vector3d p_ref_W = Eigen::Vector3d::Zero();    // the steered reference point
  Eigen::Vector3d v_ref_W = Eigen::Vector3d::Zero();    // its velocity, low-passed [m/s]
  SupportSet support;                                   // the ground contacts, classified
  std::vector<TetherEstimate> tethers;                  // the controlled tethers, in order
};

// The block's support from the physics' ground contacts: the points with a
// gap of at most gap_m, points closer than gap_m merged.
SupportSet GroundSupport(const std::vector<GroundContact>& contacts, double gap_m);

class ObjectEstimator {
 public:
  // p_pivot_B, p_ref_B: body-frame points; filter_s: low-pass time constant
  // (0: none); contact_gap_m: as GroundSupport(). rolling_radius_m > 0: the
  // body rolls on the ground (a lying cylinder), so its pivot is its contact
  // line, that far below the centre of mass, not a point of the body (its
  // reference point is then its centre: the loader requires x_reference centre).
  ObjectEstimator(const Eigen::Vector3d& p_pivot_B, const Eigen::Vector3d& p_ref_B, double filter_s, double dt_s,
                  double contact_gap_m, double rolling_radius_m = 0.0);

  // readings: the controlled tethers' read-outs, in order.
  const ObjectEstimate& Update(const BlockState& block, const std::vector<GroundContact>& contacts,
                               const std::vector<const TetherReading*>& readings);
  const ObjectEstimate& estimate() const { return e_; }

 private:
  Eigen::Vector3d Smooth(const Eigen::Vector3d& state, const Eigen::Vector3d& value) const;

  Eigen::Vector3d p_pivot_B_, p_ref_B_;
  double filter_s_, dt_s_, contact_gap_m_, rolling_radius_m_;
  bool started_ = false;
  std::vector<Eigen::Vector3d> u_state_;   // the low-passed directions before normalising
  ObjectEstimate e_;
};

}  // namespace tethersim
