#include "scenario/yaml_layers.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "tethersim/scenario/embedded_config.h"
#include "tethersim/scenario/input_file.h"

namespace tethersim {
namespace {

bool IsIndex(const std::string& s) {
  return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isdigit(c) != 0;
  });
}

Origin MarkOrigin(const std::string& source, const YAML::Mark& mark) {
  Origin o{source, 0, 0};
  if (mark.line >= 0) {
    o.line = mark.line + 1;
    o.column = mark.column + 1;
  }
  return o;
}

// Follows path from node without creating anything.
YAML::Node Walk(const YAML::Node& root, const KeyPath& path) {
  YAML::Node cur = root;
  for (const std::string& comp : path) {
    if (!cur.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& c = cur;
    if (c.IsMap()) {
      const YAML::Node child = c[comp];
      if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
      cur.reset(child);
    } else if (c.IsSequence() && IsIndex(comp)) {
      const std::size_t i = std::stoul(comp);
      if (i >= c.size()) return YAML::Node(YAML::NodeType::Undefined);
      const YAML::Node child = c[i];
      cur.reset(child);
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
  }
  return cur;
}

struct ConfigTree {
  YAML::Node root{YAML::NodeType::Map};
  std::map<std::string, std::string> file_of;  // top-level key -> config file
};

const ConfigTree& Config() {
  static const ConfigTree tree = [] {
    ConfigTree t;
    for (const std::string& f : ConfigFiles()) {
      YAML::Node n = YAML::Load(std::string(EmbeddedFile(f)));
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string key = it->first.as<std::string>();
        t.root[key] = it->second;
        t.file_of[key] = f;
      }
    }
    return t;
  }();
  return tree;
}

Located FromConfig(const KeyPath& path) {
  const ConfigTree& c = Config();
  Located l{Walk(c.root, path), Origin{}};
  auto it = c.file_of.find(path.empty() ? "" : path.front());
  const std::string file = it == c.file_of.end() ? "config" : it->second;
  l.origin = l.node.IsDefined() ? MarkOrigin(file, l.node.Mark()) : Origin{file, 0, 0};
  return l;
}

}  // namespace

std::string DisplayPath(const KeyPath& path) {
  std::string s;
  for (const std::string& comp : path) {
    if (IsIndex(comp)) {
      s += "[" + comp + "]";
    } else {
      s += (s.empty() ? "" : ".") + comp;
    }
  }
  return s;
}

std::string PatternPath(const KeyPath& path) {
  std::string s;
  for (const std::string& comp : path) {
    if (IsIndex(comp)) {
      s += "[]";
    } else {
      s += (s.empty() ? "" : ".") + comp;
    }
  }
  return s;
}

KeyPath SplitPath(const std::string& dotted) {
  KeyPath out;
  std::string cur;
  for (char ch : dotted) {
    if (ch == '.' || ch == '[' || ch == ']') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string ConfigDefaultText(const std::string& dotted) {
  Located l = FromConfig(SplitPath(dotted));
  if (!l.node.IsDefined()) return "(missing)";
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e << l.node;
  return std::string("`") + e.c_str() + "`";
}

namespace {

// The 1-based line at which a second YAML document starts in text, or 0.
// Found from the document markers ("---" and "..." at the start of a line)
// rather than by YAML::LoadAll, which never returns on some malformed input.
int SecondDocumentLine(const std::string& text) {
  bool content = false, ended = false;
  int line = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string l = text.substr(at, end - at);
    at = end + 1;
    ++line;
    auto marker = [&](const char* m) {
      return l.rfind(m, 0) == 0 && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    };
    auto has_content = [](const std::string& t) {
      const std::size_t p = t.find_first_not_of(" \t\r");
      return p != std::string::npos && t[p] != '#';
    };
    if (marker("---")) {
      if (content || ended) return line;
      content = has_content(l.substr(3));
    } else if (marker("...")) {
      ended = true;
    } else if (has_content(l) && l[0] != '%') {
      if (ended) return line;
      content = true;
    }
  }
  return 0;
}

}  // namespace

YAML::Node LoadOneDocument(const std::string& text, const std::string& source, const char* what) {
  CheckYamlCharacters(text, source);
  if (const int line = SecondDocumentLine(text); line > 0)
    throw InputError(Origin{source, line, 1}, "",
                     std::string("holds a second YAML document ('---'); ") + what + " is one document");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(MarkOrigin(source, e.mark), "", "invalid YAML: " + e.msg);
  }
  CheckQuotesClosed(root, text, source);
  return root;
}

