#include "tethersim/control/attachment_planner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "tethersim/control/repositioner.h"
#include "tethersim/math/convex_hull_xy.h"
#include "tethersim/math/polyhedron.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Inside one of the convex parts, or within tol_m of its surface. The parts,
// not the true shape: a cylinder's grid points lie on its inscribed prism.
bool InParts(const std::vector<Polyhedron>& parts, const Eigen::Vector3d& p, double tol_m) {
  for (const Polyhedron& part : parts)
    if (WindingNumber(part, p) > 0.5 || DistanceToSurface(part, p) <= tol_m) return true;
  return false;
}

Eigen::Vector3d Normal(const Polyhedron& p, const Eigen::Vector3i& t) {
  const Eigen::Vector3d& a = p.vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = p.vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = p.vertices[static_cast<std::size_t>(t[2])];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
}

bool InTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& n) {
  const double tol = 1e-9;
  return (b - a).cross(p - a).dot(n) >= -tol && (c - b).cross(p - b).dot(n) >= -tol &&
         (a - c).cross(p - c).dot(n) >= -tol;
}

// The grid points of one planar face (its triangles share normal n): axes
// along its longest boundary edge and across it, steps of at most spacing_m
// that reach its ends exactly.
void FaceGrid(const Polyhedron& part, const std::vector<std::size_t>& face, const Eigen::Vector3d& n, double spacing_m,
              std::vector<Eigen::Vector3d>* out) {
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t t : face)
    for (int k = 0; k < 3; ++k) {
      const int a = part.triangles[t][k], b = part.triangles[t][(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double longest = 0.0;
  for (const auto& [e, count] : edges) {
    if (count != 1) continue;
    const Eigen::Vector3d d = part.vertices[static_cast<std::size_t>(e.second)] - part.vertices[static_cast<std::size_t>(e.first)];
    if (d.norm() > longest + 1e-12) {
      longest = d.norm();
      u = d.normalized();
    }
  }
  if (longest <= 0.0) return;
  const Eigen::Vector3d v = n.cross(u);
  const Eigen::Vector3d o = part.vertices[static_cast<std::size_t>(part.triangles[face.front()][0])];
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  for (std::size_t t : face)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = part.vertices[static_cast<std::size_t>(part.triangles[t][k])] - o;
      u0 = std::min(u0, d.dot(u));
      u1 = std::max(u1, d.dot(u));
      v0 = std::min(v0, d.dot(v));
      v1 = std::max(v1, d.dot(v));
    }
  const int nu = std::max(1, static_cast<int>(std::ceil((u1 - u0) / spacing_m - 1e-9)));
  const int nv = std::max(1, static_cast<int>(std::ceil((v1 - v0) / spacing_m - 1e-9)));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Eigen::Vector3d p = o + (u0 + (u1 - u0) * i / nu) * u + (v0 + (v1 - v0) * j / nv) * v;
      for (std::size_t t : face) {
        const Eigen::Vector3i& tri = part.triangles[t];
        if (InTriangle(p, part.vertices[static_cast<std::size_t>(tri[0])], part.vertices[static_cast<std::size_t>(tri[1])],
                       part.vertices[static_cast<std::size_t>(tri[2])], n)) {
          out->push_back(p);
          break;
        }
      }
    }
}

double DistanceToHull(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& hull) {
  if (hull.size() < 3) {
    double d = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& h : hull) d = std::min(d, (h - p).norm());
    return d;
  }
  bool inside = true;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()], ab = b - a;
    const double cross = ab.x() * (p - a).y() - ab.y() * (p - a).x();
    if (cross < 0) inside = false;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * ab - p).norm());
  }
  return inside ? 0.0 : d;
}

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

Geometry GeometryOf(const Scenario& s) {
  Geometry g;
  g.X_WB = InitialBlockPose(s);
  g.parts_B = ObjectParts_B(s.block);
  std::vector<Eigen::Vector3d> v_W;
  g.ground_z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) {
    v_W.push_back(g.X_WB * v);
    g.ground_z = std::min(g.ground_z, v_W.back().z());
  }
  for (std::size_t i : ConvexHullXY(v_W)) g.footprint_W.push_back(v_W[i].head<2>());
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) g.reach_m = std::max(g.reach_m, v.norm());
  std::set<int> replaced;
  for (const TetherSpec& t : s.tethers)
    if (t.end.type == TetherEndType::kRobot) replaced.insert(t.end.robot_index);
  for (std::size_t r = 0; r < s.robots.size(); ++r)
    if (!replaced.count(static_cast<int>(r))) g.kept_robots_W.emplace_back(s.robots[r].x_m, s.robots[r].y_m);
  const RobotModel& r = s.robot;
  const double length = std::max(r.chassis_size_m.x(), r.wheelbase_m + 2.0 * r.wheel_radius_m);
  const double width = std::max(r.chassis_size_m.y(), r.track_m + r.wheel_width_m);
  g.robot_radius_m = 0.5 * std::hypot(length, width);
  return g;
}

