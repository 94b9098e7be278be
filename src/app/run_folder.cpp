#include "tethersim/app/run_folder.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "tethersim/app/atomic_file.h"
#include "tethersim/app/build_info.h"
#include "tethersim/app/scene_json.h"
#include "tethersim/app/timeseries_writer.h"
#include "tethersim/math/convex_hull_xy.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/resolved_scenario.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json Num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// The outline in x-y of what the final target puts on the ground (its lowest
// vertices: a box's four corners, a tilted box's edge), for plots.
Json TargetFootprint(const Scenario& s) {
  const std::vector<Eigen::Vector3d> base = BaseVertices_W(s.block, TargetBlockPose(s));
  Json out = Json::array();
  for (std::size_t i : ConvexHullXY(base)) out.push_back({base[i].x(), base[i].y()});
  return out;
}

Json FeasibilityJson(const TaskFeasibility& f) {
  Json motions = Json::array();
  for (const MotionMargin& m : f.motions)
    motions.push_back({{"motion", m.motion}, {"needed", m.needed}, {"feasible", m.feasible},
                       {"margin", Num(m.margin)}, {"unit", m.unit}, {"limit", m.limit}});
  return {{"feasible", f.feasible}, {"reason", f.reason}, {"motions", motions}};
}

Json SummaryJson(const Scenario& s, const std::vector<std::string>& overrides, const RunResult& r, double wall_s,
                 const TaskFeasibility& feasibility) {
  Json j;
  j["scenario"] = s.name;
  j["source"] = s.source;
  j["overrides"] = overrides;
  j["complete"] = !r.fault.has_value();
  if (r.fault) {
    j["failure"] = {{"message", r.fault->ToString()}, {"t_s", r.fault->t_s}, {"body", r.fault->body},
                    {"quantity", r.fault->quantity}, {"value", Num(r.fault->value)}};
  }
  j["steps"] = r.steps;
  j["time_step_s"] = s.solver.time_step_s;
  j["simulated_s"] = r.sim_s;
  j["wall_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0 ? r.sim_s / wall_s : 0.0;
  j["block"] = {{"shape", ToString(s.block.shape)},
                {"size_m", {s.block.size_m.x(), s.block.size_m.y(), s.block.size_m.z()}},
                {"mass_kg", s.block.mass_kg}};
  if (s.block.shape == ObjectShape::kMesh) {
    const Eigen::Vector3d& c = s.block.mesh_centroid_m;
    j["block"]["mesh_file"] = s.block.mesh_file;
    j["block"]["mesh_centroid_m"] = {c.x(), c.y(), c.z()};   // the body frame's origin in the file's scaled coordinates
  }
  const BuildInfo& build = GetBuildInfo();
  j["build"] = {{"tethersim", build.version}, {"commit", build.commit}, {"bullet", build.bullet_version},
                {"bullet_precision", build.bullet_precision}, {"glpk", build.glpk_version}, {"clp", build.clp_version},
                {"compiler", build.compiler}};
  j["tether_construction"] = ToString(s.tether.construction);
  j["block_body"] = ToString(s.block.body);
  j["solver"] = ToString(s.solver.type);
  const BlockState& b = r.final_block;
  const Eigen::Vector3d pivot = b.p_WB_m + b.R_WB * PivotPoint_B(s);
  j["final_block"] = {{"x_m", Num(b.p_WB_m.x())},
                      {"y_m", Num(b.p_WB_m.y())},
                      {"z_m", Num(b.p_WB_m.z())},
                      {"angle_rad", Num(b.angle_rad)},
                      {"roll_rad", Num(b.roll_rad)},
                      {"pitch_rad", Num(b.pitch_rad)},
                      {"yaw_rad", Num(b.yaw_rad)},
                      {"quaternion_wxyz", {Num(b.R_WB.w()), Num(b.R_WB.x()), Num(b.R_WB.y()), Num(b.R_WB.z())}},
                      {"pivot_x_m", Num(pivot.x())},
                      {"pivot_y_m", Num(pivot.y())}};
  Json tethers = Json::array();
  for (const TetherMetrics& t : r.metrics.tethers) {
    Json tj = {{"name", t.name},
               {"mean_tension_N", Num(t.tension_N.mean())},
               {"max_tension_N", Num(t.tension_N.max())},
               {"std_tension_N", Num(t.tension_N.std())},
               {"final_tension_N", Num(t.final_tension_N)},
               {"mean_block_end_N", Num(t.block_end_N.mean())},
               {"mean_far_end_N", Num(t.far_end_N.mean())},
               {"max_stretch", Num(t.stretch.max())}};
    if (r.metrics.control.enabled) {
      tj["tracking_rms_error_N"] = Num(t.tracking_error_N.rms());
      tj["tracking_max_error_N"] = Num(std::max(std::abs(t.tracking_error_N.min()), std::abs(t.tracking_error_N.max())));
    }
    tethers.push_back(tj);
  }
  j["tethers"] = tethers;
  if (r.metrics.solver_iterations.count() > 0)
    j["solver_iterations"] = {{"mean", Num(r.metrics.solver_iterations.mean())},
                              {"max", Num(r.metrics.solver_iterations.max())}};
  const ControlMetrics& c = r.metrics.control;
  if (c.enabled) {
    Json waypoints = Json::array();
    for (std::size_t k = 0; k < c.waypoint_reached_s.size(); ++k)
      waypoints.push_back({{"index", k},
                           {"reached_s", c.waypoint_reached_s[k] >= 0 ? Json(c.waypoint_reached_s[k]) : Json(nullptr)}});
    j["control"] = {
        {"converged", c.converged},
        {"settle_time_s", c.settle_time_s >= 0 ? Json(c.settle_time_s) : Json(nullptr)},
        {"final_angle_error_rad", Num(c.final_angle_error_rad)},
        {"final_x_error_m", Num(c.final_x_error_m)},
        {"final_rotation_error_rad", {Num(c.final_rotation_error_rad[0]), Num(c.final_rotation_error_rad[1]),
                                      Num(c.final_rotation_error_rad[2])}},
        {"final_position_error_m", {Num(c.final_position_error_m[0]), Num(c.final_position_error_m[1])}},
        {"final_yaw_error_rad", Num(c.final_yaw_error_rad)},
        {"angle_overshoot_rad", Num(c.angle_overshoot_rad)},
        {"x_overshoot_m", Num(c.x_overshoot_m)},
        {"allocation", {{"ok_steps", c.ok_steps},
                        {"infeasible_steps", c.infeasible_steps},
                        {"within_reach_steps", c.within_reach_steps},
                        {"failed_steps", c.failed_steps},
                        {"support_held_steps", c.support_held_steps},
                        {"max_residual_N", Num(c.max_residual_N)},
                        {"max_residual_N_m", Num(c.max_residual_N_m)}}},
        {"infeasible_steps", c.infeasible_steps},
        {"waypoints", waypoints},
        {"stall", {{"first_s", c.stall_s >= 0 ? Json(c.stall_s) : Json(nullptr)},
                   {"reason", c.stall_reason},
                   {"stalled_steps", c.stalled_steps}}},
        {"max_wheel_torque_N_m", Num(c.max_wheel_torque_N_m)},
        {"target_angle_rad", s.control.target_angle_rad},
        {"target_dx_m", s.control.target_dx_m},
        {"target_dy_m", s.control.target_dy_m},
        {"target_yaw_rad", s.control.target_yaw_rad},
        {"target_block_footprint_m", TargetFootprint(s)},
        {"feasibility", FeasibilityJson(feasibility)}};
  }
  return j;
}

}  // namespace

