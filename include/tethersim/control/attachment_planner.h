// Where to attach the robots' tethers (`tethersim plan-attachments`): points
// on the object's surface and the robots' starting places that make the
// scenario's task wrench-feasible (control/task_feasibility.h) with the
// largest margin within the tension and traction limits. A local search over
// a grid of candidates (the plan.* keys), scored with plan.lp_solver in a
// max-min order: each robot in turn takes the best candidate, then each pair
// of robots the best pair of neighbouring ones, from the evenly spaced set and
// from random sets. Body frame B (origin at the centre of mass), world frame W
// at the start; metres, radians, newtons. Pure computation. In src/control/:
// planner_geometry (the start's geometry, the checks of one choice),
// surface_points, attachment_candidates (distances, neighbours, the evenly
// spaced set), planned_scenario (WithAttachments), waystations, plan_score
// (scoring a set) and attachment_search (the search).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "tethersim/control/task_feasibility.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

// One robot's tether: where it attaches and where its robot starts.
struct AttachmentChoice {
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();   // the attachment, on the surface
  double azimuth_rad = 0.0;   // the direction from the attachment to the robot's hitch, about world +z; the robot faces it
  double distance_m = 0.0;    // horizontal distance from the attachment to the hitch
};

// How well a set of choices does the task, at the start and at
// plan.path_samples poses inside each leg of the task (the robots moved with
// the block's reference point, not turned): first the number of needed
// motions no tensions within the bounds can even balance (and, once per
// tether and pose, of tethers whose line would pass through the object there), then the margins of the
// needed motions from the least up, compared in turn (the least first, then
// the next: a max-min order that also ranks what a binding motion leaves
// equal). A margin is tethersim analyze's "largest beyond breakaway", a
// moment's divided by the moment arm; holding at the target, the smallest gap
// of a tension to its upper bound (a hold no tensions can do is unbalanced).
struct PlanScore {
  int unbalanced = 0;
  int infeasible = 0;   // needed motions the tethers cannot do (the unbalanced among them)
  double margin_N = -std::numeric_limits<double>::infinity();   // the least
  std::vector<double> margins_N;   // every balanced needed motion's, ascending
  std::string weakest;   // the motion with the least margin
  bool feasible() const { return unbalanced == 0 && infeasible == 0; }
};
// a does the task strictly better than b.
bool Better(const PlanScore& a, const PlanScore& b);

struct AttachmentPlan {
  std::vector<AttachmentChoice> choices;   // one per robot
  Scenario scenario;                       // the input with these tethers and robots
  TaskFeasibility feasibility;             // every motion at the start, as tethersim analyze reports it
  PlanScore score;                         // at the start and along the task, with control.lp_solver
};

struct PlanReport {
  bool found = false;             // some admissible set was searched (else best is the naive set, not checked for admissibility)
  AttachmentPlan best;            // its scenario named after the input's, + "_planned"
  AttachmentPlan evenly_spaced;   // the naive set it is compared with
  int surface_points = 0;         // candidate attachments on the surface
  int candidates = 0;             // admissible (attachment, azimuth, distance) triples
  int evaluations = 0;            // sets scored
  int waystations = 0;            // poses along the task each set is also scored at
  double moment_arm_m = 0.0;
};

// The search. Throws std::invalid_argument (naming the key) when the scenario
// has no task to plan for (control.enabled false, or no tether with a robot
// end to take the robots' model from), or when its grid gives more than
// 20,000 candidates.
PlanReport PlanAttachments(const Scenario& s);

// The pieces, each testable alone.

// Points on the outer surface of the object, on a grid of about spacing_m on
// each face of its convex parts (a face between two parts is not surface),
// thinned so that no two are closer than half the spacing.
std::vector<Eigen::Vector3d> SurfacePoints_B(const BlockConfig& b, double spacing_m);

// The scenario with its robot-end tethers and their robots replaced by one
// tether and robot per choice: the k-th keeps the k-th one's names, tracker and
// drive (beyond those, the last one's, renamed), its length the straight
// distance times 1 + plan.slack (plus the spring's rest length when
// tether.spring.enabled). Other tethers and robots stay.
Scenario WithAttachments(const Scenario& s, const std::vector<AttachmentChoice>& choices);

// The naive set: n attachments at the height of the centre of mass, where the
// horizontal rays from it at the block's yaw + 2 pi k / n leave the surface,
// each robot straight out along its ray at the middle candidate distance (of
// an even number, the greater of the middle two). A
// ray that misses the solid (a centre of mass outside it) takes the surface
// grid point nearest its direction and height.
std::vector<AttachmentChoice> EvenlySpaced(const Scenario& s, int n);

// Whether one choice can be built: the attachment at least plan.min_height_m
// above the object's lowest point, its tether's line clear of the object (the
// departure cone of plan.tether_departure_rad, then plan.tether_clearance_m plus
// the tether's radius), its robot's footprint clear of the object's. why says
// what fails.
bool Admissible(const Scenario& s, const AttachmentChoice& c, std::string* why);

PlanScore ScoreOf(const TaskFeasibility& f, double moment_arm_m);

// plan.moment_arm_m, or half the diagonal of the object's bounding box.
double MomentArm_m(const Scenario& s);

}  // namespace tethersim
