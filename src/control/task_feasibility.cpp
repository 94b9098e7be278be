#include "tethersim/control/task_feasibility.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tethersim/control/allocation_solver.h"
#include "tethersim/control/ground_contacts.h"
#include "tethersim/control/pose_target.h"
#include "tethersim/control/repositioner.h"
#include "tethersim/control/robot_limits.h"
#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/wrench_allocation.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace {

struct Start {
  Eigen::Isometry3d X_WB;
  std::vector<int> tethers;                  // the controlled (robot- and winch-end) tethers
  std::vector<Eigen::Vector3d> attach_W, far_W;
  Eigen::VectorXd min_N, max_N;
  std::vector<Eigen::Vector3d> support_W;    // the body's lowest vertices, on the ground
};

Start StartOf(const Scenario& s, const Eigen::Isometry3d& X) {
  Start st;
  st.X_WB = X;
  std::vector<double> lo, hi;
  for (std::size_t i = 0; i < s.tethers.size(); ++i) {
    if (!IsControlledEnd(s.tethers[i].end.type)) continue;
    st.tethers.push_back(static_cast<int>(i));
    st.attach_W.push_back(X * s.tethers[i].block_point_m);
    st.far_W.push_back(InitialFarAttachment(s, static_cast<int>(i)));
    lo.push_back(s.control.min_tension_N);
    hi.push_back(AllocationLimit_N(s, static_cast<int>(i)));
  }
  st.min_N = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<int>(lo.size()));
  st.max_N = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<int>(hi.size()));
  st.support_W = BaseVertices_W(s.block, X);   // exact geometry: no contact gap
  return st;
}

// The problem about O: the tethers from their attachments toward their far
// ends, the given ground contacts, and the wrench that holds the block still.
AllocationProblem Holding(const Scenario& s, const Start& st, const Eigen::Vector3d& O,
                          const std::vector<SpatialContact>& ground) {
  std::vector<SpatialContact> tethers;
  for (std::size_t k = 0; k < st.tethers.size(); ++k) {
    SpatialContact c;
    c.p_OC = st.attach_W[k] - O;
    const Eigen::Vector3d d = st.far_W[k] - st.attach_W[k];
    c.n_O = d.norm() > 1e-12 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
    tethers.push_back(c);
  }
  AllocationProblem p;
  p.solver = ToLpSolver(s.control.lp_solver);
  p.tethers = SpatialGraspMap(tethers);
  p.contacts = ground.empty() ? Eigen::MatrixXd(6, 0) : SpatialGraspMap(ground);
  p.min_N = st.min_N;
  p.max_N = st.max_N;
  const Eigen::Vector3d Mg(0, 0, -s.block.mass_kg * s.gravity_m_s2);
  p.wrench.head<3>() = -Mg;
  p.wrench.tail<3>() = -(st.X_WB.translation() - O).cross(Mg);
  return p;
}

// What holds one tether at its bound: " at <the limit> (<value and why>)".
std::string LimitOf(const Scenario& s, const TetherEnd& end, double bound) {
  char buf[160];
  const PullLimit limit = EndPullLimit(s, end);
  const char* whose = end.type == TetherEndType::kWinch ? "the winch's robot's" : "the robots'";
  if (bound < s.control.max_tension_N && limit == PullLimit::kWinchTorque) {
    std::snprintf(buf, sizeof buf, " at the winch's pull limit (%.3g N: %.2f x its motor torque less friction over the drum radius)",
                  bound, s.control.traction_use);
  } else if (bound < s.control.max_tension_N && limit == PullLimit::kTraction) {
    std::snprintf(buf, sizeof buf, " at %s pull limit (%.3g N: %.2f x wheel-ground mu %.2f x the robot's weight%s)",
                  whose, bound, s.control.traction_use, s.robot.wheel_ground_mu,
                  end.type == TetherEndType::kWinch ? " with its winch" : "");
  } else if (bound < s.control.max_tension_N) {
    std::snprintf(buf, sizeof buf, " at %s pull limit (%.3g N: %.2f x the motors' torque %.3g N m over the wheel radius, x4)",
                  whose, bound, s.control.traction_use, s.robot.max_wheel_torque_N_m);
  } else {
    std::snprintf(buf, sizeof buf, " at control.max_tension_N (%.3g N)", bound);
  }
  return buf;
}