TaskFeasibility CheckTask(const Scenario& s) {
  // A task its tethers cannot do is refused before anything runs.
  TaskFeasibility feasibility;
  if (s.control.enabled) {
    feasibility = AnalyzeTask(s);
    if (s.control.refuse_infeasible && !feasibility.feasible)
      throw InputError(Origin{s.source, 0, 0}, "control",
                       "the task is infeasible from its start: " + feasibility.reason +
                           " (tethersim analyze tells more; control.refuse_infeasible: false runs it anyway)");
  }
  return feasibility;
}

void PrepareRunFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(Origin{"--out " + dir, 0, 0}, "", "cannot create the folder: " + (ec ? ec.message() : "exists and is not a folder"));
}

RunResult RunToFolder(Simulation& sim, const TaskFeasibility& feasibility, const RunFolderOptions& opt) {
  const Scenario& s = sim.scenario();
  const std::string& dir = opt.dir;
  auto in_dir = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  const std::string ext = s.output.compress ? ".csv.gz" : ".csv";
  const std::string summary = in_dir("summary.json");
  std::error_code ec;
  // The mesh goes with the run, copied before the run starts: resolved_scenario.yaml
  // names the copy in the folder, so that the folder re-runs the same bytes
  // wherever it is moved.
  std::unique_ptr<AtomicFile> mesh_file;
  std::string mesh_copy;
  if (s.block.shape == ObjectShape::kMesh) {
    mesh_copy = "block_mesh" + fs::path(s.block.mesh_file).extension().string();
    const std::string bytes = ReadInputFile(s.block.mesh_file, "a mesh file", kMaxMeshFileBytes);
    mesh_file = std::make_unique<AtomicFile>(in_dir(mesh_copy));
    mesh_file->Write(bytes);
  }

  std::unique_ptr<TimeseriesWriter> out;
  if (s.output.timeseries) out = std::make_unique<TimeseriesWriter>(in_dir("timeseries" + ext), sim.columns(), s.output.compress);
  std::unique_ptr<TimeseriesWriter> links;
  if (s.output.tether_links)
    links = std::make_unique<TimeseriesWriter>(in_dir("tether_links" + ext), sim.link_columns(), s.output.compress);
  const bool show = opt.progress && ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_shown = t0;
  auto progress = [&](double sim_s, long) {
    if (!show) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_shown < std::chrono::milliseconds(200)) return;
    last_shown = now;
    const double wall = std::chrono::duration<double>(now - t0).count();
    const double frac = sim_s / s.duration_s;
    const int bar = static_cast<int>(30 * frac);
    std::fprintf(stderr, "\r%s [%-30s] %5.1f%%  t = %.1f / %.1f s  %.1fx real time ", s.name.c_str(),
                 std::string(static_cast<std::size_t>(bar), '#').c_str(), 100 * frac, sim_s, s.duration_s,
                 wall > 0 ? sim_s / wall : 0.0);
  };
  RunResult r = sim.Run(out ? Simulation::RowSink([&](const std::vector<double>& row) { out->Row(row); })
                            : Simulation::RowSink(),
                        links ? Simulation::RowSink([&](const std::vector<double>& row) { links->Row(row); })
                              : Simulation::RowSink(),
                        progress, opt.end_step, opt.after_control);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.wall_s = wall;
  if (show) std::fprintf(stderr, "\n");
  // What an earlier run into this folder left is removed (the tables this run
  // replaces, the links of a run with links, the old run's page), so that the
  // folder holds this run alone.
  for (const char* stale : {"timeseries", "timeseries.partial", "tether_links", "tether_links.partial"})
    for (const char* e : {".csv", ".csv.gz"}) fs::remove(fs::path(dir) / (std::string(stale) + e), ec);
  fs::remove(fs::path(dir) / "replay.html", ec);
  // An earlier run's mesh copy of another format, and the temporary files of
  // a run that was killed (".<name>.tmp-<pid>", never this process's).
  std::vector<fs::path> leftovers;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if ((name.starts_with("block_mesh.") && name != mesh_copy) || IsOthersTemporaryName(name)) leftovers.push_back(e.path());
  }
  for (const fs::path& p : leftovers) fs::remove(p, ec);
  // The tables, the scene and the summary appear together or not at all;
  // summary.json names them.
  const std::string table_ext = (r.fault ? ".partial" : "") + ext;
  std::vector<std::pair<AtomicFile*, std::string>> files;
  if (out) files.push_back({&out->file(), "timeseries" + table_ext});
  if (links) files.push_back({&links->file(), "tether_links" + table_ext});
  AtomicFile scene_file(in_dir("scene.json"));
  scene_file.Write(SceneJson(s));
  files.push_back({&scene_file, "scene.json"});
  Scenario ran = s;   // a run stopped at end_step lasted that long
  if (opt.end_step >= 0) ran.duration_s = static_cast<double>(opt.end_step) * s.solver.time_step_s;
  if (mesh_file) {
    files.push_back({mesh_file.get(), mesh_copy});
    ran.block.mesh_file = mesh_copy;
  }
  const std::string outside = opt.driven_from_outside ? opt.driven_from_outside() : "";
  AtomicFile resolved_file(in_dir("resolved_scenario.yaml"));
  resolved_file.Write(ResolvedScenarioYaml(ran, outside));
  files.push_back({&resolved_file, "resolved_scenario.yaml"});
  AtomicFile summary_file(summary);
  files.push_back({&summary_file, "summary.json"});
  Json summary_json = SummaryJson(s, opt.overrides, r, wall, feasibility);
  summary_json["driven_from_outside"] = outside;
  summary_json["files"] = Json::array();
  for (std::pair<AtomicFile*, std::string>& f : files) {
    summary_json["files"].push_back(f.second);
    f.second = in_dir(f.second);
  }
  summary_file.Write(summary_json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  CommitTogether(files);
  return r;
}

}  // namespace tethersim
