// Repositioning (control.reposition): a layer above the tension trackers that
// moves each velocity-tracked robot around its tether's block attachment so that the tether
// keeps, in the object's yaw frame, the bearing it had when control began.
// A rigid turn and slide of the whole team about world z changes none of the
// grasp's margins (ground friction is isotropic and gravity is along z), so
// the margins that `analyze` and `plan-attachments` compute at the start hold
// along the whole task, however far the object turns; the team turns as one,
// so no robot passes another and no tether wraps the object. Angles are about
// world +z [rad], positions in the world frame [m]. Pure computation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tethersim/control/pose_target.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

// What one robot is asked, beyond tracking its tension.
struct BearingCommand {
  double error_rad = 0.0;          // the station's bearing minus the tether's, wrapped to [-pi, pi]
  double tangential_m_s = 0.0;     // speed asked around the attachment, counter-clockwise positive
  double reach_m = 0.0;            // the horizontal distance from the attachment to the hitch
};

// The bearing of the line from a tether's block attachment to its robot's
// hitch, seen from above.
double TetherBearing(const Eigen::Vector3d& p_attach_W, const Eigen::Vector3d& p_hitch_W);

// Whether a tether end's robot repositions when control.reposition is on: a
// robot end whose robot has a velocity tracker (a torque tracker sets the
// pull, not the speed, so it keeps its place; a winch's carrier is held).
bool EndRepositions(const Scenario& s, const TetherEnd& e);

class Repositioner {
 public:
  // moves[k]: whether robot k repositions (a velocity-tracked robot); the
  // others keep their places and are not counted in TurnShare().
  Repositioner(const RepositionConfig& cfg, std::vector<bool> moves);

  // Robot k's command from the object's turn and its tether's ends; the
  // first call for k records its station (the bearing now, in the object's
  // yaw frame).
  BearingCommand Update(int k, double object_yaw_rad, const Eigen::Vector3d& p_attach_W, const Eigen::Vector3d& p_hitch_W);

  bool enabled() const { return cfg_.enabled; }
  // The share of the yaw error the wrench rule may see now, in [0, 1], from
  // the largest bearing error of the last updates (1: none lags; 0: one lags
  // by max_lag_rad or more). 1 when off or without a limit.
  double TurnShare() const;
  // Call before a round of Update()s.
  void BeginRound() { largest_error_rad_ = 0.0; }

 private:
  RepositionConfig cfg_;
  std::vector<bool> moves_, started_;
  std::vector<double> station_B_rad_;   // each tether's bearing in the object's yaw frame
  double largest_error_rad_ = 0.0;
};

}  // namespace tethersim
