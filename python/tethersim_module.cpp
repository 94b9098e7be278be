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
#include "tethersim/math/support_set.h"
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
      : feasibility(CheckTask(s.scenario)), start(s), overrides(s.overrides), sim(std::make_unique<Simulation>(s.scenario)) {}
  TaskFeasibility feasibility;
  PyScenario start;                      // the scenario it was made from (reset() without a seed)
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

// The parts of a key path as Scenario[key] reads it: "[" and "]" are dots and
// empty parts are dropped, so robots[0].x_m and robots.0.x_m are the same parts.
std::vector<std::string> KeyParts(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : key + ".") {
    if (c == '.' || c == '[' || c == ']') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  return parts;
}

// d[parts[0]][parts[1]]... = value, making the dicts on the way.
void PutAt(py::dict d, const std::vector<std::string>& parts, std::size_t from, py::object value) {
  for (std::size_t i = from; i + 1 < parts.size(); ++i) {
    const py::str key(parts[i]);
    if (!d.contains(key)) d[key] = py::dict();
    d = d[key].cast<py::dict>();
  }
  d[py::str(parts.back())] = std::move(value);
}

// One key path's value (Scenario[key]) without the rest of the scenario: the
// other keys are visited but make no Python objects, and of a list only the
// item the path names is visited. A path naming a section (block) or a list or
// list item (robots, robots[0]) gives that subtree, as to_dict() holds it. The
// results and errors are to_dict()'s navigated part by part: IndexError for an
// index past a list's end, KeyError for anything else not there (an inactive
// key, a part below a number or a point, a name where a list needs an index).
class PathVisitor : public FieldVisitor {
 public:
  explicit PathVisitor(std::string key) : key_(std::move(key)), wanted_(KeyParts(key_)) { rest_ = Rest(); }

  // The value found; KeyError when the path names nothing.
  py::object Result() const {
    if (value_) return *value_;
    if (!found_) throw py::key_error(key_);
    return section_;
  }

  void Number(const Field& f, double& v) override {
    Put(f, [&] { return py::float_(v); });
  }
  void Integer(const Field& f, int& v) override {
    Put(f, [&] { return py::int_(v); });
  }
  void Unsigned(const Field& f, std::uint64_t& v) override {
    Put(f, [&] { return py::int_(v); });
  }
  void Bool(const Field& f, bool& v) override {
    Put(f, [&] { return py::bool_(v); });
  }
  void String(const Field& f, std::string& v) override {
    Put(f, [&] { return py::str(v); });
  }
  void Choice(const Field& f, int& index) override {
    Put(f, [&] { return py::str(f.info.choices[static_cast<std::size_t>(index)]); });
  }
  void Vec3(const Field& f, Eigen::Vector3d& v) override {
    Put(f, [&] { return py::make_tuple(v.x(), v.y(), v.z()); });
  }
  void Waypoints(const Field& f, std::vector<Waypoint>& v) override {
    auto point = [](const Waypoint& w) { return py::make_tuple(w.t_s, w.p_m.x(), w.p_m.y(), w.p_m.z()); };
    if (f.active && !building_ && Above(f)) {
      // Into the list of points: one point, and nothing below it (a tuple).
      const std::size_t at = prefix_.size() + KeyParts(f.info.path).size();
      const std::size_t n = Index(wanted_[at], v.size());
      if (wanted_.size() > at + 1) throw py::key_error(key_);
      value_ = point(v[n]);
      return;
    }
    Put(f, [&] {
      py::list l;
      for (const Waypoint& w : v) l.append(point(w));
      return l;
    });
  }
  void List(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& item) override {
    if (!f.active) return;
    if (!building_ && Above(f)) {
      // Into one item: its keys are visited with the item's path in front.
      const std::size_t at = prefix_.size() + KeyParts(f.info.path).size();
      const std::size_t n = Index(wanted_[at], size);
      wanted_[at] = std::to_string(n);   // robots[01] is robots[1]
      const std::vector<std::string> outer = prefix_;
      prefix_.assign(wanted_.begin(), wanted_.begin() + static_cast<std::ptrdiff_t>(at + 1));
      rest_ = Rest();
      if (wanted_.size() == prefix_.size()) found_ = true;   // the item itself, even without keys
      item(n);
      prefix_ = outer;
      rest_ = Rest();
      return;
    }
    Put(f, [&] {
      // The whole list, each item's keys relative to it (as DictVisitor).
      const bool was_building = building_;
      const py::dict outer = at_;
      building_ = true;
      py::list items;
      for (std::size_t i = 0; i < size; ++i) {
        at_ = py::dict();
        item(i);
        items.append(at_);
      }
      at_ = outer;
      building_ = was_building;
      return py::object(items);
    });
  }