struct Placed {
  Eigen::Vector3d attach_W, hitch_W;
  Eigen::Vector2d robot_xy;
};

Placed Place(const Scenario& s, const Geometry& g, const AttachmentChoice& c) {
  Placed p;
  p.attach_W = g.X_WB * c.p_B;
  const Eigen::Vector2d dir(std::cos(c.azimuth_rad), std::sin(c.azimuth_rad));
  const Eigen::Vector2d hitch_xy = p.attach_W.head<2>() + c.distance_m * dir;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(c.azimuth_rad).toRotationMatrix();
  p.robot_xy = hitch_xy - R * s.robot.hitch_m.head<2>();
  p.hitch_W = Eigen::Vector3d(hitch_xy.x(), hitch_xy.y(), s.robot.wheel_radius_m + s.robot.hitch_m.z());
  return p;
}

// Whether a tether's straight line from its attachment (body frame, the block
// at X_WB) to a hitch clears the object: a point at distance d along it keeps
// min(clearance, d sin(plan.tether_departure_rad)) from the parts, so the line
// leaves at least that steeply from every face near the attachment (a tether
// may leave a corner along one face) and then keeps the clearance.
bool TetherClear(const Scenario& s, const Geometry& g, const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_B,
                 const Eigen::Vector3d& hitch_W) {
  const double tol = s.plan.tether_clearance_m + s.tether.radius_m;
  const double steep = std::sin(s.plan.tether_departure_rad);
  const Eigen::Vector3d a = X_WB * p_B;
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  // Samples no farther apart than half the clearance band (a tenth of a
  // millimetre at the least), so that a line cannot cut a corner between two.
  const double length = (hitch_W - a).norm();
  const int samples = static_cast<int>(std::ceil(length / std::max(0.5 * tol, 1e-4))) + 1;
  for (int k = 1; k <= samples; ++k) {
    const double d = length * k / samples;
    const Eigen::Vector3d q = a + (hitch_W - a) * (static_cast<double>(k) / samples);
    if (InParts(g.parts_B, X_BW * q, std::min(tol, d * steep))) return false;
  }
  return true;
}

bool AdmissibleIn(const Scenario& s, const Geometry& g, const AttachmentChoice& c, std::string* why) {
  const Placed p = Place(s, g, c);
  if (p.attach_W.z() - g.ground_z < s.plan.min_height_m) {
    if (why) *why = "the attachment is lower than plan.min_height_m";
    return false;
  }
  if (!TetherClear(s, g, g.X_WB, c.p_B, p.hitch_W)) {
    if (why) *why = "the tether's line passes through the object or within plan.tether_clearance_m of it";
    return false;
  }
  if (DistanceToHull(p.robot_xy, g.footprint_W) < g.robot_radius_m + s.plan.clearance_m) {
    if (why) *why = "the robot is within plan.clearance_m of the object's footprint";
    return false;
  }
  return true;
}

bool ApartFrom(const Scenario& s, const Geometry& g, const AttachmentChoice& c, const std::vector<AttachmentChoice>& set,
               std::size_t skip) {
  const Eigen::Vector2d xy = Place(s, g, c).robot_xy;
  for (const Eigen::Vector2d& k : g.kept_robots_W)
    if ((k - xy).norm() < 2.0 * g.robot_radius_m + s.plan.clearance_m) return false;
  for (std::size_t j = 0; j < set.size(); ++j) {
    if (j == skip) continue;
    if ((Place(s, g, set[j]).robot_xy - xy).norm() < 2.0 * g.robot_radius_m + s.plan.clearance_m) return false;
    if ((set[j].p_B - c.p_B).norm() < 1e-9) return false;   // one tether per point
  }
  return true;
}

std::vector<double> Distances(const PlanConfig& p) {
  std::vector<double> d;
  const int n = p.robot_distance_steps;
  for (int k = 0; k < n; ++k)
    d.push_back(n == 1 ? p.robot_distance_min_m
                       : p.robot_distance_min_m + (p.robot_distance_max_m - p.robot_distance_min_m) * k / (n - 1));
  return d;
}

