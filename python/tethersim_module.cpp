// The Python module `tethersim`: scenarios loaded and validated as the CLI
// loads them, and simulations stepped, read (numpy arrays, world frame, SI
// units) and commanded from Python. Each Simulation owns its own world: no
// state is shared between them. The bindings add no physics of their own:
// Simulation.run writes the folder through the CLI's writer (app/run_folder.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tethersim/app/build_info.h"
#include "tethersim/app/output_path.h"
#include "tethersim/app/run_folder.h"
#include "tethersim/app/simulation.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/control/object_estimate.h"
#include "tethersim/control/task_feasibility.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/key_path.h"
#include "tethersim/scenario/scenario_fields.h"
#include "tethersim/scenario/scenario_loader.h"
#include "tethersim/scenario/schema.h"

namespace py = pybind11;

namespace tethersim {
namespace {

// A physics limit broken (NaN, speed, distance, stretch): the CLI's diagnostic
// without its "tethersim: " prefix.
class FaultError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A loaded scenario and the overrides that made it (summary.json records them).
struct PyScenario {
  Scenario scenario;
  std::vector<std::string> overrides;
};

// A Simulation and what its summary.json needs beyond it: the task's
// feasibility and the overrides.
struct PySimulation {
  explicit PySimulation(const PyScenario& s)
      : feasibility(CheckTask(s.scenario)), overrides(s.overrides), sim(std::make_unique<Simulation>(s.scenario)) {}
  TaskFeasibility feasibility;
  std::vector<std::string> overrides;
  std::unique_ptr<Simulation> sim;
  std::vector<std::string> outside;                 // what has driven it besides its scenario
  std::atomic<std::thread::id> owner{std::thread::id()};   // the thread inside it, if any
};

// Records what drove a simulation from outside (for summary.json and
// resolved_scenario.yaml).
void Note(PySimulation& p, const std::string& what) {
  if (std::find(p.outside.begin(), p.outside.end(), what) == p.outside.end()) p.outside.push_back(what);
}

// One thread at a time inside a Simulation (step and run release the GIL):
// another thread's call raises RuntimeError; the same thread (a controller
// called from run) may re-enter.
class InUse {
 public:
  explicit InUse(PySimulation& p) : p_(p) {
    const std::thread::id me = std::this_thread::get_id();
    std::thread::id none;
    if (p_.owner.compare_exchange_strong(none, me)) {
      mine_ = true;
    } else if (none != me) {
      throw std::runtime_error("this Simulation is in use by another thread");
    }
  }
  ~InUse() {
    if (mine_) p_.owner.store(std::thread::id());
  }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  PySimulation& p_;
  bool mine_ = false;
};

// The number of positional parameters of f without a default (1 if Python
// cannot say).
int RequiredPositional(const py::object& f) {
  try {
    const py::object inspect = py::module_::import("inspect");
    const py::object empty = inspect.attr("Parameter").attr("empty");
    int n = 0;
    for (const py::handle prm : inspect.attr("signature")(f).attr("parameters").attr("values")()) {
      const int kind = prm.attr("kind").cast<int>();   // 0 positional only, 1 positional or keyword
      if ((kind == 0 || kind == 1) && py::object(prm.attr("default")).is(empty)) ++n;
    }
    return n;
  } catch (const py::error_already_set&) {
    return 1;
  }
}

[[noreturn]] void ThrowFault(const Simulation& sim) {
  throw FaultError(sim.scenario().name + ": " + sim.fault()->ToString());
}

// An (n x k) array of doubles, filled by f(i, data of row i).
template <typename F>
py::array_t<double> Rows(std::size_t n, std::size_t k, F f) {
  py::array_t<double> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < n; ++i) f(i, d + i * k);
  return a;
}

// A 1-D array of the values.
py::array_t<double> Vec(std::initializer_list<double> v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A length-n array of f(i).
template <typename F>
py::array_t<double> Each(std::size_t n, F f) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < n; ++i) d[i] = f(i);
  return a;
}

void Put3(double* d, const Eigen::Vector3d& v) {
  d[0] = v.x();
  d[1] = v.y();
  d[2] = v.z();
}

int IndexOf(const std::vector<std::string>& names, const py::handle& key, const char* what) {
  if (py::isinstance<py::str>(key)) {
    const std::string name = key.cast<std::string>();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw py::key_error("no " + std::string(what) + " named '" + ShowValue(name) + "' (the scenario's: " + known + ")");
  }
  if (!py::isinstance<py::int_>(key) || py::isinstance<py::bool_>(key))
    throw py::type_error(std::string(what) + " must be a name (str) or an index (int), not " +
                         py::str(py::type::of(key).attr("__name__")).cast<std::string>());
  // An index as Python compares it (so 2**100 is out of range, not an overflow).
  const py::int_ index = py::reinterpret_borrow<py::int_>(key);
  const bool in_range = index >= py::int_(0) && index < py::int_(names.size());
  if (!in_range)
    throw py::index_error(std::string(what) + " index " + py::str(key).cast<std::string>() + " out of range (" +
                          std::to_string(names.size()) + ")");
  const int i = key.cast<int>();
  return i;
}

