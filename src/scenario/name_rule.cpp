#include "tethersim/scenario/name_rule.h"

#include "tethersim/scenario/input_error.h"

namespace tethersim {
namespace {

constexpr std::size_t kMaxName = 64;

bool Alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }
bool Allowed(char c) { return Alnum(c) || c == '_' || c == '-' || c == '.'; }

}  // namespace

std::string NameProblem(const std::string& name) {
  bool ok = !name.empty() && name.size() <= kMaxName && Alnum(name[0]) && name.find("..") == std::string::npos;
  for (char c : name) ok = ok && Allowed(c);
  if (ok) return "";
  return std::string("must be a name of ") + kNameRule + " (got '" + ShowValue(name, 60) + "')";
}

std::string NameFrom(const std::string& text) {
  std::string s;
  for (char c : text) {
    if (s.size() == kMaxName) break;
    if (s.empty() && !Alnum(c)) continue;
    s.push_back(!Allowed(c) || (c == '.' && s.back() == '.') ? '_' : c);
  }
  return s.empty() ? "unnamed" : s;
}

}  // namespace tethersim