Scenario WithAttachmentsIn(const Scenario& s, const Geometry& g, const std::vector<AttachmentChoice>& choices);

// A pose part of the way along the task, and the task that remains from it:
// the block's start keys and the control targets to set.
struct Waystation {
  std::string label;           // "1/4 of the way to the target"
  double x_m, y_m, yaw_rad, angle_rad, angle_y_rad;
  double shift_x_m, shift_y_m;   // the reference point's way so far: the robots move by it too
  double turn_rad = 0.0;         // the yaw so far: repositioning robots turn with the block by it
  double ref0_x_m = 0.0, ref0_y_m = 0.0;   // about the reference point's start
  double target_dx_m, target_dy_m, target_yaw_rad, target_angle_rad;
  std::vector<PoseTarget> path;
};

// The scenario from a waystation: the block started there, the task's rest as
// its targets, the robots moved along (search scenarios keep their simplex code).
void Apply(const Waystation& w, Scenario* v) {
  v->block.x_m = w.x_m;
  v->block.y_m = w.y_m;
  v->block.yaw_rad = w.yaw_rad;
  v->block.angle_rad = w.angle_rad;
  v->block.angle_y_rad = w.angle_y_rad;
  v->control.target_dx_m = w.target_dx_m;
  v->control.target_dy_m = w.target_dy_m;
  v->control.target_yaw_rad = w.target_yaw_rad;
  v->control.target_angle_rad = w.target_angle_rad;
  v->control.path = w.path;
  // The robots that reposition (a winch's carrier and a torque tracker keep their places).
  std::vector<bool> moves(v->robots.size(), false);
  for (const TetherSpec& t : v->tethers)
    if (EndRepositions(*v, t.end)) moves[static_cast<std::size_t>(t.end.robot_index)] = true;
  for (std::size_t i = 0; i < v->robots.size(); ++i) {
    RobotSpec& r = v->robots[i];
    if (v->control.reposition.enabled && moves[i] && w.turn_rad != 0.0) {
      // A repositioning robot keeps its bearing in the block's frame: it
      // turns with the block about the reference point.
      const Eigen::Vector2d d = Eigen::Rotation2Dd(w.turn_rad) * Eigen::Vector2d(r.x_m - w.ref0_x_m, r.y_m - w.ref0_y_m);
      r.x_m = w.ref0_x_m + d.x();
      r.y_m = w.ref0_y_m + d.y();
      r.heading_rad = std::remainder(r.heading_rad + w.turn_rad, kTwoPi);
    }
    r.x_m += w.shift_x_m;
    r.y_m += w.shift_y_m;
  }
}