void CheckQuotesClosed(const YAML::Node& root, const std::string& text, const std::string& source) {
  std::set<int> seen;  // mark positions visited: an alias is walked once
  std::vector<YAML::Node> todo = {root};
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (!n.IsDefined()) continue;
    const int pos = n.Mark().pos;
    if (pos >= 0 && !seen.insert(pos).second && !n.IsScalar()) continue;
    if (n.IsScalar()) {
      const std::size_t at = static_cast<std::size_t>(pos);
      if (n.Tag() != "!" || pos < 0 || at >= text.size() || (text[at] != '"' && text[at] != '\'')) continue;
      const char q = text[at];
      bool closed = false;
      for (std::size_t i = at + 1; i < text.size(); ++i) {
        if (q == '"' && text[i] == '\\') {
          ++i;
        } else if (text[i] == q) {
          if (q == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
            ++i;
          } else {
            closed = true;
            break;
          }
        }
      }
      if (!closed) throw InputError(MarkOrigin(source, n.Mark()), "", "a quoted string is not closed");
    } else if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) {
        todo.push_back(it->first);
        todo.push_back(it->second);
      }
    } else if (n.IsSequence()) {
      for (auto it = n.begin(); it != n.end(); ++it) todo.push_back(*it);
    }
  }
}

ScenarioSource::ScenarioSource(const std::string& text, const std::string& file) : file_(file) {
  root_ = LoadOneDocument(text, file, "a scenario");
  if (root_.IsNull() || !root_.IsDefined()) root_ = YAML::Node(YAML::NodeType::Map);
  if (!root_.IsMap())
    throw InputError(MarkOrigin(file, root_.Mark()), "", "a scenario must be a map of keys");
}

void ScenarioSource::ApplySet(const std::string& assignment, const std::string& from) {
  const Origin origin{from.empty() ? "--set " + assignment : from, 0, 0};
  if (Utf8PrefixLength(assignment) != assignment.size()) throw InputError(origin, "", "is not UTF-8 text");
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(origin, "", "expected key.path=value");
  const std::string key = assignment.substr(0, eq);
  if (const std::string why = KeyPathProblem(key); !why.empty()) throw InputError(origin, key, why);
  const KeyPath path = SplitPath(key);
  const std::string shown = DisplayPath(path);
  if (path.empty() || !IsKnownPath(PatternPath(path)))
    throw InputError(origin, shown, "unknown key");
  YAML::Node value;
  try {
    value = LoadOneDocument(assignment.substr(eq + 1), "", "a value");
  } catch (const InputError& e) {
    const std::string why = e.what();  // ":line:col: what", the place in the value
    throw InputError(origin, shown, "cannot parse the value: " + (why.rfind(':', 0) == 0 ? "at " + why.substr(1) : why));
  }
  YAML::Node cur = root_;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string& comp = path[i];
    const bool last = i + 1 == path.size();
    const KeyPath prefix(path.begin(), path.begin() + static_cast<long>(i) + 1);
    if (cur.IsSequence()) {
      if (!IsIndex(comp))
        throw InputError(origin, shown, DisplayPath(KeyPath(path.begin(), path.begin() + static_cast<long>(i))) +
                                            " is a list; index it with a number");
      const std::size_t idx = std::stoul(comp);
      if (idx >= cur.size())
        throw InputError(origin, shown,
                         "index " + comp + " is out of range (the list has " + std::to_string(cur.size()) +
                             " items)");
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
    } else {
      if (IsIndex(comp))
        throw InputError(origin, shown,
                         DisplayPath(KeyPath(path.begin(), path.begin() + static_cast<long>(i))) +
                             " is not a list set by the scenario; --set changes items of an existing list only");
      if (!cur.IsMap()) throw InputError(origin, shown, "cannot set a key inside a value that is not a map");
      if (last) {
        cur[comp] = value;
      } else {
        if (!cur[comp].IsDefined() || cur[comp].IsNull()) {
          const KeyInfo* info = FindKey(PatternPath(prefix));
          cur[comp] = YAML::Node(info && info->kind == ValueKind::kList ? YAML::NodeType::Sequence
                                                                          : YAML::NodeType::Map);
        }
        YAML::Node next = cur[comp];
        cur.reset(next);
      }
    }
  }
  set_origin_[shown] = origin.source;
}

void ScenarioSource::CheckKeys() const { CheckNode(root_, {}); }