std::vector<std::string> RobotNames(const Scenario& s) {
  std::vector<std::string> n;
  for (const RobotSpec& r : s.robots) n.push_back(r.name);
  return n;
}

std::vector<std::string> TetherNames(const Scenario& s) {
  std::vector<std::string> n;
  for (const TetherSpec& t : s.tethers) n.push_back(t.name);
  return n;
}

PyScenario Load(const py::object& what, const std::vector<std::string>& overrides) {
  if (py::isinstance<py::dict>(what)) {
    // JSON is YAML: the dict goes through the same loader as a file.
    const std::string text = py::module_::import("json").attr("dumps")(what, py::arg("indent") = 1).cast<std::string>();
    return {LoadScenarioText(text, "<dict>", overrides), overrides};
  }
  // A str, bytes or path-like, as the file system's bytes; "" names no file
  // (it is not the embedded default, which load({}) gives).
  const std::string path = py::module_::import("os").attr("fsencode")(what).cast<std::string>();
  if (path.empty()) throw InputError(Origin{"''", 0, 0}, "", "an empty path names no file");
  return {LoadScenario(path, overrides), overrides};
}

// tethersim analyze's report: every motion with its margin.
py::dict FeasibilityDict(const TaskFeasibility& f) {
  py::list motions;
  for (const MotionMargin& m : f.motions) {
    py::dict d;
    d["motion"] = m.motion;
    d["needed"] = m.needed;
    d["feasible"] = m.feasible;
    d["margin"] = m.margin;
    d["unit"] = m.unit;
    d["limit"] = m.limit;
    motions.append(d);
  }
  py::dict out;
  out["feasible"] = f.feasible;
  out["reason"] = f.reason;
  out["motions"] = motions;
  return out;
}

py::dict PlanDict(const AttachmentPlan& p, const std::vector<std::string>& overrides) {
  py::list choices;
  for (const AttachmentChoice& c : p.choices) {
    py::dict d;
    d["p_B"] = std::vector<double>{c.p_B.x(), c.p_B.y(), c.p_B.z()};
    d["azimuth_rad"] = c.azimuth_rad;
    d["distance_m"] = c.distance_m;
    choices.append(d);
  }
  py::dict d;
  d["scenario"] = PyScenario{p.scenario, overrides};
  d["choices"] = choices;
  d["feasible"] = p.score.feasible() && p.feasibility.feasible;
  d["unbalanced"] = p.score.unbalanced;
  d["margin_N"] = p.score.margin_N;
  d["weakest"] = p.score.weakest;
  d["feasibility"] = FeasibilityDict(p.feasibility);
  return d;
}

// Every key of a scenario as nested dicts and lists, built from the one
// declaration of the keys (VisitScenario), so it holds exactly what
// resolved_scenario.yaml holds: tethersim.load(s.to_dict()) is s again.
class DictVisitor : public FieldVisitor {
 public:
  py::dict root;

  void Number(const Field& f, double& v) override { Put(f, py::float_(v)); }
  void Integer(const Field& f, int& v) override { Put(f, py::int_(v)); }
  void Unsigned(const Field& f, std::uint64_t& v) override { Put(f, py::int_(v)); }
  void Bool(const Field& f, bool& v) override { Put(f, py::bool_(v)); }
  void String(const Field& f, std::string& v) override { Put(f, py::str(v)); }
  void Choice(const Field& f, int& index) override { Put(f, py::str(f.info.choices[static_cast<std::size_t>(index)])); }
  void Vec3(const Field& f, Eigen::Vector3d& v) override { Put(f, py::make_tuple(v.x(), v.y(), v.z())); }
  void Waypoints(const Field& f, std::vector<Waypoint>& v) override {
    py::list l;
    for (const Waypoint& w : v) l.append(py::make_tuple(w.t_s, w.p_m.x(), w.p_m.y(), w.p_m.z()));
    Put(f, l);
  }
  void List(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& item) override {
    py::list items;
    const py::dict outer = at_;
    for (std::size_t i = 0; i < size; ++i) {
      at_ = py::dict();
      item(i);
      items.append(at_);
    }
    at_ = outer;
    Put(f, items);
  }