// plan.path_samples poses evenly inside each leg of the task (linear in the
// reference point's position, the yaw and the tilt), the robots moved as far
// as the reference point, and turned with the block about it where they
// reposition (control.reposition, velocity trackers). None for a body that rolls, whose start pose cannot be tilted.
std::vector<Waystation> Waystations(const Scenario& s) {
  std::vector<Waystation> out;
  const int n = s.plan.path_samples;
  const ControlConfig& c = s.control;
  if (n <= 0 || RollingRadius(s.block, TiltAxis_B(c.tilt_axis)) > 0) return out;
  std::vector<PoseTarget> path = c.path;
  if (path.empty()) path.push_back({c.target_dx_m, c.target_dy_m, c.target_yaw_rad, c.target_angle_rad, 0.0});
  const bool tilt_x = c.tilt_axis == TiltAxis::kX;
  const Eigen::Vector3d ref0 = InitialBlockPose(s) * ReferencePoint_B(s);
  PoseTarget prev;
  prev.tilt_rad = tilt_x ? s.block.angle_rad : s.block.angle_y_rad;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const PoseTarget& to = path[k];
    for (int j = 1; j <= n; ++j) {
      const double f = static_cast<double>(j) / (n + 1);
      PoseTarget at;
      at.dx_m = prev.dx_m + f * (to.dx_m - prev.dx_m);
      at.dy_m = prev.dy_m + f * (to.dy_m - prev.dy_m);
      at.yaw_rad = prev.yaw_rad + f * (to.yaw_rad - prev.yaw_rad);
      at.tilt_rad = prev.tilt_rad + f * (to.tilt_rad - prev.tilt_rad);
      if (std::abs(at.tilt_rad) > 1.5) continue;   // past what a start pose can be (block.angle_rad, angle_y_rad: +-pi/2)
      Waystation w;
      w.x_m = s.block.x_m;
      w.y_m = s.block.y_m;
      w.yaw_rad = s.block.yaw_rad + at.yaw_rad;
      w.angle_rad = tilt_x ? at.tilt_rad : s.block.angle_rad;
      w.angle_y_rad = tilt_x ? s.block.angle_y_rad : at.tilt_rad;
      w.shift_x_m = at.dx_m;
      w.shift_y_m = at.dy_m;
      w.turn_rad = at.yaw_rad;
      w.ref0_x_m = ref0.x();
      w.ref0_y_m = ref0.y();
      for (std::size_t r = k; r < path.size(); ++r) {
        PoseTarget rest = path[r];
        rest.dx_m -= at.dx_m;
        rest.dy_m -= at.dy_m;
        rest.yaw_rad -= at.yaw_rad;
        w.path.push_back(rest);
      }
      if (c.path.empty()) {
        w.target_dx_m = w.path.front().dx_m;
        w.target_dy_m = w.path.front().dy_m;
        w.target_yaw_rad = w.path.front().yaw_rad;
        w.target_angle_rad = w.path.front().tilt_rad;
        w.path.clear();
      } else {
        w.target_dx_m = c.target_dx_m;
        w.target_dy_m = c.target_dy_m;
        w.target_yaw_rad = c.target_yaw_rad;
        w.target_angle_rad = c.target_angle_rad;
      }
      // Move the block so that its reference point is where the leg has it.
      // The start's reference point: the remaining targets may name the
      // other pivot edge (a path that tilts back), the block's point does not change.
      Scenario v = s;
      Apply(w, &v);
      const Eigen::Vector3d ref = InitialBlockPose(v) * ReferencePoint_B(s);
      w.x_m += ref0.x() + at.dx_m - ref.x();
      w.y_m += ref0.y() + at.dy_m - ref.y();
      char label[96];
      std::snprintf(label, sizeof label, "%d/%d of the way to %s", j, n + 1,
                    c.path.empty() ? std::string("the target").c_str() : ("waypoint " + std::to_string(k)).c_str());
      w.label = label;
      out.push_back(w);
    }
    prev = to;
  }
  return out;
}

// Candidates close to each other: attachments within plan.neighbour_spacings
// grid spacings, the direction within one step and the distance within one step.
std::vector<std::vector<int>> Neighbours(const Scenario& s, const std::vector<AttachmentChoice>& cands) {
  const double da = kTwoPi / s.plan.azimuths + 1e-9;
  const double dd = s.plan.robot_distance_steps > 1
                        ? (s.plan.robot_distance_max_m - s.plan.robot_distance_min_m) / (s.plan.robot_distance_steps - 1) + 1e-9
                        : 0.0;
  std::vector<std::vector<int>> nb(cands.size());
  for (std::size_t i = 0; i < cands.size(); ++i)
    for (std::size_t j = 0; j < cands.size(); ++j)
      if (i != j && (cands[i].p_B - cands[j].p_B).norm() <= s.plan.neighbour_spacings * s.plan.surface_spacing_m &&
          std::abs(std::remainder(cands[i].azimuth_rad - cands[j].azimuth_rad, kTwoPi)) <= da &&
          std::abs(cands[i].distance_m - cands[j].distance_m) <= dd)
        nb[i].push_back(static_cast<int>(j));
  return nb;
}

class Search {
 public:
  Search(const Scenario& s, PlanReport* report)
      : s_(s), search_s_(s), g_(GeometryOf(s)), report_(report), stations_(Waystations(s)) {
    search_s_.control.lp_solver = s.plan.lp_solver;
  }

  void SetCandidates(std::vector<AttachmentChoice> cands) {
    cands_ = std::move(cands);
    nb_ = Neighbours(s_, cands_);
  }

  std::vector<AttachmentChoice> Choices(const std::vector<int>& set) const {
    std::vector<AttachmentChoice> out;
    for (int i : set) out.push_back(cands_[static_cast<std::size_t>(i)]);
    return out;
  }

  bool Apart(int c, const std::vector<int>& set, std::size_t skip_a, std::size_t skip_b = static_cast<std::size_t>(-1)) const {
    std::vector<AttachmentChoice> others;
    for (std::size_t j = 0; j < set.size(); ++j)
      if (j != skip_a && j != skip_b) others.push_back(cands_[static_cast<std::size_t>(set[j])]);
    return ApartFrom(s_, g_, cands_[static_cast<std::size_t>(c)], others, others.size());
  }