// The tethers at their bounds, those with the same limit together:
// "tether1, tether2 at <limit>; tether3 at <another>".
std::string Limit(const Scenario& s, const Start& st, const std::vector<int>& at_max) {
  std::vector<std::pair<std::string, std::string>> groups;   // limit, names
  for (int k : at_max) {
    const TetherSpec& t = s.tethers[static_cast<std::size_t>(st.tethers[static_cast<std::size_t>(k)])];
    const std::string why = LimitOf(s, t.end, st.max_N(k));
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == why; });
    if (g == groups.end()) {
      groups.emplace_back(why, t.name);
    } else {
      g->second += ", " + t.name;
    }
  }
  std::string out;
  for (const auto& [why, names] : groups) out += (out.empty() ? "" : "; ") + names + why;
  return out;
}

MotionMargin Margin(const Scenario& s, const Start& st, Motion kind, const std::string& name, const Eigen::Vector3d& O,
                    const std::vector<SpatialContact>& ground, const Wrench& direction, const char* unit) {
  MotionMargin m;
  m.kind = kind;
  m.motion = name;
  m.unit = unit;
  if (st.tethers.empty()) {
    m.margin = -std::numeric_limits<double>::infinity();
    m.limit = "no controlled tether";
    return m;
  }
  const WrenchMargin w = MaxWrenchAlong(Holding(s, st, O, ground), direction);
  m.margin = w.s;
  m.feasible = w.solved && w.s > 0;
  m.limit = w.solved ? Limit(s, st, w.at_max) : "no tensions within the bounds balance the other axes";
  return m;
}

std::vector<SpatialContact> Sliding(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& O,
                                    const Eigen::Vector2d& slide, double yaw, double mu) {
  SupportSet set;
  set.p_W = pts;
  MotionIntent motion;
  motion.slide_xy = slide;
  motion.yaw_slide_rad = yaw;
  motion.turn_centre_xy = O.head<2>();
  GroundContactParams gp;
  gp.mu_slide = mu;
  gp.lift_m = std::numeric_limits<double>::infinity();
  return GroundContacts(set, O, motion, gp);
}

std::vector<SpatialContact> Sticking(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& O, double mu,
                                     int facets) {
  std::vector<SpatialContact> out;
  for (const Eigen::Vector3d& p : pts) {
    SpatialContact c;
    c.model = mu > 0 ? SpatialContactModel::kFrictionCone : SpatialContactModel::kFrictionless;
    c.p_OC = p - O;
    c.mu = mu;
    c.facets = facets;
    out.push_back(c);
  }
  return out;
}

Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : pts) c += p;
  return pts.empty() ? c : Eigen::Vector3d(c / static_cast<double>(pts.size()));
}

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Whether the support points lie on one line (or are one point): a tilted body.
bool SupportIsLine(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() < 3) return true;
  std::size_t far = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if ((pts[i] - pts[0]).squaredNorm() > (pts[far] - pts[0]).squaredNorm()) far = i;
  if (far == 0) return true;
  for (const Eigen::Vector3d& p : pts)
    if (DistanceToSegment(p, pts[0], pts[far]) > 1e-6) return false;
  return true;
}

// An edge the body can tip over: its ends on the ground, the support points on
// it, and the horizontal direction it tips toward.
struct TipEdge {
  std::string name;   // the outward direction in the body frame: "-x", "+y", or "facing 30 deg"
  Eigen::Vector3d a_W, b_W, mid_W, out_W;
  std::vector<Eigen::Vector3d> on_W;
};

std::string EdgeName(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& out_W) {
  // The body axis whose direction seen from above is out_W (a tilted body's too).
  const char* names[4] = {"+x", "-x", "+y", "-y"};
  const Eigen::Vector3d axes[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d d = R_WB * axes[k];
    d.z() = 0.0;
    if (d.norm() > 1e-9 && d.normalized().dot(out_W) > 1.0 - 1e-9) return names[k];
  }
  const Eigen::Vector3d o = R_WB.transpose() * out_W;
  char buf[48];
  std::snprintf(buf, sizeof buf, "facing %+.0f deg", std::atan2(o.y(), o.x()) * 180.0 / M_PI);
  return buf;
}