 private:
  // The wanted path below the list item being visited, dotted as a field's path.
  std::string Rest() const {
    std::string r;
    for (std::size_t i = prefix_.size(); i < wanted_.size(); ++i) r += (r.empty() ? "" : ".") + wanted_[i];
    return r;
  }

  // The key is below the field's (which has no value there unless it is a list).
  bool Above(const Field& f) const {
    const std::string& p = f.info.path;
    return rest_.size() > p.size() && rest_.compare(0, p.size(), p) == 0 && rest_[p.size()] == '.';
  }

  // The field is the key's, or inside the section or item the key names.
  bool Inside(const Field& f) const {
    const std::string& p = f.info.path;
    return rest_.empty() || p == rest_ ||
           (p.size() > rest_.size() && p.compare(0, rest_.size(), rest_) == 0 && p[rest_.size()] == '.');
  }

  // A list index as the path writes it; KeyError for a name, IndexError past the end.
  std::size_t Index(const std::string& part, std::size_t size) const {
    std::size_t n = 0;
    try {
      n = std::stoul(part);
    } catch (const std::exception&) {
      throw py::key_error(key_);
    }
    if (n >= size) throw py::index_error(key_);
    return n;
  }

  // A key's value, made only when the key is at the path or inside what it names.
  template <typename F>
  void Put(const Field& f, F make) {
    if (!f.active) return;
    if (building_) {   // an item of a list being built whole
      PutAt(at_, KeyParts(f.info.path), 0, make());
      return;
    }
    if (Inside(f)) {
      found_ = true;
      if (f.info.path == rest_) {
        value_ = make();
      } else {
        PutAt(section_, KeyParts(f.info.path), KeyParts(rest_).size(), make());
      }
    } else if (Above(f)) {
      throw py::key_error(key_);   // a part below a value that has none
    }
  }

  std::string key_;
  std::vector<std::string> wanted_;
  std::vector<std::string> prefix_;   // the path of the list item being visited
  std::string rest_;                   // wanted_ after prefix_, dotted
  bool found_ = false;
  std::optional<py::object> value_;
  py::dict section_;                   // what a section's path gives
  bool building_ = false;
  py::dict at_;                        // the item being built
};