  // The needed motions' margins at the start, then (unless the start alone
  // already scores below bar) at each waystation: there a tether whose line
  // would pass through the object counts as a motion no tension balances.
  PlanScore Score(const std::vector<int>& set, const PlanScore* bar = nullptr) {
    ++report_->evaluations;
    return ScoreOfSet(search_s_, Choices(set), bar);
  }

  // base: the scenario whose simplex code scores (the search's or the input's).
  PlanScore ScoreOfSet(const Scenario& base, const std::vector<AttachmentChoice>& choices,
                       const PlanScore* bar = nullptr) const {
    const Scenario w = WithAttachmentsIn(base, g_, choices);
    TaskFeasibility f = AnalyzeTask(w, true);
    const PlanScore start = ScoreOf(f, report_->moment_arm_m);
    if (bar && (start.unbalanced > bar->unbalanced ||
                (start.unbalanced == bar->unbalanced && start.margin_N < bar->margin_N - 1e-9)))
      return start;   // the waystations can only lower it
    int wrapped = 0;
    for (const Waystation& st : stations_) {
      Scenario v = w;
      Apply(st, &v);
      const Eigen::Isometry3d X = InitialBlockPose(v);
      for (std::size_t i = 0; i < v.tethers.size(); ++i)
        if (v.tethers[i].end.type == TetherEndType::kRobot &&
            !TetherClear(s_, g_, X, v.tethers[i].block_point_m, InitialFarAttachment(v, static_cast<int>(i))))
          ++wrapped;
      for (MotionMargin m : AnalyzeTask(v, true).motions) {
        // Holding is scored once, with the robots at their starts (as
        // tethersim analyze does), not again from each pose.
        if (m.motion == "hold at target") continue;
        m.motion = st.label + ": " + m.motion;
        f.motions.push_back(m);
      }
    }
    PlanScore sc = ScoreOf(f, report_->moment_arm_m);
    sc.unbalanced += wrapped;
    sc.infeasible += wrapped;
    return sc;
  }

  AttachmentPlan PlanOf(const std::vector<AttachmentChoice>& set) const {
    AttachmentPlan p;
    p.choices = set;
    p.scenario = WithAttachmentsIn(s_, g_, set);
    p.feasibility = AnalyzeTask(p.scenario);
    p.score = ScoreOfSet(s_, set);
    return p;
  }

  int waystations() const { return static_cast<int>(stations_.size()); }

  // Each robot in turn takes the candidate that scores best with the others
  // kept; then each pair of robots moves together to the best pair of their
  // neighbours (a symmetric pair of tethers leaves a balance only together);
  // until a pass changes nothing.
  std::vector<int> Improve(std::vector<int> set, PlanScore* score) {
    *score = Score(set);
    for (int round = 0; round < s_.plan.rounds; ++round) {
      bool changed = false;
      for (std::size_t k = 0; k < set.size(); ++k) {
        const int kept = set[k];
        int best = kept;
        for (int c = 0; c < static_cast<int>(cands_.size()); ++c) {
          if (c == kept || !Apart(c, set, k)) continue;
          set[k] = c;
          const PlanScore sc = Score(set, score);
          if (Better(sc, *score)) {
            *score = sc;
            best = c;
          }
        }
        set[k] = best;
        changed = changed || best != kept;
      }
      for (std::size_t i = 0; i < set.size(); ++i)
        for (std::size_t j = i + 1; j < set.size(); ++j) {
          const int ki = set[i], kj = set[j];
          int bi = ki, bj = kj;
          const std::vector<int>& ai = nb_[static_cast<std::size_t>(ki)];
          const std::vector<int>& aj = nb_[static_cast<std::size_t>(kj)];
          for (int a : ai)
            for (int b : aj) {
              if (a == ki || b == kj || a == b) continue;
              if (!Apart(a, set, i, j) || !Apart(b, set, i, j)) continue;
              const std::vector<AttachmentChoice> pair{cands_[static_cast<std::size_t>(a)]};
              if (!ApartFrom(s_, g_, cands_[static_cast<std::size_t>(b)], pair, 1)) continue;
              set[i] = a;
              set[j] = b;
              const PlanScore sc = Score(set, score);
              if (Better(sc, *score)) {
                *score = sc;
                bi = a;
                bj = b;
              }
            }
          set[i] = bi;
          set[j] = bj;
          changed = changed || bi != ki || bj != kj;
        }
      if (!changed) break;
    }
    return set;
  }

  const Geometry& geometry() const { return g_; }