void ScenarioSource::CheckNode(const YAML::Node& node, const KeyPath& path) const {
  const std::string pattern = PatternPath(path);
  const KeyInfo* info = path.empty() ? nullptr : FindKey(pattern);
  if (info && info->kind == ValueKind::kString && !node.IsNull() && !node.IsScalar())
    throw InputError(OriginOf(node, path), DisplayPath(path), "must be a string");
  if (info && info->kind != ValueKind::kList) return;  // a leaf: its value is checked when read
  if (info && info->kind == ValueKind::kList) {
    if (node.IsNull()) return;
    if (!node.IsSequence())
      throw InputError(OriginOf(node, path), DisplayPath(path), "must be a list");
    for (std::size_t i = 0; i < node.size(); ++i) {
      KeyPath item = path;
      item.push_back(std::to_string(i));
      if (!node[i].IsMap())
        throw InputError(OriginOf(node[i], item), DisplayPath(item), "each item must be a map of keys");
      CheckNode(node[i], item);
    }
    return;
  }
  if (node.IsNull()) return;
  if (!node.IsMap())
    throw InputError(OriginOf(node, path), DisplayPath(path), "must be a section (a map of keys)");
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar())
      throw InputError(OriginOf(it->first, path), DisplayPath(path), "keys must be plain names");
    const std::string key = it->first.as<std::string>();
    KeyPath child = path;
    child.push_back(key);
    if (!seen.insert(key).second)
      throw InputError(OriginOf(it->first, child), DisplayPath(child), "duplicate key");
    if (key.find_first_of(".[]") != std::string::npos)
      throw InputError(OriginOf(it->first, child), ShowValue(key, 60),
                       "a key in a file is one name; write the path as nested sections");
    if (IsIndex(key) || !IsKnownPath(PatternPath(child)))
      throw InputError(OriginOf(it->first, child), DisplayPath(child), "unknown key");
    CheckNode(it->second, child);
  }
}

Origin ScenarioSource::OriginOf(const YAML::Node& node, const KeyPath& path) const {
  // An override names itself; it may have set this node or a section above it.
  for (std::size_t n = path.size(); n > 0; --n) {
    auto it = set_origin_.find(DisplayPath(KeyPath(path.begin(), path.begin() + static_cast<long>(n))));
    if (it != set_origin_.end()) return Origin{it->second, 0, 0};
  }
  return MarkOrigin(file_, node.Mark());
}

bool ScenarioSource::Overridden(const KeyPath& path) const {
  for (std::size_t n = path.size(); n > 0; --n)
    if (set_origin_.count(DisplayPath(KeyPath(path.begin(), path.begin() + static_cast<long>(n))))) return true;
  return false;
}

Located ScenarioSource::Own(const KeyPath& path) const {
  Located l{Walk(root_, path), Origin{}};
  if (l.node.IsDefined()) {
    l.origin = OriginOf(l.node, path);
  } else {
    // Name the nearest enclosing node that exists, for "is required" errors.
    KeyPath p = path;
    while (!p.empty()) {
      p.pop_back();
      const YAML::Node n = Walk(root_, p);
      if (n.IsDefined()) {
        l.origin = OriginOf(n, p);
        return l;
      }
    }
    l.origin = OriginOf(root_, p);
  }
  return l;
}

Located ScenarioSource::Get(const KeyPath& path) const {
  Located own = Own(path);
  if (own.node.IsDefined()) return own;
  const KeyInfo* info = FindKey(PatternPath(path));
  if (!info) throw std::logic_error("scenario key missing from the schema: " + DisplayPath(path));
  const std::string& fb = info->fallback;
  if (fb.rfind("config:", 0) == 0) {
    // A key that falls back to another key (robots[].tracker.* to
    // control.tracker.*) sees that key as the scenario sets it, then config/.
    const KeyPath other = SplitPath(fb.substr(7));
    if (other != path) {
      Located mine = Own(other);
      if (mine.node.IsDefined()) return mine;
    }
    Located c = FromConfig(other);
    if (!c.node.IsDefined()) throw std::logic_error("config/ lacks the default for " + fb.substr(7));
    return c;
  }
  if (fb.rfind("=", 0) == 0) return Located{YAML::Load(fb.substr(1)), Origin{"default", 0, 0}};
  if (fb == "required") throw InputError(own.origin, DisplayPath(path), "is required");
  return Located{YAML::Node(YAML::NodeType::Undefined), own.origin};
}

}  // namespace tethersim