 private:
  void Put(const Field& f, py::object value) {
    if (!f.active) return;
    py::dict d = at_;
    std::string path = f.info.path;
    for (std::size_t dot; (dot = path.find('.')) != std::string::npos; path = path.substr(dot + 1)) {
      const py::str key(path.substr(0, dot));
      if (!d.contains(key)) d[key] = py::dict();
      d = d[key].cast<py::dict>();
    }
    d[py::str(path)] = std::move(value);
  }
  py::dict at_ = root;
};

py::dict ScenarioDict(const Scenario& s) {
  DictVisitor v;
  Scenario copy = s;
  VisitScenario(v, copy);
  return v.root;
}

// The schema (tethersim schema) as a list of dicts.
py::list SchemaList() {
  py::list out;
  for (const KeyInfo& k : Schema()) {
    py::dict d;
    d["path"] = k.path;
    d["kind"] = ToString(k.kind);
    d["unit"] = k.unit;
    if (k.kind == ValueKind::kNumber || k.kind == ValueKind::kInteger) {
      d["min"] = k.min;
      d["max"] = k.max;
      d["min_open"] = k.min_open;
      d["max_open"] = k.max_open;
    }
    if (k.kind == ValueKind::kChoice) d["choices"] = k.choices;
    d["default"] = k.fallback;
    d["description"] = k.description;
    out.append(d);
  }
  return out;
}

py::dict State(const Simulation& sim) {
  const World& w = sim.world();
  const Scenario& s = sim.scenario();
  py::dict d;
  d["time"] = w.time_s();
  const BlockState b = w.Block();
  d["block_position"] = Vec({b.p_WB_m.x(), b.p_WB_m.y(), b.p_WB_m.z()});
  d["block_quaternion"] = Vec({b.R_WB.w(), b.R_WB.x(), b.R_WB.y(), b.R_WB.z()});
  d["block_angle"] = b.angle_rad;
  d["block_rpy"] = Vec({b.roll_rad, b.pitch_rad, b.yaw_rad});
  d["block_linear_velocity"] = Vec({b.v_WB_m_s.x(), b.v_WB_m_s.y(), b.v_WB_m_s.z()});
  d["block_angular_velocity"] = Vec({b.w_WB_rad_s.x(), b.w_WB_rad_s.y(), b.w_WB_rad_s.z()});
  const std::vector<GroundContact> contacts = w.BlockGroundContacts();
  d["contact_points"] = Rows(contacts.size(), 3, [&](std::size_t i, double* p) { Put3(p, contacts[i].p_W_m); });
  d["contact_normals"] = Rows(contacts.size(), 3, [&](std::size_t i, double* p) { Put3(p, contacts[i].n_W); });
  d["contact_normal_forces"] = Each(contacts.size(), [&](std::size_t i) { return contacts[i].normal_force_N; });
  d["contact_depths"] = Each(contacts.size(), [&](std::size_t i) { return contacts[i].depth_m; });
  const SupportSet support = GroundSupport(contacts, s.control.contact_gap_m);
  d["support_type"] = static_cast<int>(support.type);
  d["support_centroid"] = Vec({support.centroid_W.x(), support.centroid_W.y(), support.centroid_W.z()});

  const std::size_t nt = static_cast<std::size_t>(w.num_tethers());
  auto tether = [&](std::size_t i) -> const TetherReading& { return w.Tether(static_cast<int>(i)); };
  d["tether_tension"] = Each(nt, [&](std::size_t i) { return tether(i).tension_N; });
  d["tether_block_end"] = Each(nt, [&](std::size_t i) { return tether(i).block_end_N; });
  d["tether_far_end"] = Each(nt, [&](std::size_t i) { return tether(i).far_end_N; });
  d["tether_stretch"] = Each(nt, [&](std::size_t i) { return tether(i).stretch; });
  d["tether_winch_length"] = Each(nt, [&](std::size_t i) { return tether(i).winch_length_m; });
  d["tether_winch_speed"] = Each(nt, [&](std::size_t i) { return tether(i).winch_speed_m_s; });
  d["tether_winch_torque"] = Each(nt, [&](std::size_t i) { return tether(i).winch_torque_N_m; });
  d["tether_force_on_block"] = Rows(nt, 3, [&](std::size_t i, double* p) { Put3(p, tether(i).f_block_N); });
  d["tether_direction"] = Rows(nt, 3, [&](std::size_t i, double* p) { Put3(p, tether(i).u_block); });
  d["tether_block_attach"] = Rows(nt, 3, [&](std::size_t i, double* p) { Put3(p, tether(i).p_block_attach_m); });
  d["tether_far_attach"] = Rows(nt, 3, [&](std::size_t i, double* p) { Put3(p, tether(i).p_far_attach_m); });
  const std::size_t np = static_cast<std::size_t>(s.tether.links + 1);
  py::array_t<double> links(std::vector<py::ssize_t>{static_cast<py::ssize_t>(nt), static_cast<py::ssize_t>(np), 3});
  double* lp = links.mutable_data();
  for (std::size_t i = 0; i < nt; ++i) {
    const std::vector<Eigen::Vector3d> pts = w.TetherPoints(static_cast<int>(i));
    for (std::size_t k = 0; k < np; ++k) Put3(lp + (i * np + k) * 3, pts.at(k));
  }
  d["tether_links"] = links;
  d["desired_tension"] = Each(nt, [&](std::size_t i) { return sim.desired_N(static_cast<int>(i)); });

  const std::size_t nr = static_cast<std::size_t>(w.num_robots());
  std::vector<RobotState> robots;
  for (std::size_t i = 0; i < nr; ++i) robots.push_back(w.Robot(static_cast<int>(i)));
  d["robot_position"] = Rows(nr, 3, [&](std::size_t i, double* p) { Put3(p, robots[i].p_m); });
  d["robot_heading"] = Each(nr, [&](std::size_t i) { return robots[i].heading_rad; });
  d["robot_forward_speed"] = Each(nr, [&](std::size_t i) { return robots[i].forward_speed_m_s; });
  d["robot_yaw_rate"] = Each(nr, [&](std::size_t i) { return robots[i].yaw_rate_rad_s; });
  d["robot_hitch"] = Rows(nr, 3, [&](std::size_t i, double* p) { Put3(p, robots[i].p_hitch_m); });
  d["robot_wheel_speeds"] = Rows(nr, 4, [&](std::size_t i, double* p) { std::copy_n(robots[i].wheel_speed_rad_s, 4, p); });
  d["robot_wheel_torques"] = Rows(nr, 4, [&](std::size_t i, double* p) { std::copy_n(robots[i].wheel_torque_N_m, 4, p); });
  return d;
}