 private:
  const Scenario& s_;
  Scenario search_s_;   // s_ with the search's simplex code
  Geometry g_;
  PlanReport* report_;
  std::vector<Waystation> stations_;
  std::vector<AttachmentChoice> cands_;
  std::vector<std::vector<int>> nb_;
};

int RobotEndTethers(const Scenario& s) {
  int n = 0;
  for (const TetherSpec& t : s.tethers) n += t.end.type == TetherEndType::kRobot ? 1 : 0;
  return n;
}


}  // namespace

bool Better(const PlanScore& a, const PlanScore& b) {
  if (a.unbalanced != b.unbalanced) return a.unbalanced < b.unbalanced;
  for (std::size_t i = 0; i < std::min(a.margins_N.size(), b.margins_N.size()); ++i) {
    if (a.margins_N[i] > b.margins_N[i] + 1e-9) return true;
    if (a.margins_N[i] < b.margins_N[i] - 1e-9) return false;
  }
  return false;
}

PlanScore ScoreOf(const TaskFeasibility& f, double moment_arm_m) {
  PlanScore sc;
  sc.margin_N = std::numeric_limits<double>::infinity();
  for (const MotionMargin& m : f.motions) {
    if (!m.needed) continue;
    if (!m.feasible) ++sc.infeasible;
    // Unbalanced: a motion no tensions balance, or a hold that none can do
    // (its margin is an unmet force, blind to an unmet moment).
    if ((!std::isfinite(m.margin) && m.margin < 0) || (m.motion == "hold at target" && !m.feasible)) {
      ++sc.unbalanced;
      continue;
    }
    const double as_force = m.unit == "N m" ? m.margin / moment_arm_m : m.margin;
    sc.margins_N.push_back(as_force);
    if (as_force < sc.margin_N) {
      sc.margin_N = as_force;
      sc.weakest = m.motion;
    }
  }
  if (sc.unbalanced > 0 && !std::isfinite(sc.margin_N)) sc.margin_N = -std::numeric_limits<double>::infinity();
  std::sort(sc.margins_N.begin(), sc.margins_N.end());
  return sc;
}

double MomentArm_m(const Scenario& s) {
  if (s.plan.moment_arm_m > 0) return s.plan.moment_arm_m;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 0.5 * (hi - lo).norm();
}

std::vector<Eigen::Vector3d> SurfacePoints_B(const BlockConfig& b, double spacing_m) {
  const std::vector<Polyhedron> parts = ObjectParts_B(b);
  std::vector<Eigen::Vector3d> grid;
  for (const Polyhedron& part : parts) {
    // Triangles grouped into planar faces by their normal (convex parts).
    std::vector<bool> used(part.triangles.size(), false);
    for (std::size_t t = 0; t < part.triangles.size(); ++t) {
      if (used[t]) continue;
      const Eigen::Vector3d n = Normal(part, part.triangles[t]);
      if (n.isZero()) continue;
      std::vector<std::size_t> face;
      for (std::size_t u = t; u < part.triangles.size(); ++u)
        if (!used[u] && Normal(part, part.triangles[u]).dot(n) > 1.0 - 1e-9) {
          used[u] = true;
          face.push_back(u);
        }
      std::vector<Eigen::Vector3d> pts;
      FaceGrid(part, face, n, spacing_m, &pts);
      for (const Eigen::Vector3d& p : pts)
        if (!InParts(parts, p + 1e-4 * n, 0.0)) grid.push_back(p);
    }
  }
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : grid) {
    bool near = false;
    for (const Eigen::Vector3d& q : kept)
      if ((q - p).norm() < 0.5 * spacing_m) {
        near = true;
        break;
      }
    if (!near) kept.push_back(p);
  }
  return kept;
}

Scenario WithAttachments(const Scenario& s, const std::vector<AttachmentChoice>& choices) {
  return WithAttachmentsIn(s, GeometryOf(s), choices);
}

