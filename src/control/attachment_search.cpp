// The attachment planner's search (PlanAttachments,
// control/attachment_planner.h): the admissible candidates, the starting sets
// (the evenly spaced one snapped to the grid, then random ones from the
// scenario's seed), and the local search that improves each, one robot and
// then one neighbouring pair at a time. Body frame B, world frame W at the
// start; metres, radians, newtons.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "control/attachment_candidates.h"
#include "control/plan_score.h"
#include "control/planned_scenario.h"
#include "control/planner_geometry.h"
#include "control/waystations.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/control/task_feasibility.h"

namespace tethersim {
namespace {

using planning::AdmissibleIn;
using planning::ApartFrom;
using planning::Distances;
using planning::Geometry;
using planning::GeometryOf;
using planning::kTwoPi;
using planning::Neighbours;
using planning::Waystation;
using planning::Waystations;
using planning::WithAttachmentsIn;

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
    return planning::ScoreOfSet(s_, g_, stations_, report_->moment_arm_m, base, choices, bar);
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