py::dict ResultDict(const RunResult& r) {
  py::dict d;
  d["complete"] = !r.fault.has_value();
  d["steps"] = r.steps;
  d["simulated_s"] = r.sim_s;
  d["wall_s"] = r.wall_s;
  d["real_time_factor"] = r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0;
  const ControlMetrics& c = r.metrics.control;
  if (c.enabled) {
    d["converged"] = c.converged;
    d["settle_time_s"] = c.settle_time_s >= 0 ? py::object(py::float_(c.settle_time_s)) : py::object(py::none());
    d["final_angle_error_rad"] = c.final_angle_error_rad;
    d["final_x_error_m"] = c.final_x_error_m;
    d["final_yaw_error_rad"] = c.final_yaw_error_rad;
    d["final_position_error_m"] = Vec({c.final_position_error_m[0], c.final_position_error_m[1]});
  }
  return d;
}

// The most time steps run(until=...) runs (a week of simulated time at the
// default 1 ms step): a longer run is an argument error, not an overflow.
constexpr double kMaxRunSteps = 1e9;

// A command's argument that is not what it must be: tethersim.InputError
// ("set_wheel_speeds: left: must be a finite number (got nan)").
[[noreturn]] void BadArgument(const char* command, const char* argument, const std::string& problem) {
  throw InputError(Origin{command, 0, 0}, argument, problem);
}

double Finite(double v, const char* command, const char* argument) {
  if (!std::isfinite(v)) BadArgument(command, argument, "must be a finite number (got " + std::to_string(v) + ")");
  return v;
}

Eigen::Vector3d Point3(const std::vector<double>& v, const char* command, const char* argument) {
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    BadArgument(command, argument, "must be 3 finite numbers");
  return {v[0], v[1], v[2]};
}

// Applies a command whose arguments are checked; one the scenario cannot take
// (a far-end force on a fixed end, a winch command on a tether without one)
// is an InputError naming the command, and the run is marked driven from
// Python only once a command took.
template <typename F>
void Command(PySimulation& p, const char* command, F apply) {
  try {
    apply();
  } catch (const std::invalid_argument& e) {
    throw InputError(Origin{command, 0, 0}, "", e.what());
  }
  Note(p, "commands from Python");
}

}  // namespace
}  // namespace tethersim