namespace {

Scenario WithAttachmentsIn(const Scenario& s, const Geometry& g, const std::vector<AttachmentChoice>& choices) {
  Scenario out = s;
  std::vector<int> ends;   // the robot-end tethers, in order
  for (std::size_t i = 0; i < s.tethers.size(); ++i)
    if (s.tethers[i].end.type == TetherEndType::kRobot) ends.push_back(static_cast<int>(i));
  if (ends.empty()) throw std::invalid_argument("tethers: no tether has a robot end to take the robots' model from");
  std::set<int> replaced;
  for (int i : ends) replaced.insert(s.tethers[static_cast<std::size_t>(i)].end.robot_index);
  out.robots.clear();
  std::set<std::string> names;
  for (std::size_t r = 0; r < s.robots.size(); ++r)
    if (!replaced.count(static_cast<int>(r))) {
      out.robots.push_back(s.robots[r]);
      names.insert(s.robots[r].name);
    }
  std::vector<TetherSpec> kept;
  for (const TetherSpec& t : s.tethers)
    if (t.end.type != TetherEndType::kRobot) kept.push_back(t);
  // A kept tether on a robot (a winch's drum) follows its robot to its new index.
  for (TetherSpec& t : kept) {
    if (t.end.robot_index < 0) continue;
    for (std::size_t r = 0; r < out.robots.size(); ++r)
      if (out.robots[r].name == t.end.robot) t.end.robot_index = static_cast<int>(r);
  }
  std::set<std::string> tether_names;
  for (const TetherSpec& t : kept) tether_names.insert(t.name);
  auto unique = [](std::set<std::string>& taken, std::string name, const std::string& stem, std::size_t k) {
    if (name.empty() || taken.count(name)) {
      int n = static_cast<int>(k) + 1;
      do name = stem + std::to_string(n++);
      while (taken.count(name));
    }
    taken.insert(name);
    return name;
  };
  out.tethers = kept;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    const bool has = k < ends.size();
    const TetherSpec& t0 = s.tethers[static_cast<std::size_t>(has ? ends[k] : ends.back())];
    const RobotSpec& r0 = s.robots[static_cast<std::size_t>(t0.end.robot_index)];
    const Placed p = Place(s, g, choices[k]);
    RobotSpec r = r0;
    r.name = unique(names, has ? r0.name : "", "robot", k);
    r.x_m = p.robot_xy.x();
    r.y_m = p.robot_xy.y();
    r.heading_rad = std::remainder(choices[k].azimuth_rad, kTwoPi);
    TetherSpec t = t0;
    t.name = unique(tether_names, has ? t0.name : "", "tether", k);
    t.block_point_m = choices[k].p_B;
    // The chain spans the straight distance (with the slack); a spring at the
    // block end adds its rest length.
    t.length_m = (p.hitch_W - p.attach_W).norm() * (1.0 + s.plan.slack) +
                 (s.tether.spring.enabled ? s.tether.spring.rest_length_m : 0.0);
    t.end.robot = r.name;
    t.end.robot_index = static_cast<int>(out.robots.size());
    out.robots.push_back(r);
    out.tethers.push_back(t);
  }
  return out;
}

}  // namespace

std::vector<AttachmentChoice> EvenlySpaced(const Scenario& s, int n) {
  const Geometry g = GeometryOf(s);
  const std::vector<double> d = Distances(s.plan);
  const double reach = 2.0 * g.reach_m + 1.0;
  const Eigen::Isometry3d X_BW = g.X_WB.inverse();
  std::vector<AttachmentChoice> out;
  for (int k = 0; k < n; ++k) {
    AttachmentChoice c;
    c.azimuth_rad = std::remainder(s.block.yaw_rad + kTwoPi * k / n, kTwoPi);
    const Eigen::Vector3d o = g.X_WB.translation();
    const Eigen::Vector3d dir(std::cos(c.azimuth_rad), std::sin(c.azimuth_rad), 0.0);
    // From outside inward to the first point in the solid, then bisected.
    double outside = reach, inside = -1.0;
    const int steps = 2000;
    for (int j = steps; j >= 0; --j) {
      const double t = reach * j / steps;
      if (InParts(g.parts_B, X_BW * (o + t * dir), 0.0)) {
        inside = t;
        outside = reach * (j + 1) / steps;
        break;
      }
    }
    if (inside >= 0.0) {
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (inside + outside);
        (InParts(g.parts_B, X_BW * (o + mid * dir), 0.0) ? inside : outside) = mid;
      }
      c.p_B = X_BW * (o + inside * dir);
    } else {
      // The ray misses the solid (its centre of mass lies outside it, as an
      // L's can): the surface point nearest the ray's direction and height.
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& p_B : SurfacePoints_B(s.block, s.plan.surface_spacing_m)) {
        const Eigen::Vector3d p = g.X_WB * p_B - o;
        const double off = std::abs(std::remainder(std::atan2(p.y(), p.x()) - c.azimuth_rad, kTwoPi)) +
                           std::abs(p.z()) / g.reach_m;
        if (off < best) {
          best = off;
          c.p_B = p_B;
        }
      }
    }
    c.distance_m = d[d.size() / 2];
    out.push_back(c);
  }
  return out;
}