// The edges an upright body can tip over (toward its body axes), or the one
// line a tilted body rests on, which it tips over toward the pivot side.
std::vector<TipEdge> TipEdges(const Scenario& s, const Start& st) {
  std::vector<TipEdge> out;
  const std::vector<Eigen::Vector3d>& S = st.support_W;
  if (S.empty()) return out;
  const Eigen::Matrix3d R = st.X_WB.linear();
  auto on = [&](TipEdge& e) {
    for (const Eigen::Vector3d& p : S)
      if (DistanceToSegment(p, e.a_W, e.b_W) < 1e-6) e.on_W.push_back(p);
  };
  if (SupportIsLine(S)) {
    TipEdge e;
    std::size_t lo = 0, hi = 0;
    Eigen::Vector3d axis = R * (s.control.tilt_axis == TiltAxis::kX ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX());
    for (std::size_t i = 1; i < S.size(); ++i)
      if ((S[i] - S[0]).norm() > (S[hi] - S[0]).norm()) hi = i;
    if ((S[hi] - S[lo]).norm() > 1e-6) axis = (S[hi] - S[lo]).normalized();
    e.a_W = S[lo];
    e.b_W = S[hi];
    const int along = PivotOnAYEdge(s) ? 1 : 0;
    Eigen::Vector3d side = PivotSide(s) * R.col(along);
    side.z() = 0.0;
    side -= side.dot(axis) * axis;
    side.z() = 0.0;
    if (side.norm() < 1e-9) return out;
    e.out_W = side.normalized();
    e.mid_W = 0.5 * (e.a_W + e.b_W);
    e.name = EdgeName(R, e.out_W);
    on(e);
    out.push_back(e);
    return out;
  }
  // Upright: over the support's outermost points toward the body's -x, +x, -y
  // and +y (a box's bottom edges, a standing cylinder's rim points).
  const char* names[4] = {"-x", "+x", "-y", "+y"};
  const Eigen::Vector3d dirs_B[4] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}};
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d d = R * dirs_B[k];
    d.z() = 0.0;
    if (d.norm() < 1e-9) continue;
    d.normalize();
    double far = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : S) far = std::max(far, d.dot(p));
    TipEdge e;
    e.name = names[k];
    e.out_W = d;
    for (const Eigen::Vector3d& p : S)
      if (d.dot(p) >= far - 1e-6) e.on_W.push_back(p);
    // The edge's ends: the two of its points farthest apart.
    auto farthest = [&](const Eigen::Vector3d& from) {
      Eigen::Vector3d best = from;
      for (const Eigen::Vector3d& p : e.on_W)
        if ((p - from).squaredNorm() > (best - from).squaredNorm()) best = p;
      return best;
    };
    e.b_W = farthest(e.on_W.front());
    e.a_W = farthest(e.b_W);
    e.mid_W = 0.5 * (e.a_W + e.b_W);
    out.push_back(e);
  }
  return out;
}

}  // namespace