PYBIND11_MODULE(_tethersim, m) {
  using namespace tethersim;
  m.doc() = "tethersim: robots pulling a block through tethers (Bullet), stepped and commanded from Python";
  m.attr("__version__") = GetBuildInfo().version;
  m.attr("build_info") = py::dict(py::arg("tethersim") = GetBuildInfo().version, py::arg("commit") = GetBuildInfo().commit,
                                  py::arg("bullet") = GetBuildInfo().bullet_version,
                                  py::arg("bullet_precision") = GetBuildInfo().bullet_precision,
                                  py::arg("glpk") = GetBuildInfo().glpk_version, py::arg("clp") = GetBuildInfo().clp_version,
                                  py::arg("compiler") = GetBuildInfo().compiler);

  // tethersim.Error is the base of tethersim's own errors; InputError (bad
  // input: a scenario, a key, a command's argument) is also a ValueError.
  static PyObject* error = PyErr_NewExceptionWithDoc("tethersim.Error", "The base of the errors tethersim raises.",
                                                     PyExc_Exception, nullptr);
  static PyObject* input_error = PyErr_NewExceptionWithDoc(
      "tethersim.InputError",
      "Bad input: a scenario file or dict, a key, an override, or a command's argument (not finite, out of range).\n"
      "The message is the CLI's one line. Also a ValueError.",
      py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)).release().ptr(), nullptr);
  static PyObject* fault_error = PyErr_NewExceptionWithDoc(
      "tethersim.SimulationFault", "A simulation broke a limit (a body too fast, a tether overstretched); the message says which.",
      error, nullptr);
  m.attr("Error") = py::handle(error);
  m.attr("InputError") = py::handle(input_error);
  m.attr("SimulationFault") = py::handle(fault_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error, ShowValue(e.what(), 800).c_str());
    } catch (const FaultError& e) {
      PyErr_SetString(fault_error, e.what());
    }
  });

  py::class_<PyScenario>(m, "Scenario", "A validated scenario (tethersim.load).")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario.name; })
      .def_property_readonly("source", [](const PyScenario& s) { return s.scenario.source; })
      .def_property_readonly("overrides", [](const PyScenario& s) { return s.overrides; })
      .def_property_readonly("robots", [](const PyScenario& s) { return RobotNames(s.scenario); })
      .def_property_readonly("tethers", [](const PyScenario& s) { return TetherNames(s.scenario); })
      .def_property_readonly("robot_model", [](const PyScenario& s) {
             const py::dict all = ScenarioDict(s.scenario);
             py::dict d = all["robot"].cast<py::dict>();
             d["total_mass_kg"] = s.scenario.robot.total_mass_kg();
             return d;
           }, "The robot model's keys (robot.*) and its total mass.")
      .def("tracker", [](const PyScenario& s, const py::object& robot) {
             const int i = IndexOf(RobotNames(s.scenario), robot, "robot");
             const py::list robots = ScenarioDict(s.scenario)["robots"].cast<py::list>();
             const py::dict item = robots[static_cast<std::size_t>(i)].cast<py::dict>();
             return py::object(item["tracker"]);
           }, py::arg("robot"), "The tension tracker settings of a robot (name or index): its robots[].tracker keys.")
      .def("to_dict", [](const PyScenario& s) { return ScenarioDict(s.scenario); },
           "Every key with its value, nested as in a scenario file (what resolved_scenario.yaml holds);\n"
           "tethersim.load(s.to_dict()) gives the same scenario.")
      .def("__getitem__", [](const PyScenario& s, const std::string& key) {
             if (const std::string why = KeyPathProblem(key); !why.empty()) throw py::key_error(key + ": " + why);
             py::object v = ScenarioDict(s.scenario);
             std::string rest = key;
             for (char& c : rest)
               if (c == '[' || c == ']') c = '.';
             std::size_t from = 0;
             while (from <= rest.size()) {
               std::size_t dot = rest.find('.', from);
               if (dot == std::string::npos) dot = rest.size();
               const std::string part = rest.substr(from, dot - from);
               from = dot + 1;
               if (part.empty()) continue;
               if (py::isinstance<py::list>(v)) {
                 const py::list l = v.cast<py::list>();
                 std::size_t n = 0;
                 try {
                   n = std::stoul(part);
                 } catch (const std::exception&) {
                   throw py::key_error(key);
                 }
                 if (n >= l.size()) throw py::index_error(key);
                 v = l[n];
               } else if (py::isinstance<py::dict>(v) && v.cast<py::dict>().contains(part)) {
                 v = v.cast<py::dict>()[py::str(part)];
               } else {
                 throw py::key_error(key);
               }
             }
             return v;
           }, py::arg("key"), "A key's value by path, as --set names it: s['block.mass_kg'], s['robots[0].x_m'].")
      .def("tether_robot", [](const PyScenario& s, const py::object& tether) -> py::object {
             const TetherSpec& t = s.scenario.tethers[static_cast<std::size_t>(IndexOf(TetherNames(s.scenario), tether, "tether"))];
             if (t.end.robot_index < 0) return py::none();
             return py::int_(t.end.robot_index);
           }, py::arg("tether"), "The index of the robot holding a tether's far end (or carrying its winch), or None.")
      .def("__repr__", [](const PyScenario& s) { return "<tethersim.Scenario '" + s.scenario.name + "' from " + s.scenario.source + ">"; });

  m.def("schema", &SchemaList,
        "Every scenario key (tethersim schema): path, kind, unit, range, choices, default and description.");
  m.def("load", &Load, py::arg("path_or_dict"), py::arg("overrides") = std::vector<std::string>{},
        "Loads and validates a scenario from a file path (or a dict of the same keys), applying overrides\n"
        "(\"key.path=value\", as --set). Raises tethersim.InputError with the CLI's one-line message.");

  m.def("analyze", [](const PyScenario& s) { return FeasibilityDict(AnalyzeTask(s.scenario)); }, py::arg("scenario"),
        "Which motions the scenario's tethers can produce from its start (tethersim analyze): a dict with\n"
        "'feasible', 'reason' and 'motions' (each: motion, needed, feasible, margin, unit, limit).");
  m.def("plan_attachments", [](const PyScenario& s) {
          PlanReport r;
          {
            py::gil_scoped_release release;
            r = PlanAttachments(s.scenario);
          }
          py::dict out;
          out["found"] = r.found;
          out["planned"] = PlanDict(r.best, s.overrides);
          if (!r.found) out["planned"]["feasible"] = false;
          out["evenly_spaced"] = PlanDict(r.evenly_spaced, s.overrides);
          out["surface_points"] = r.surface_points;
          out["candidates"] = r.candidates;
          out["evaluations"] = r.evaluations;
          out["moment_arm_m"] = r.moment_arm_m;
          return out;
        }, py::arg("scenario"),
        "Where to attach the robots' tethers and start the robots for the scenario's task (tethersim\n"
        "plan-attachments, the plan.* keys; docs/planning.md): a dict with 'planned' and 'evenly_spaced', each\n"
        "with its 'scenario' (a Scenario to run), 'choices', 'feasible', 'margin_N', 'weakest' and 'feasibility'.\n"
        "Raises ValueError when the scenario has no task to plan for.");

  py::class_<PySimulation>(m, "Simulation",
                           "One simulation of a scenario: its own world, built-in controllers and metrics.")
      .def(py::init<const PyScenario&>(), py::arg("scenario"))
      .def("reset", [](PySimulation& p, const py::object& seed) {
             const InUse in_use(p);
             Scenario s = p.sim->scenario();
             std::vector<std::string> overrides = p.overrides;
             if (!seed.is_none()) {
               if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed))
                 throw py::type_error("reset: seed must be an int or None, not " +
                                      py::str(py::type::of(seed).attr("__name__")).cast<std::string>());
               const py::int_ n = py::reinterpret_borrow<py::int_>(seed);
               const auto max_seed = static_cast<std::uint64_t>(FindKey("seed")->max);   // the key seed's range
               if (n < py::int_(0) || n > py::int_(max_seed))
                 BadArgument("reset", "seed", "must be a whole number from 0 to " + std::to_string(max_seed) + " (the key seed's range)");
               s.seed = n.cast<std::uint64_t>();
               overrides.push_back("seed=" + std::to_string(s.seed));
             }
             p.sim = std::make_unique<Simulation>(s);
             p.overrides = overrides;
             p.outside.clear();
           }, py::arg("seed") = py::none(),
           "Starts the simulation again from the scenario's start: a new world, controllers and metrics, nothing\n"
           "of the earlier steps or commands kept. With seed, the sensor noise generator's seed (the key seed) is\n"
           "replaced; without, the scenario's seed gives the same run again, step for step.")
      .def_property_readonly("time", [](const PySimulation& p) { return p.sim->world().time_s(); }, "simulated time [s]")
      .def_property_readonly("steps", [](const PySimulation& p) { return p.sim->world().steps(); })
      .def_property_readonly("time_step", [](const PySimulation& p) { return p.sim->world().time_step_s(); }, "[s]")
      .def_property_readonly("control_every", [](const PySimulation& p) { return p.sim->control_every(); },
                             "physics steps per control update (control.rate_hz)")
      .def_property_readonly("robots", [](const PySimulation& p) { return RobotNames(p.sim->scenario()); })
      .def_property_readonly("tethers", [](const PySimulation& p) { return TetherNames(p.sim->scenario()); })
      .def("step", [](PySimulation& p, long n) {
             if (n < 0) BadArgument("step", "n", "must be 0 or more (got " + std::to_string(n) + ")");
             const InUse in_use(p);
             bool ok = true;
             {
               // No Python runs inside: other threads' simulations can step meanwhile.
               py::gil_scoped_release release;
               for (long i = 0; i < n && ok; ++i) ok = p.sim->Step();
             }
             if (!ok) ThrowFault(*p.sim);
           }, py::arg("n") = 1,
           "Advances n physics steps, the built-in controllers acting at their rate. Raises SimulationFault when a limit breaks.")
      .def("state", [](PySimulation& p) {
             const InUse in_use(p);
             return State(*p.sim);
           },
           "The current state as a dict of numpy arrays (world frame, SI units).")
      .def("row", [](PySimulation& p) {
             const InUse in_use(p);
             std::vector<double> row;
             p.sim->Sample(&row);
             py::dict d;
             for (std::size_t i = 0; i < row.size(); ++i) d[py::str(p.sim->columns()[i])] = row[i];
             return d;
           }, "The current timeseries.csv row as a dict of column name to value.")
      .def("set_wheel_speeds", [](PySimulation& p, const py::object& robot, double left, double right) {
             const InUse in_use(p);
             const int i = IndexOf(RobotNames(p.sim->scenario()), robot, "robot");
             Finite(left, "set_wheel_speeds", "left");
             Finite(right, "set_wheel_speeds", "right");
             Command(p, "set_wheel_speeds", [&] { p.sim->CommandWheelSpeeds(i, left, right); });
           }, py::arg("robot"), py::arg("left"), py::arg("right"),
           "Wheel speed targets [rad/s], left and right; takes the robot off its built-in tracker.")
      .def("set_wheel_torques", [](PySimulation& p, const py::object& robot, double left, double right) {
             const InUse in_use(p);
             const int i = IndexOf(RobotNames(p.sim->scenario()), robot, "robot");
             Finite(left, "set_wheel_torques", "left");
             Finite(right, "set_wheel_torques", "right");
             Command(p, "set_wheel_torques", [&] { p.sim->CommandWheelTorques(i, left, right); });
           }, py::arg("robot"), py::arg("left"), py::arg("right"),
           "Wheel torques [N m], left and right; takes the robot off its built-in tracker.")
      .def("set_desired_tension", [](PySimulation& p, const py::object& which, double tension) {
             const InUse in_use(p);
             if (Finite(tension, "set_desired_tension", "tension") < 0)
               BadArgument("set_desired_tension", "tension", "must be 0 or more: a tether only pulls (got " + std::to_string(tension) + ")");
             const Scenario& s = p.sim->scenario();
             int tether = -1;
             if (py::isinstance<py::str>(which)) {
               const std::string name = which.cast<std::string>();
               for (std::size_t r = 0; r < s.robots.size(); ++r)
                 if (s.robots[r].name == name) {
                   tether = p.sim->TetherOfRobot(static_cast<int>(r));
                   for (std::size_t i = 0; tether < 0 && i < s.tethers.size(); ++i)   // the winch it carries
                     if (s.tethers[i].end.type == TetherEndType::kWinch && s.tethers[i].end.robot_index == static_cast<int>(r))
                       tether = static_cast<int>(i);
                   if (tether < 0) BadArgument("set_desired_tension", "tether_or_robot", "robot " + name + " holds no controlled tether");
                 }
             }
             if (tether < 0) tether = IndexOf(TetherNames(s), which, "tether");
             Command(p, "set_desired_tension", [&] { p.sim->CommandDesiredTension(tether, tension); });
           }, py::arg("tether_or_robot"), py::arg("tension"),
           "The desired tension [N] the tether's built-in tracker follows, in place of the grasp controller's.")
      .def("use_builtin", [](PySimulation& p, const py::object& robot, bool on) {
             const InUse in_use(p);
             const int i = IndexOf(RobotNames(p.sim->scenario()), robot, "robot");
             p.sim->UseBuiltin(i, on);
             if (!on) Note(p, "commands from Python");
           }, py::arg("robot"), py::arg("on") = true,
           "True: the robot back on its built-in tracker and the grasp controller's tension; False: off it.")
      .def("uses_builtin", [](const PySimulation& p, const py::object& robot) {
             return p.sim->UsesBuiltin(IndexOf(RobotNames(p.sim->scenario()), robot, "robot"));
           }, py::arg("robot"))
      .def("set_far_end_force", [](PySimulation& p, const py::object& tether, const std::vector<double>& f) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             const Eigen::Vector3d force = Point3(f, "set_far_end_force", "force");
             Command(p, "set_far_end_force", [&] { p.sim->world().CommandFarEndForce(i, force); });
           }, py::arg("tether"), py::arg("force"), "A force end's force [N], world frame, from the next step on (no ramp).")
      .def("set_far_end_position", [](PySimulation& p, const py::object& tether, const std::vector<double>& x) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             const Eigen::Vector3d point = Point3(x, "set_far_end_position", "position");
             Command(p, "set_far_end_position", [&] { p.sim->world().CommandFarEndPoint(i, point); });
           }, py::arg("tether"), py::arg("position"),
           "A fixed or path end's anchor [m], world frame, from the next step on (a path is no longer followed).")
      .def("set_winch_torque", [](PySimulation& p, const py::object& tether, double torque) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             Finite(torque, "set_winch_torque", "torque");
             Command(p, "set_winch_torque", [&] { p.sim->CommandWinchTorque(i, torque); });
           }, py::arg("tether"), py::arg("torque"),
           "A winch end's motor torque [N m], reel-in positive, clamped to its limits, from the next step on; "
           "the winch leaves its built-in tracker.")
      .def("set_winch_speed", [](PySimulation& p, const py::object& tether, double speed) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             Finite(speed, "set_winch_speed", "speed");
             Command(p, "set_winch_speed", [&] { p.sim->CommandWinchSpeed(i, speed); });
           }, py::arg("tether"), py::arg("speed"),
           "A winch end's drum speed [rad/s], reel-in positive, held with up to its torque limit, from the next "
           "step on; the winch leaves its built-in tracker.")
      .def("set_winch_brake", [](PySimulation& p, const py::object& tether, bool on) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             Command(p, "set_winch_brake", [&] { p.sim->world().CommandWinchBrake(i, on); });
           }, py::arg("tether"), py::arg("on"), "A winch end's brake on or off, from the next step on.")
      .def("run", [](py::object self, py::object until, py::object out, py::object controller) {
             PySimulation& p = self.cast<PySimulation&>();
             const InUse in_use(p);
             Simulation& sim = *p.sim;
             long end_step = -1;
             if (!until.is_none()) {
               if (py::isinstance<py::bool_>(until) || !(py::isinstance<py::float_>(until) || py::isinstance<py::int_>(until)))
                 throw py::type_error("run: until must be a time in seconds (a float or an int) or None, not " +
                                      py::str(py::type::of(until).attr("__name__")).cast<std::string>());
               const double t = until.cast<double>();
               if (!(Finite(t, "run", "until") >= 0)) BadArgument("run", "until", "must be a time of 0 s or more");
               if (t / sim.world().time_step_s() > kMaxRunSteps)
                 BadArgument("run", "until", "is more than " + std::to_string(static_cast<long long>(kMaxRunSteps)) + " time steps");
               end_step = std::lround(t / sim.world().time_step_s());
               if (end_step < sim.world().steps())
                 BadArgument("run", "until", "is before the simulation's time, " + std::to_string(sim.world().time_s()) + " s");
             }
             if (sim.world().steps() > 0) Note(p, "steps from Python before run(), from t = " + std::to_string(sim.world().time_s()) + " s");
             Simulation::ControlHook hook;
             if (!controller.is_none()) {
               Note(p, "a Python controller");
               // controller(sim), or controller(time, state) when it needs two arguments.
               if (RequiredPositional(controller) == 2) {
                 hook = [&]() { controller(sim.world().time_s(), State(sim)); };
               } else {
                 hook = [&]() { controller(self); };
               }
             }
             RunResult r;
             // Without a Python controller no Python runs inside: other threads may run meanwhile.
             std::optional<py::gil_scoped_release> release;
             if (out.is_none()) {
               if (!hook) release.emplace();
               const auto t0 = std::chrono::steady_clock::now();
               r = sim.Run({}, {}, {}, end_step, hook);
               r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
             } else {
               RunFolderOptions opt;
               // A str, bytes or path-like, as the file system's bytes (a name that
               // is not UTF-8 too); a NUL byte in it is refused below.
               opt.dir = py::module_::import("os").attr("fsencode")(out).cast<std::string>();
               opt.overrides = p.overrides;
               opt.end_step = end_step;
               opt.after_control = hook;
               opt.driven_from_outside = [&p]() {
                 std::string all;
                 for (const std::string& w : p.outside) all += (all.empty() ? "" : "; ") + w;
                 return all;
               };
               CheckOutputFolder(opt.dir, "run: out " + opt.dir);
               PrepareRunFolder(opt.dir);
               if (!hook) release.emplace();
               r = RunToFolder(sim, p.feasibility, opt);
             }
             release.reset();
             if (r.fault) ThrowFault(sim);
             return ResultDict(r);
           }, py::arg("until") = py::none(), py::arg("out") = py::none(), py::arg("controller") = py::none(),
           "Runs to `until` [s] (None: the scenario's duration), or until the block has settled\n"
           "(control.stop_after_settled_s). With out, writes the CLI's files there (timeseries.csv,\n"
           "summary.json, scene.json; timeseries.partial.csv on a fault). controller(sim) is called at\n"
           "control.rate_hz after the built-in controllers and before the physics step (or\n"
           "controller(time, state) if it takes two arguments). Returns the\n"
           "result; raises SimulationFault (after writing the folder) when a limit breaks.");
}