// Scenario[key]: the value at the key path, as to_dict() navigated gives it.
py::object Lookup(const Scenario& s, const std::string& key) {
  if (const std::string why = KeyPathProblem(key); !why.empty()) throw py::key_error(key + ": " + why);
  PathVisitor v(key);
  Scenario copy = s;
  VisitScenario(v, copy);
  return v.Result();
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


// Every key state() returns, in its order: the documented, stable set (the
// docstring and docs/python.md's table are made from it, and the tests
// compare it with state() and the type stub). K ground contacts, T tethers
// and R robots, in the scenario's order; world frame (x along the pulling
// direction, z up), SI units.
struct StateKey {
  const char* name;
  const char* shape;
  const char* unit;
  const char* what;
};
constexpr StateKey kStateKeys[] = {
    {"time", "float", "s", "simulated time"},
    {"block_position", "(3,)", "m", "the block's centre of mass"},
    {"block_quaternion", "(4,)", "-", "the block's orientation (body to world), w x y z"},
    {"block_angle", "float", "rad", "tilt about world +y (negative tips the top toward -x)"},
    {"block_rpy", "(3,)", "rad", "roll, pitch, yaw: R_WB = Rz(yaw) Ry(pitch) Rx(roll)"},
    {"block_linear_velocity", "(3,)", "m/s", "the centre of mass's velocity"},
    {"block_angular_velocity", "(3,)", "rad/s", "the block's angular velocity"},
    {"contact_points", "(K, 3)", "m", "the ground contacts' points on the block's surface"},
    {"contact_normals", "(K, 3)", "-", "their unit normals, pushing into the block"},
    {"contact_normal_forces", "(K,)", "N", "their normal forces (the last step's impulse over the time step)"},
    {"contact_depths", "(K,)", "m", "their penetration (> 0) or gap (< 0)"},
    {"support_type", "str", "-", "the support the contacts within control.contact_gap_m make: 'none', 'vertex', 'edge' or 'face'"},
    {"support_centroid", "(3,)", "m", "the support's centroid"},
    {"tether_tension", "(T,)", "N", "the mean of the two end sensors"},
    {"tether_block_end", "(T,)", "N", "the block-end sensor's force magnitude"},
    {"tether_far_end", "(T,)", "N", "the far-end sensor's force magnitude"},
    {"tether_stretch", "(T,)", "-", "the joints' total separation over the nominal length"},
    {"tether_winch_length", "(T,)", "m", "a winch end's tether length now (0 for another end)"},
    {"tether_winch_speed", "(T,)", "m/s", "a winch end's reel-in speed (0 for another end)"},
    {"tether_winch_torque", "(T,)", "N m", "a winch end's motor torque, reel-in positive (0 for another end)"},
    {"tether_force_on_block", "(T, 3)", "N", "the force each tether exerts on the block"},
    {"tether_direction", "(T, 3)", "-", "the unit direction of each tether leaving the block"},
    {"tether_block_attach", "(T, 3)", "m", "the block attachments' positions"},
    {"tether_far_attach", "(T, 3)", "m", "the far attachments' positions"},
    {"tether_links", "(T, tether.links + 1, 3)", "m", "each tether's joint points, block end first"},
    {"desired_tension", "(T,)", "N", "the tension each tether's tracker follows (0 without control)"},
    {"robot_position", "(R, 3)", "m", "the chassis centres"},
    {"robot_heading", "(R,)", "rad", "the headings about world +z"},
    {"robot_forward_speed", "(R,)", "m/s", "the speeds along the headings"},
    {"robot_yaw_rate", "(R,)", "rad/s", "the turning rates about world +z"},
    {"robot_hitch", "(R, 3)", "m", "the hitches' positions"},
    {"robot_wheel_speeds", "(R, 4)", "rad/s", "front-left, front-right, rear-left, rear-right; forward positive"},
    {"robot_wheel_torques", "(R, 4)", "N m", "the motor torques of the last step, in that order; forward positive"},
};

// state()'s docstring: what it returns, and every key from kStateKeys.
std::string StateDoc() {
  std::string doc =
      "The current state as a new dict of numpy float64 arrays (copies: changing them changes nothing; time and\n"
      "block_angle are floats, support_type a str), world frame (x along the pulling direction, z up), SI units.\n"
      "K is the number of ground contacts, T of tethers, R of robots (scenario order). The keys, a stable set\n"
      "(the table in docs/python.md), with shape, unit and meaning:\n\n";
  for (const StateKey& k : kStateKeys)
    doc += std::string("  ") + k.name + ": " + k.shape + " [" + k.unit + "] " + k.what + "\n";
  doc += "\nRaises RuntimeError when another thread is inside this Simulation.";
  return doc;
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
  d["support_type"] = py::str(ToString(support.type));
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

  py::class_<PyScenario>(m, "Scenario",
                         "A validated scenario, immutable: what tethersim.load gives (and plan_attachments' plans).\n"
                         "Its keys' values are read by path (s['block.mass_kg']) or all at once (to_dict()); to change\n"
                         "one, load again with overrides. Values are SI, positions and directions in the world frame\n"
                         "(x along the pulling direction, z up), as docs/scenario-schema.md lists them.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario.name; },
                             "The scenario's name (the key name), as summary.json records it.")
      .def_property_readonly("source", [](const PyScenario& s) { return s.scenario.source; },
                             "Where it came from: the file's path, '<dict>' for a dict, '<embedded default>'.")
      .def_property_readonly("overrides", [](const PyScenario& s) { return s.overrides; },
                             "The overrides it was loaded with (\"key.path=value\", as --set), in order.")
      .def_property_readonly("robots", [](const PyScenario& s) { return RobotNames(s.scenario); },
                             "The robots' names (robots[].name), in scenario order: their indices are the positions here.")
      .def_property_readonly("tethers", [](const PyScenario& s) { return TetherNames(s.scenario); },
                             "The tethers' names (tethers[].name), in scenario order: their indices are the positions here.")
      .def_property_readonly("robot_model", [](const PyScenario& s) {
             py::dict d = Lookup(s.scenario, "robot").cast<py::dict>();
             d["total_mass_kg"] = s.scenario.robot.total_mass_kg();
             return d;
           }, "The robot model's keys (robot.*: lengths in m, masses in kg, the hitch in the robot frame, x forward\n"
              "and z up) as a new dict, with its total mass total_mass_kg [kg].")
      .def("tracker", [](const PyScenario& s, const py::object& robot) {
             const int i = IndexOf(RobotNames(s.scenario), robot, "robot");
             return Lookup(s.scenario, "robots[" + std::to_string(i) + "].tracker");
           }, py::arg("robot"),
           "The tension tracker settings of a robot (its name, or its index in scenario order): its\n"
           "robots[].tracker keys as a new dict (gains in the schema's units). Raises KeyError for an unknown\n"
           "name, IndexError for an index out of range, TypeError for neither a str nor an int.")
      .def("to_dict", [](const PyScenario& s) { return ScenarioDict(s.scenario); },
           "Every key with its value as a new dict, nested as in a scenario file (what resolved_scenario.yaml\n"
           "holds): numbers SI, points (x, y, z) tuples in the world frame, choices as their names, robots and\n"
           "tethers as lists of dicts. tethersim.load(s.to_dict()) gives the same scenario.")
      .def("__getitem__", [](const PyScenario& s, const std::string& key) { return Lookup(s.scenario, key); },
           py::arg("key"),
           "One key's value by its path as --set names it: s['block.mass_kg'], s['robots[0].x_m'] (or\n"
           "s['robots.0.x_m']); a section, a list or a list item gives its part of to_dict() (s['block'],\n"
           "s['robots'], s['robots[0]']). Only that key is read: the rest of the scenario is not built. Raises\n"
           "KeyError for a malformed path or one naming no key in use, IndexError for an index past a list's end.")
      .def("tether_robot", [](const PyScenario& s, const py::object& tether) -> py::object {
             const TetherSpec& t = s.scenario.tethers[static_cast<std::size_t>(IndexOf(TetherNames(s.scenario), tether, "tether"))];
             if (t.end.robot_index < 0) return py::none();
             return py::int_(t.end.robot_index);
           }, py::arg("tether"),
           "The index of the robot holding a tether's far end (its name, or its index in scenario order), or\n"
           "carrying its winch; None when no robot holds or carries it. Raises KeyError for an unknown name,\n"
           "IndexError for an index out of range, TypeError for neither a str nor an int.")
      .def("__repr__", [](const PyScenario& s) { return "<tethersim.Scenario '" + s.scenario.name + "' from " + s.scenario.source + ">"; },
           "<tethersim.Scenario 'name' from source>");

  m.def("schema", &SchemaList,
        "Every scenario key as tethersim schema lists it, a new list of dicts: path (robots[].x_m for a list's\n"
        "items), kind, unit, default and description; min, max, min_open and max_open for numbers and integers;\n"
        "choices for a choice.");
  m.def("load", &Load, py::arg("path_or_dict"), py::arg("overrides") = std::vector<std::string>{},
        "Loads and validates a scenario from a file path (a str, bytes or os.PathLike to a YAML or JSON file)\n"
        "or a dict of the same keys (named '<dict>' in errors), applying overrides (\"key.path=value\", as\n"
        "--set) in order; returns a Scenario. Values are SI, points in the world frame. Raises\n"
        "tethersim.InputError (a ValueError) with the CLI's one-line message for a file that cannot be read, a\n"
        "bad key or value, or a bad override.");

  m.def("analyze", [](const PyScenario& s) { return FeasibilityDict(AnalyzeTask(s.scenario)); }, py::arg("scenario"),
        "Which motions the scenario's tethers can produce from its start (tethersim analyze): a new dict with\n"
        "'feasible' (bool), 'reason' (str, '' when feasible) and 'motions', a list of dicts each with 'motion'\n"
        "(str), 'needed' (bool), 'feasible' (bool), 'margin' (float, in its 'unit': N for a force, N m for a\n"
        "moment, world frame) and 'limit' (str). Raises nothing for a loaded scenario.");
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
        "plan-attachments, the plan.* keys; docs/planning.md). Returns a new dict: 'planned' and\n"
        "'evenly_spaced', each a plan with 'scenario' (a Scenario to run), 'choices' (per robot: 'p_B', the\n"
        "attachment [m] in the block frame, 'azimuth_rad' [rad] about world +z and 'distance_m' [m] to the\n"
        "hitch), 'feasible', 'unbalanced', 'margin_N' [N], 'weakest' and 'feasibility' (as analyze()); and\n"
        "'found' (False: no admissible set, 'planned' is the evenly spaced set marked not feasible),\n"
        "'surface_points', 'candidates', 'evaluations' and 'moment_arm_m' [m]. The GIL is released while it\n"
        "plans. Raises ValueError when the scenario has no task to plan for (control.enabled false, no\n"
        "robot-end tether) or its grid gives too many candidates.");

  static const std::string state_doc = StateDoc();   // pybind11 keeps the pointer
  py::class_<PySimulation>(m, "Simulation",
                           "One simulation of a scenario: its own Bullet world, built-in controllers and metrics, shared\n"
                           "with no other Simulation. Stepped by step() or run(), read by state() and row(), commanded by\n"
                           "the set_* methods. All values are SI; positions, directions and forces in the world frame\n"
                           "(x along the pulling direction, z up). One thread at a time: a call while another thread is\n"
                           "inside it raises RuntimeError.")
      .def(py::init<const PyScenario&>(), py::arg("scenario"),
           "A simulation of the scenario at its start (t = 0), as tethersim run builds it. Raises\n"
           "tethersim.InputError when the scenario's task is infeasible, as tethersim run refuses it.")
      .def("reset", [](PySimulation& p, const py::object& seed) {
             const InUse in_use(p);
             Scenario s = p.start.scenario;
             std::vector<std::string> overrides = p.start.overrides;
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
           "replaced (and recorded in summary.json's overrides as seed=N); without, the scenario's seed gives the\n"
           "same run again, step for step. Raises TypeError for a seed that is not an int, tethersim.InputError\n"
           "for one outside the key seed's range, RuntimeError when another thread is inside this Simulation.")
      .def_property_readonly("time", [](const PySimulation& p) { return p.sim->world().time_s(); },
                             "The simulated time [s] since the start: steps x time_step.")
      .def_property_readonly("steps", [](const PySimulation& p) { return p.sim->world().steps(); },
                             "The number of physics steps taken since the start (or the last reset()).")
      .def_property_readonly("time_step", [](const PySimulation& p) { return p.sim->world().time_step_s(); },
                             "The physics time step [s] (the key solver.time_step_s).")
      .def_property_readonly("control_every", [](const PySimulation& p) { return p.sim->control_every(); },
                             "Physics steps per control update (from control.rate_hz): a controller given to run() is\n"
                             "called every control_every x time_step seconds.")
      .def_property_readonly("robots", [](const PySimulation& p) { return RobotNames(p.sim->scenario()); },
                             "The robots' names in scenario order (a robot argument is one of these or its index).")
      .def_property_readonly("tethers", [](const PySimulation& p) { return TetherNames(p.sim->scenario()); },
                             "The tethers' names in scenario order (a tether argument is one of these or its index).")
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
           "Advances n physics steps of time_step seconds, the built-in controllers acting at control.rate_hz.\n"
           "The GIL is released meanwhile. Raises tethersim.InputError for n < 0, tethersim.SimulationFault when\n"
           "a limit breaks (limits.*; the simulation stays at the step that broke it), RuntimeError when another\n"
           "thread is inside this Simulation.")
      .def("state", [](PySimulation& p) {
             const InUse in_use(p);
             return State(*p.sim);
           },
           state_doc.c_str())
      .def("row", [](PySimulation& p) {
             const InUse in_use(p);
             std::vector<double> row;
             p.sim->Sample(&row);
             py::dict d;
             for (std::size_t i = 0; i < row.size(); ++i) d[py::str(p.sim->columns()[i])] = row[i];
             return d;
           }, "The current timeseries.csv row as a new dict of column name to float, the columns and units as\n"
              "the CLI writes them (world frame, SI; the column names carry their units, e.g. block_x_m,\n"
              "tether1_tension_N). Raises RuntimeError when another thread is inside this Simulation.")
      .def("set_wheel_speeds", [](PySimulation& p, const py::object& robot, double left, double right) {
             const InUse in_use(p);
             const int i = IndexOf(RobotNames(p.sim->scenario()), robot, "robot");
             Finite(left, "set_wheel_speeds", "left");
             Finite(right, "set_wheel_speeds", "right");
             Command(p, "set_wheel_speeds", [&] { p.sim->CommandWheelSpeeds(i, left, right); });
           }, py::arg("robot"), py::arg("left"), py::arg("right"),
           "Sets a robot's (name or index) wheel speed targets [rad/s], left and right sides, forward positive,\n"
           "clamped to the robot model's limits and held until replaced; takes the robot off its built-in\n"
           "tracker. Raises KeyError for an unknown robot name,\n"
           "IndexError for an index out of range, TypeError for neither a str nor an int, tethersim.InputError\n"
           "for an argument that is not finite.")
      .def("set_wheel_torques", [](PySimulation& p, const py::object& robot, double left, double right) {
             const InUse in_use(p);
             const int i = IndexOf(RobotNames(p.sim->scenario()), robot, "robot");
             Finite(left, "set_wheel_torques", "left");
             Finite(right, "set_wheel_torques", "right");
             Command(p, "set_wheel_torques", [&] { p.sim->CommandWheelTorques(i, left, right); });
           }, py::arg("robot"), py::arg("left"), py::arg("right"),
           "Sets a robot's (name or index) wheel motor torques [N m], left and right sides, forward positive,\n"
           "clamped to the robot model's limits and held until replaced; takes the robot off its built-in\n"
           "tracker. Raises KeyError for an unknown robot name,\n"
           "IndexError for an index out of range, TypeError for neither a str nor an int, tethersim.InputError\n"
           "for an argument that is not finite.")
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
           "Sets the desired tension [N] a tether's built-in tracker follows, in place of the grasp controller's,\n"
           "held until replaced; the robot stays on its tracker. tether_or_robot is a tether's name or index, or a\n"
           "robot's name (a robot carrying a winch names the winch's tether). Raises KeyError for an unknown name,\n"
           "IndexError for an index out of range, tethersim.InputError for a tension not finite or below 0, a robot\n"
           "holding no controlled tether, or a scenario without control.")
      .def("use_builtin", [](PySimulation& p, const py::object& robot, bool on) {
             const InUse in_use(p);
             const int i = IndexOf(RobotNames(p.sim->scenario()), robot, "robot");
             p.sim->UseBuiltin(i, on);
             if (!on) Note(p, "commands from Python");
           }, py::arg("robot"), py::arg("on") = true,
           "on=True: puts a robot (name or index) back on its built-in tracker with the grasp controller's tension\n"
           "(without control: the scenario's drive); on=False: takes it off, its wheels then held at the last\n"
           "command until a set_wheel_* call. Raises KeyError for an unknown name, IndexError for an index out of\n"
           "range, TypeError for neither a str nor an int.")
      .def("uses_builtin", [](const PySimulation& p, const py::object& robot) {
             return p.sim->UsesBuiltin(IndexOf(RobotNames(p.sim->scenario()), robot, "robot"));
           }, py::arg("robot"),
           "Whether a robot (name or index) is driven by its built-in tracker (False after a set_wheel_* call or\n"
           "use_builtin(robot, False)). Raises KeyError for an unknown name, IndexError for an index out of\n"
           "range, TypeError for neither a str nor an int.")
      .def("set_far_end_force", [](PySimulation& p, const py::object& tether, const std::vector<double>& f) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             const Eigen::Vector3d force = Point3(f, "set_far_end_force", "force");
             Command(p, "set_far_end_force", [&] { p.sim->world().CommandFarEndForce(i, force); });
           }, py::arg("tether"), py::arg("force"),
           "Sets a force end's force [N], (fx, fy, fz) in the world frame, from the next step on (no ramp),\n"
           "held until replaced. Raises KeyError for an unknown tether name, IndexError for an index\n"
           "out of range, tethersim.InputError for an argument that is not finite or an end that does not take it.")
      .def("set_far_end_position", [](PySimulation& p, const py::object& tether, const std::vector<double>& x) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             const Eigen::Vector3d point = Point3(x, "set_far_end_position", "position");
             Command(p, "set_far_end_position", [&] { p.sim->world().CommandFarEndPoint(i, point); });
           }, py::arg("tether"), py::arg("position"),
           "Moves a fixed or path end's anchor to (x, y, z) [m] in the world frame from the next step on, held\n"
           "there (a path is no longer followed); move it in small steps, a jump tears the tether.\n"
           "Raises KeyError for an unknown tether name, IndexError for an index\n"
           "out of range, tethersim.InputError for an argument that is not finite or an end that does not take it.")
      .def("set_winch_torque", [](PySimulation& p, const py::object& tether, double torque) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             Finite(torque, "set_winch_torque", "torque");
             Command(p, "set_winch_torque", [&] { p.sim->CommandWinchTorque(i, torque); });
           }, py::arg("tether"), py::arg("torque"),
           "Sets a winch end's motor torque [N m], reel-in positive, clamped to its limits, from the next step on\n"
           "and held until replaced; the winch leaves its built-in tracker until set_desired_tension for its\n"
           "tether. Raises KeyError for an unknown tether name, IndexError for an index\n"
           "out of range, tethersim.InputError for an argument that is not finite or an end that does not take it.")
      .def("set_winch_speed", [](PySimulation& p, const py::object& tether, double speed) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             Finite(speed, "set_winch_speed", "speed");
             Command(p, "set_winch_speed", [&] { p.sim->CommandWinchSpeed(i, speed); });
           }, py::arg("tether"), py::arg("speed"),
           "Sets a winch end's drum speed [rad/s], reel-in positive, held with up to its torque limit from the next\n"
           "step on; the winch leaves its built-in tracker until set_desired_tension for its tether.\n"
           "Raises KeyError for an unknown tether name, IndexError for an index\n"
           "out of range, tethersim.InputError for an argument that is not finite or an end that does not take it.")
      .def("set_winch_brake", [](PySimulation& p, const py::object& tether, bool on) {
             const InUse in_use(p);
             const int i = IndexOf(TetherNames(p.sim->scenario()), tether, "tether");
             Command(p, "set_winch_brake", [&] { p.sim->world().CommandWinchBrake(i, on); });
           }, py::arg("tether"), py::arg("on"),
           "Puts a winch end's brake on (the drum held) or off, from the next step on. Raises KeyError for an\n"
           "unknown tether name, IndexError for an index out of range, tethersim.InputError for a tether without\n"
           "a winch.")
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
           "Runs to the simulated time until [s] (None: the scenario's duration_s), or until the block has settled\n"
           "(control.stop_after_settled_s). With out (a folder path), writes the CLI's files there\n"
           "(timeseries.csv, summary.json, scene.json, resolved_scenario.yaml; timeseries.partial.csv on a\n"
           "fault). controller(sim) is called every control_every steps after the built-in controllers and\n"
           "before the physics step (or controller(time, state) if it takes two positional arguments without\n"
           "defaults; state as state() gives it). Returns a new dict: 'complete' (bool), 'steps' (int),\n"
           "'simulated_s' [s], 'wall_s' [s], 'real_time_factor'; with control also 'converged' (bool),\n"
           "'settle_time_s' [s] (None if never settled), 'final_angle_error_rad' [rad], 'final_x_error_m' [m],\n"
           "'final_yaw_error_rad' [rad] and 'final_position_error_m' (2,) [m], world x and y. Raises TypeError or\n"
           "tethersim.InputError for a bad until or out, tethersim.SimulationFault (after writing the folder) when\n"
           "a limit breaks, RuntimeError when another thread is inside this Simulation; an exception the\n"
           "controller raises stops the run and propagates.");
}