bool Admissible(const Scenario& s, const AttachmentChoice& c, std::string* why) {
  return AdmissibleIn(s, GeometryOf(s), c, why);
}

PlanReport PlanAttachments(const Scenario& s) {
  if (!s.control.enabled)
    throw std::invalid_argument("control.enabled: is false; plan-attachments plans for the controller's target");
  if (RobotEndTethers(s) == 0)
    throw std::invalid_argument("tethers: no tether has a robot end to take the robots' model from");
  PlanReport report;
  report.moment_arm_m = MomentArm_m(s);
  const int n = s.plan.robots > 0 ? s.plan.robots : RobotEndTethers(s);
  Search search(s, &report);
  const Geometry& g = search.geometry();

  const std::vector<Eigen::Vector3d> points = SurfacePoints_B(s.block, s.plan.surface_spacing_m);
  report.surface_points = static_cast<int>(points.size());
  // The naive set's own choices are candidates too (when admissible), so that
  // the search starts from it exactly and ends no worse; they follow the grid's.
  const std::vector<AttachmentChoice> even = EvenlySpaced(s, n);
  std::vector<AttachmentChoice> even_admissible;
  for (const AttachmentChoice& e : even)
    if (AdmissibleIn(s, g, e, nullptr)) even_admissible.push_back(e);
  // The neighbour lists grow with the square of the candidates, and each
  // pass scores every one for every robot: refuse a grid that would take
  // hours rather than run it, as soon as it is known to be one.
  constexpr std::size_t kMaxCandidates = 20000;
  std::vector<AttachmentChoice> cands;
  for (const Eigen::Vector3d& p : points)
    for (int a = 0; a < s.plan.azimuths; ++a)
      for (double d : Distances(s.plan)) {
        AttachmentChoice c{p, std::remainder(s.block.yaw_rad + kTwoPi * a / s.plan.azimuths, kTwoPi), d};
        if (AdmissibleIn(s, g, c, nullptr)) cands.push_back(c);
        if (cands.size() + even_admissible.size() > kMaxCandidates)
          throw std::invalid_argument("plan.surface_spacing_m: gives more than " + std::to_string(kMaxCandidates) +
                                      " candidates (with plan.azimuths and plan.robot_distance_steps) from its " +
                                      std::to_string(points.size()) + " surface points; raise it or lower the others");
      }
  cands.insert(cands.end(), even_admissible.begin(), even_admissible.end());
  report.candidates = static_cast<int>(cands.size());
  search.SetCandidates(cands);

  report.evenly_spaced = search.PlanOf(even);
  report.waystations = search.waystations();

  // Starting sets: the evenly spaced one (each choice moved to its nearest
  // admissible candidate), then random ones.
  std::vector<std::vector<int>> starts;
  if (!cands.empty()) {
    std::vector<int> snapped;
    for (const AttachmentChoice& e : even) {
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int c = 0; c < static_cast<int>(cands.size()); ++c) {
        const AttachmentChoice& cc = cands[static_cast<std::size_t>(c)];
        const double dd = (cc.p_B - e.p_B).norm() + 0.1 * std::abs(std::remainder(cc.azimuth_rad - e.azimuth_rad, kTwoPi)) +
                          std::abs(cc.distance_m - e.distance_m);
        if (dd < best_d && search.Apart(c, snapped, snapped.size())) {
          best_d = dd;
          best = c;
        }
      }
      if (best >= 0) snapped.push_back(best);
    }
    if (snapped.size() == even.size()) starts.push_back(snapped);
    std::mt19937_64 rng(s.seed);
    for (int r = 0; r < s.plan.restarts; ++r) {
      std::vector<int> set;
      for (int tries = 0; tries < 1000 && static_cast<int>(set.size()) < n; ++tries) {
        const int c = static_cast<int>(rng() % cands.size());
        if (search.Apart(c, set, set.size())) set.push_back(c);
      }
      if (static_cast<int>(set.size()) == n) starts.push_back(set);
    }
  }
  bool found = false;
  std::vector<int> best_set;
  PlanScore best_score;
  for (const std::vector<int>& start : starts) {
    PlanScore sc;
    const std::vector<int> set = search.Improve(start, &sc);
    if (!found || Better(sc, best_score)) {
      found = true;
      best_set = set;
      best_score = sc;
    }
  }
  report.found = found;
  report.best = found ? search.PlanOf(search.Choices(best_set)) : report.evenly_spaced;
  report.best.scenario.name = s.name.substr(0, 56) + "_planned";
  return report;
}

}  // namespace tethersim
