#include "tethersim/scenario/resolved_scenario.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <sstream>

#include "tethersim/scenario/scenario_fields.h"
#include "scenario/yaml_layers.h"

namespace tethersim {
namespace {

// The shortest text that reads back as the same double.
std::string Exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Text for a comment line: line breaks become spaces.
std::string OneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string Quoted(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

// [a, b, ...] in flow style.
std::string Flow(std::initializer_list<double> values) {
  std::string s("[");
  for (double v : values) {
    if (s.size() > 1) s += ", ";
    s += Exact(v);
  }
  s += "]";
  return s;
}

// Writes block-style YAML: a key's dotted path opens the sections it needs,
// closing those of the previous key; a list item starts with "- ".
class YamlWriter : public FieldVisitor {
 public:
  std::ostringstream out;

  void Number(const Field& f, double& v) override { Line(f, Exact(v)); }
  void Integer(const Field& f, int& v) override { Line(f, std::to_string(v)); }
  void Unsigned(const Field& f, std::uint64_t& v) override { Line(f, std::to_string(v)); }
  void Bool(const Field& f, bool& v) override { Line(f, v ? "true" : "false"); }
  void String(const Field& f, std::string& v) override { Line(f, Quoted(v)); }
  void Choice(const Field& f, int& index) override { Line(f, f.info.choices[static_cast<std::size_t>(index)]); }
  void Vec3(const Field& f, Eigen::Vector3d& v) override { Line(f, Flow({v.x(), v.y(), v.z()})); }
  void Waypoints(const Field& f, std::vector<Waypoint>& v) override {
    std::string s("[");
    for (const Waypoint& w : v) {
      if (s.size() > 1) s += ", ";
      s += Flow({w.t_s, w.p_m.x(), w.p_m.y(), w.p_m.z()});
    }
    s += "]";
    Line(f, s);
  }
  void List(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& item) override {
    if (!f.active) return;
    if (size == 0) {
      Line(f, "[]");
      return;
    }
    Line(f, "");
    const int outer = indent_;
    indent_ = outer + 2 * static_cast<int>(SplitPath(f.info.path).size()) + 2;
    const std::vector<std::string> outer_open = open_;
    for (std::size_t i = 0; i < size; ++i) {
      open_.clear();
      dash_ = true;
      item(i);
    }
    indent_ = outer;
    open_ = outer_open;
  }

 private:
  void Line(const Field& f, const std::string& value) {
    if (!f.active) return;
    std::vector<std::string> parts = SplitPath(f.info.path);
    const std::string key = parts.back();
    parts.pop_back();
    std::size_t same = 0;
    while (same < parts.size() && same < open_.size() && parts[same] == open_[same]) ++same;
    open_.resize(same);
    for (std::size_t d = same; d < parts.size(); ++d) {
      Emit(static_cast<int>(d), parts[d] + ":");
      open_.push_back(parts[d]);
    }
    std::string text = key + ":";
    if (!value.empty()) text += " " + value;
    if (!f.info.unit.empty()) text += "  # " + f.info.unit;
    Emit(static_cast<int>(parts.size()), text);
  }

  void Emit(int depth, const std::string& text) {
    const int indent = indent_ + 2 * depth;
    if (dash_) {
      out << std::string(static_cast<std::size_t>(indent - 2), ' ') << "- " << text << "\n";
      dash_ = false;
    } else {
      out << std::string(static_cast<std::size_t>(indent), ' ') << text << "\n";
    }
  }

  int indent_ = 0;                  // columns of the current list item's keys
  std::vector<std::string> open_;   // sections open inside the current item
  bool dash_ = false;
};

}  // namespace

std::string ResolvedScenarioYaml(const Scenario& s, const std::string& outside) {
  YamlWriter w;
  w.out << "# The resolved scenario of a run of " << OneLine(s.source)
        << ": every key with the value the run used\n# (config/ defaults, the scenario file and the overrides applied); ";
  if (outside.empty()) {
    w.out << "`tethersim run` on this file repeats the run.\n";
  } else {
    w.out << "the run was also driven from outside\n# (" << OneLine(outside)
          << "), which this file does not hold: `tethersim run` on it repeats the scenario, not the run.\n";
  }
  Scenario copy = s;
  VisitScenario(w, copy);
  return w.out.str();
}

}  // namespace tethersim
