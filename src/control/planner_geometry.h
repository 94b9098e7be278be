// The attachment planner's view of the scenario's start (internal to
// tethersim_control; the search is control/attachment_planner.h): the object's
// convex parts and footprint, a robot's bounding circle, and the checks one
// choice of attachment and robot place must pass (the attachment's height,
// the tether's line clear of the object, the robot clear of the object and of
// the other robots). Body frame B (origin at the centre of mass), world frame
// W at the start; metres, radians. Pure computation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "tethersim/control/attachment_planner.h"
#include "tethersim/math/polyhedron.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim::planning {

inline constexpr double kTwoPi = 6.283185307179586;

// Inside one of the convex parts, or within tol_m of its surface. The parts,
// not the true shape: a cylinder's grid points lie on its inscribed prism.
bool InParts(const std::vector<Polyhedron>& parts, const Eigen::Vector3d& p, double tol_m);

// A point's distance [m] to a convex hull in the xy plane (counter-clockwise), 0 inside.
double DistanceToHull(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& hull);

// What the search needs of the start, computed once.
struct Geometry {
  Eigen::Isometry3d X_WB;
  std::vector<Polyhedron> parts_B;
  std::vector<Eigen::Vector2d> footprint_W;   // the object's hull seen from above
  double ground_z = 0.0;                      // its lowest point
  double robot_radius_m = 0.0;                // a robot's bounding circle
  double reach_m = 0.0;                       // the farthest vertex from the centre of mass
  std::vector<Eigen::Vector2d> kept_robots_W; // robots the plan keeps (none of its tethers ends at them)
};

Geometry GeometryOf(const Scenario& s);

// Where one choice puts its attachment, its robot's hitch (world frame, m) and
// its robot's reference point (world xy, m).
struct Placed {
  Eigen::Vector3d attach_W, hitch_W;
  Eigen::Vector2d robot_xy;
};

Placed Place(const Scenario& s, const Geometry& g, const AttachmentChoice& c);

// Whether a tether's straight line from its attachment (body frame, the block
// at X_WB) to a hitch clears the object: a point at distance d along it keeps
// min(clearance, d sin(plan.tether_departure_rad)) from the parts, so the line
// leaves at least that steeply from every face near the attachment (a tether
// may leave a corner along one face) and then keeps the clearance.
bool TetherClear(const Scenario& s, const Geometry& g, const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_B,
                 const Eigen::Vector3d& hitch_W);

// Admissible (attachment_planner.h) with the start's geometry computed once.
bool AdmissibleIn(const Scenario& s, const Geometry& g, const AttachmentChoice& c, std::string* why);

// Whether c's robot keeps clear of the kept robots and of set's (but its
// skip-th), and c's attachment is not one of set's (one tether per point).
bool ApartFrom(const Scenario& s, const Geometry& g, const AttachmentChoice& c, const std::vector<AttachmentChoice>& set,
               std::size_t skip);

}  // namespace tethersim::planning
