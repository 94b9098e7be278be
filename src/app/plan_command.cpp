#include "tethersim/app/plan_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "tethersim/app/analyze_command.h"
#include "tethersim/app/atomic_file.h"
#include "tethersim/app/output_path.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/resolved_scenario.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

std::string Score(const PlanScore& s) {
  char buf[256];
  if (s.unbalanced > 0) {
    std::snprintf(buf, sizeof buf, "%d needed motion%s cannot be balanced at all (or a tether would wrap the object)",
                  s.unbalanced, s.unbalanced == 1 ? "" : "s");
  } else {
    std::snprintf(buf, sizeof buf, "weakest needed motion %s, margin %+.3f N%s", s.weakest.c_str(), s.margin_N,
                  s.feasible() ? "" : " (infeasible)");
  }
  return buf;
}

std::string Choices(const AttachmentPlan& p) {
  std::string out = "| tether | attachment in the block frame [m] | robot | robot at [m] | heading [rad] | length [m] |\n"
                    "|---|---|---|---|---|---|\n";
  for (const TetherSpec& t : p.scenario.tethers) {
    if (t.end.type != TetherEndType::kRobot) continue;
    const RobotSpec& r = p.scenario.robots[static_cast<std::size_t>(t.end.robot_index)];
    char buf[320];
    std::snprintf(buf, sizeof buf, "| %s | (%+.4f, %+.4f, %+.4f) | %s | (%+.4f, %+.4f) | %+.4f | %.4f |\n", t.name.c_str(),
                  t.block_point_m.x(), t.block_point_m.y(), t.block_point_m.z(), r.name.c_str(), r.x_m, r.y_m,
                  r.heading_rad, t.length_m);
    out += buf;
  }
  return out;
}

// The planned scenario as a file: a header on what it is, then every key.
std::string PlannedYaml(const PlanReport& r, const Scenario& in) {
  const Scenario& s = r.best.scenario;
  std::ostringstream header;
  header << "# Planned by `tethersim plan-attachments` from " << in.source << ":\n"
         << "# the robots' tethers and starting places chosen for the task (" << Score(r.best.score) << ";\n"
         << "# evenly spaced: " << Score(r.evenly_spaced.score) << "). Every key is written; run it with `tethersim run`.\n";
  const std::string yaml = ResolvedScenarioYaml(s);
  std::size_t body = 0;
  while (body < yaml.size() && yaml[body] == '#') body = yaml.find('\n', body) + 1;
  return header.str() + yaml.substr(body);
}

}  // namespace

int PlanCommand(const PlanOptions& o) {
  Scenario s;
  try {
    s = LoadScenario(o.scenario_path, o.overrides);
    CheckOutputFile(o.out_path, "--out " + o.out_path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "tethersim: %s\n", e.what());
    return 2;
  }
  PlanReport r;
  try {
    r = PlanAttachments(s);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "tethersim: %s: %s\n", s.source.c_str(), e.what());
    return 2;
  }
  std::printf("%s: %d surface points, %d admissible (attachment, direction, distance) candidates, %d sets scored; "
              "moments compared as forces at %.3f m\n\n",
              s.name.c_str(), r.surface_points, r.candidates, r.evaluations, r.moment_arm_m);
  std::printf("evenly spaced: %s\n\n%s\n", Score(r.evenly_spaced.score).c_str(), Choices(r.evenly_spaced).c_str());
  if (!r.found) {
    std::printf("no admissible set: %d candidates pass plan.min_height_m, plan.tether_clearance_m, "
                "plan.tether_departure_rad and plan.clearance_m, and no %d of them keep plan.clearance_m apart; nothing "
                "written\n",
                r.candidates, static_cast<int>(r.evenly_spaced.choices.size()));
    return 4;
  }
  std::printf("planned: %s\n\n%s\n%s\n", Score(r.best.score).c_str(), Choices(r.best).c_str(),
              FeasibilityTable(r.best.feasibility).c_str());
  if (!r.best.score.feasible() || !r.best.feasibility.feasible) {
    std::printf("no feasible set found: %s; nothing written\n",
                r.best.feasibility.feasible ? Score(r.best.score).c_str() : r.best.feasibility.reason.c_str());
    return 4;
  }
  // A mesh is named relative to the planned file, as a user would write it.
  if (r.best.scenario.block.shape == ObjectShape::kMesh) {
    const auto folder = std::filesystem::absolute(o.out_path).parent_path();
    r.best.scenario.block.mesh_file = std::filesystem::path(r.best.scenario.block.mesh_file).lexically_relative(folder).string();
  }
  const std::string yaml = PlannedYaml(r, s);
  try {
    LoadScenarioText(yaml, o.out_path);   // what is written loads
  } catch (const InputError& e) {
    std::fprintf(stderr, "tethersim: internal error: the planned scenario does not load: %s\n", e.what());
    return 1;
  }
  WriteFileAtomic(o.out_path, yaml);
  std::printf("wrote %s\n", o.out_path.c_str());
  return 0;
}

}  // namespace tethersim