TaskFeasibility AnalyzeTask(const Scenario& s, bool needed_only) {
  TaskFeasibility out;
  const Start st = StartOf(s, InitialBlockPose(s));
  const double mu = s.block.ground_mu;
  const Eigen::Vector3d O = Centroid(st.support_W);
  // What the target asks: any waypoint's translation, turn and tilt.
  const ControlConfig& c = s.control;
  std::vector<PoseTarget> path = c.path;
  if (path.empty()) path.push_back({c.target_dx_m, c.target_dy_m, c.target_yaw_rad, c.target_angle_rad, 0.0});
  bool need[6] = {false, false, false, false, false, false};   // +x -x +y -y +z -z
  bool tip_further = false, tip_back = false;
  PoseTarget last;
  last.tilt_rad = c.tilt_axis == TiltAxis::kX ? s.block.angle_rad : s.block.angle_y_rad;
  const Eigen::Vector3d tilt_B = TiltAxis_B(c.tilt_axis);
  const double roll_r = RollingRadius(s.block, tilt_B);
  // Whether the whole team turns with the object (every controlled tether a
  // repositioning robot's): then a leg's geometry is the start's, turned.
  bool team_turns = c.reposition.enabled && !st.tethers.empty();
  for (int i : st.tethers) team_turns = team_turns && EndRepositions(s, s.tethers[static_cast<std::size_t>(i)].end);
  for (const PoseTarget& w : path) {
    // Each leg's own motion: along an axis it needs that slide. A body that
    // rolls as it tilts (a lying cylinder) moves without sliding: that part of
    // the leg's translation is not a slide.
    double dx = w.dx_m - last.dx_m, dy = w.dy_m - last.dy_m;
    const double dyaw = w.yaw_rad - last.yaw_rad;
    if (roll_r > 0) {
      const Eigen::Matrix3d R0 = TiltedOrientation(s.block.yaw_rad + last.yaw_rad, c.tilt_axis, last.tilt_rad);
      const Eigen::Matrix3d R1 = TiltedOrientation(s.block.yaw_rad + w.yaw_rad, c.tilt_axis, w.tilt_rad);
      const Eigen::Vector3d ahead = (R0 * tilt_B).cross(Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d rolled = roll_r * (w.tilt_rad - last.tilt_rad) * ahead + (R1 - R0) * ReferencePoint_B(s);
      dx -= rolled.x();
      dy -= rolled.y();
      if (std::abs(dx) < 1e-9) dx = 0.0;
      if (std::abs(dy) < 1e-9) dy = 0.0;
    }
    if (team_turns) {
      // The robots keep their bearings in the object's yaw frame, so the leg
      // is judged in the start's geometry turned by the yaw it begins at.
      const Eigen::Vector2d d = Eigen::Rotation2Dd(-last.yaw_rad) * Eigen::Vector2d(dx, dy);
      dx = std::abs(d.x()) < 1e-9 ? 0.0 : d.x();
      dy = std::abs(d.y()) < 1e-9 ? 0.0 : d.y();
    }
    last = w;
    const bool axis_x = std::abs(dy) < 1e-9, axis_y = std::abs(dx) < 1e-9;
    if (axis_x && dx > c.x_tolerance_m) need[0] = true;
    if (axis_x && dx < -c.x_tolerance_m) need[1] = true;
    if (axis_y && dy > c.x_tolerance_m) need[2] = true;
    if (axis_y && dy < -c.x_tolerance_m) need[3] = true;
    if (dyaw > c.angle_tolerance_rad) need[4] = true;
    if (dyaw < -c.angle_tolerance_rad) need[5] = true;
    const double dtilt = std::abs(w.tilt_rad) - std::abs(c.tilt_axis == TiltAxis::kX ? s.block.angle_rad : s.block.angle_y_rad);
    if (dtilt > c.angle_tolerance_rad) tip_further = true;
    if (dtilt < -c.angle_tolerance_rad) tip_back = true;
  }
  const Motion slide_kinds[4] = {Motion::kSlidePlusX, Motion::kSlideMinusX, Motion::kSlidePlusY, Motion::kSlideMinusY};
  const Eigen::Vector2d slide_dirs[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  auto slide = [&](Motion kind, const std::string& name, const Eigen::Vector2d& dir, bool needed) {
    if (needed_only && !needed) return;
    Wrench d = Wrench::Zero();
    d.head<2>() = dir;
    MotionMargin m = Margin(s, st, kind, name, O, Sliding(st.support_W, O, dir, 0.0, mu), d, "N");
    m.needed = needed;
    out.motions.push_back(m);
  };
  // The axes, and each waypoint's own direction when it is not along one.
  for (int k = 0; k < 4; ++k) slide(slide_kinds[k], MotionName(slide_kinds[k]), slide_dirs[k], need[k]);
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  double from_yaw = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Eigen::Vector2d to(path[k].dx_m, path[k].dy_m);
    const Eigen::Vector2d step = team_turns ? Eigen::Vector2d(Eigen::Rotation2Dd(-from_yaw) * (to - from)) : Eigen::Vector2d(to - from);
    from = to;
    from_yaw = path[k].yaw_rad;
    if (step.norm() <= c.x_tolerance_m || std::abs(step.x()) < 1e-9 || std::abs(step.y()) < 1e-9) continue;
    char name[96];
    std::snprintf(name, sizeof name, "%s %zu (%+.2f, %+.2f)", MotionName(Motion::kSlideTowardWaypoint), k,
                  step.normalized().x(), step.normalized().y());
    slide(Motion::kSlideTowardWaypoint, name, step.normalized(), true);
  }
  for (int k = 0; k < 2; ++k) {
    if (needed_only && !need[4 + k]) continue;
    const double sign = k == 0 ? 1.0 : -1.0;
    Wrench d = Wrench::Zero();
    d(5) = sign;
    const Motion turn = k == 0 ? Motion::kTurnPlusZ : Motion::kTurnMinusZ;
    MotionMargin m = Margin(s, st, turn, MotionName(turn), O,
                            Sliding(st.support_W, O, Eigen::Vector2d::Zero(), sign, mu), d, "N m");
    m.needed = need[4 + k];
    out.motions.push_back(m);
  }
  // Tipping over each edge of the support on the ground.
  const Eigen::Vector3d pivot_B = PivotPoint_B(s);
  const bool tilted = SupportIsLine(st.support_W);
  for (const TipEdge& e : TipEdges(s, st)) {
    const Eigen::Vector3d over = Eigen::Vector3d::UnitZ().cross(e.out_W).normalized();
    const bool is_pivot = DistanceToSegment(st.X_WB * pivot_B, e.a_W, e.b_W) < 1e-6;
    for (int sense : {1, -1}) {
      if (sense < 0 && !tilted) continue;   // upright: tipping back is no motion
      const bool needed = is_pivot && (sense > 0 ? tip_further : tip_back);
      if (needed_only && !needed) continue;
      Wrench d = Wrench::Zero();
      d.tail<3>() = sense * over;
      const Motion tip = sense > 0 ? Motion::kTipOver : Motion::kTipBack;
      MotionMargin m = Margin(s, st, tip, std::string(MotionName(tip)) + " " + e.name + " edge", e.mid_W,
                              Sticking(e.on_W, e.mid_W, mu, c.friction_facets), d, "N m");
      m.needed = needed;
      out.motions.push_back(m);
    }
  }
  // Holding still at the final target, the robots where they start.
  {
    const Eigen::Isometry3d X0 = InitialBlockPose(s);
    const Eigen::Vector3d ref0 = X0 * ReferencePoint_B(s);
    const TargetPose t = ControlTargets(c, s.block.yaw_rad, ref0.head<2>()).back();
    // The block placed at a target pose, and the robots where they are then:
    // where they start or, repositioning, their start turned and moved with
    // the object's yaw and reference point.
    const auto placed = [&](const TargetPose& pose, Eigen::Isometry3d* X) {
      *X = TargetPlacement(pose, ReferencePoint_B(s), ObjectVertices_B(s.block));
      Start at = StartOf(s, *X);
      if (c.reposition.enabled) {
        const double turn =
            TwistAboutZ(Eigen::Quaterniond(X->linear())) - TwistAboutZ(Eigen::Quaterniond(X0.linear()));
        const Eigen::Vector3d ref1 = *X * ReferencePoint_B(s);
        for (std::size_t k = 0; k < at.tethers.size(); ++k) {
          if (!EndRepositions(s, s.tethers[static_cast<std::size_t>(at.tethers[k])].end)) continue;
          Eigen::Vector3d p = at.far_W[k];
          p.head<2>() = Eigen::Rotation2Dd(turn) * (p - ref0).head<2>() + ref1.head<2>();
          at.far_W[k] = p;
        }
      }
      return at;
    };
    Eigen::Isometry3d X;
    const Start at = placed(t, &X);
    MotionMargin m;
    m.kind = Motion::kHoldAtTarget;
    m.motion = MotionName(Motion::kHoldAtTarget);
    m.unit = "N";
    m.needed = true;
    if (!at.tethers.empty()) {
      AllocationProblem p = Holding(s, at, Centroid(at.support_W), Sticking(at.support_W, Centroid(at.support_W), c.pivot_friction_use * mu, c.friction_facets));
      const WrenchAllocation a = AllocateWrench(p);
      m.feasible = a.status == AllocationStatus::kOk;
      m.margin = m.feasible ? (at.max_N - a.tension_N).minCoeff() : -a.force_residual_N;
      m.limit = m.feasible ? "" : "the tethers cannot hold the block still there (unmet force " +
                                      std::to_string(a.force_residual_N) + " N, moment " +
                                      std::to_string(a.moment_residual_N_m) + " N m)";
    } else {
      m.limit = "no controlled tether";
    }
    out.motions.push_back(m);
    // Past the balance angle (its centre of mass beyond the pivot edge, so
    // that gravity tips it on) a block the tethers hold must also be one they
    // can bring back: a positive margin for tipping back, the robots as for
    // the hold. Checked at the target and at the far edge of its angle
    // tolerance, as far as the controller lets the tilt go (a tilt before
    // the balance angle whose tolerance reaches past it is one the tethers
    // must be able to bring back). A body that rolls has no balance angle.
    const auto bring_back = [&](Motion kind, const Eigen::Isometry3d& Xb, const Start& atb) {
      if (roll_r > 0 || atb.tethers.empty()) return;
      const std::vector<TipEdge> edges = TipEdges(s, atb);
      const Eigen::Vector3d c_W = Xb.translation();
      if (!SupportIsLine(atb.support_W) || edges.empty() || (c_W - edges.front().mid_W).dot(edges.front().out_W) <= 1e-9)
        return;
      const TipEdge& e = edges.front();
      Wrench d = Wrench::Zero();
      d.tail<3>() = -Eigen::Vector3d::UnitZ().cross(e.out_W).normalized();
      MotionMargin back = Margin(s, atb, kind, MotionName(kind), e.mid_W, Sticking(e.on_W, e.mid_W, mu, c.friction_facets), d, "N m");
      back.needed = true;
      out.motions.push_back(back);
    };
    bring_back(Motion::kBringBack, X, at);
    if (t.tilt_rad != 0.0 && c.angle_tolerance_rad > 0 && c.tip_guard_rad > 0 && roll_r <= 0) {
      // A tolerance band that reaches past the balance angle: from
      // control.tip_guard_rad beyond its far edge the tethers must bring
      // the block back (an approach overshoots the band).
      const auto at_tilt = [&](double tilt_rad) {
        TargetPose pose = t;
        pose.tilt_rad = tilt_rad;
        pose.R_WB = TiltedOrientation(t.yaw_rad, c.tilt_axis, tilt_rad);
        return pose;
      };
      const double edge_rad = t.tilt_rad + std::copysign(c.angle_tolerance_rad, t.tilt_rad);
      Eigen::Isometry3d X_edge;
      const Start at_edge = placed(at_tilt(edge_rad), &X_edge);
      const std::vector<TipEdge> edges = TipEdges(s, at_edge);
      if (SupportIsLine(at_edge.support_W) && !edges.empty() &&
          (X_edge.translation() - edges.front().mid_W).dot(edges.front().out_W) > 1e-9) {
        Eigen::Isometry3d X_far;
        const Start at_far = placed(at_tilt(edge_rad + std::copysign(c.tip_guard_rad, t.tilt_rad)), &X_far);
        bring_back(Motion::kBringBackFromBand, X_far, at_far);
      }
    }
  }
  for (const MotionMargin& m : out.motions) {
    if (!m.needed || m.feasible) continue;
    out.feasible = false;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: the largest %s beyond breakaway is %.3g %s%s%s", m.motion.c_str(),
                  m.unit == "N" ? "force" : "moment", m.margin, m.unit.c_str(), m.limit.empty() ? "" : "; ",
                  m.limit.c_str());
    out.reason = m.kind == Motion::kHoldAtTarget ? m.motion + ": " + m.limit : buf;
    break;
  }
  return out;
}

}  // namespace tethersim
