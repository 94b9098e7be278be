#include "tethersim/scenario/schema.h"

#include <limits>
#include <sstream>

#include "tethersim/scenario/scenario_fields.h"
#include "scenario/yaml_layers.h"

namespace tethersim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Collects the declared keys in order, list items as "robots[].x_m", and
// resolves a "config" fallback to the key's own path in config/.
class SchemaCollector : public FieldVisitor {
 public:
  std::vector<KeyInfo> keys;

  void Number(const Field& f, double&) override { Add(f); }
  void Integer(const Field& f, int&) override { Add(f); }
  void Unsigned(const Field& f, std::uint64_t&) override { Add(f); }
  void Bool(const Field& f, bool&) override { Add(f); }
  void String(const Field& f, std::string&) override { Add(f); }
  void Choice(const Field& f, int&) override { Add(f); }
  void Vec3(const Field& f, Eigen::Vector3d&) override { Add(f); }
  void Waypoints(const Field& f, std::vector<Waypoint>&) override { Add(f); }
  void List(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& item) override {
    Add(f);
    const std::string outer = prefix_;
    prefix_ = outer + f.info.path + "[].";
    item(0);
    prefix_ = outer;
    size = 0;
  }

 private:
  void Add(const Field& f) {
    KeyInfo k = f.info;
    k.path = prefix_ + k.path;
    if (k.fallback == "config") k.fallback = "config:" + k.path;
    keys.push_back(std::move(k));
  }
  std::string prefix_;
};

std::vector<KeyInfo> BuildSchema() {
  SchemaCollector c;
  Scenario s{};
  VisitScenario(c, s);
  return std::move(c.keys);
}

// The type column of the Markdown table: the choices or the value's shape
// where they say more than the kind's name.
std::string KindName(const KeyInfo& k) {
  switch (k.kind) {
    case ValueKind::kChoice: {
      std::string s;
      for (const auto& c : k.choices) s += (s.empty() ? "" : " \\| ") + c;
      return s;
    }
    case ValueKind::kVec3: return "[x, y, z]";
    case ValueKind::kWaypoints: return "[[t, x, y, z], ...]";
    default: return ToString(k.kind);
  }
}

std::string RangeText(const KeyInfo& k) {
  if (k.kind != ValueKind::kNumber && k.kind != ValueKind::kInteger) return "";
  std::ostringstream os;
  os.precision(10);
  const bool has_min = k.min > -1e299, has_max = k.max < 1e299 && k.max != kInf;
  if (has_min && has_max) {
    os << (k.min_open ? "(" : "[") << k.min << ", " << k.max << (k.max_open ? ")" : "]");
  } else if (has_min) {
    os << (k.min_open ? "> " : ">= ") << k.min;
  } else if (has_max) {
    os << "<= " << k.max;
  }
  return os.str();
}

}  // namespace

const char* ToString(ValueKind k) {
  switch (k) {
    case ValueKind::kNumber: return "number";
    case ValueKind::kInteger: return "integer";
    case ValueKind::kBool: return "bool";
    case ValueKind::kString: return "string";
    case ValueKind::kChoice: return "choice";
    case ValueKind::kVec3: return "vec3";
    case ValueKind::kWaypoints: return "waypoints";
    case ValueKind::kList: return "list";
  }
  return "?";
}

const std::vector<KeyInfo>& Schema() {
  static const std::vector<KeyInfo> schema = BuildSchema();
  return schema;
}

const KeyInfo* FindKey(const std::string& pattern_path) {
  for (const KeyInfo& k : Schema())
    if (k.path == pattern_path) return &k;
  return nullptr;
}

bool IsKnownPath(const std::string& pattern_path) {
  for (const KeyInfo& k : Schema()) {
    if (k.path == pattern_path) return true;
    if (k.path.size() > pattern_path.size() && k.path.compare(0, pattern_path.size(), pattern_path) == 0 &&
        (k.path[pattern_path.size()] == '.' || k.path[pattern_path.size()] == '['))
      return true;
  }
  return false;
}

std::string SchemaMarkdown() {
  std::ostringstream os;
  os << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyInfo& k : Schema()) {
    std::string def;
    if (k.fallback.rfind("config:", 0) == 0) {
      def = ConfigDefaultText(k.fallback.substr(7));
      if (k.fallback.substr(7) != k.path) def += " (from `" + k.fallback.substr(7) + "`)";
    } else if (k.fallback.rfind("=", 0) == 0) {
      def = k.fallback.substr(1);
    } else if (k.fallback == "required") {
      def = "required";
    } else {
      def = "none";
    }
    os << "| `" << k.path << "` | " << KindName(k) << " | " << k.unit << " | " << def << " | "
       << RangeText(k) << " | " << k.description << " |\n";
  }
  return os.str();
}

}  // namespace tethersim
