#include "tethersim/scenario/key_path.h"

#include <algorithm>
#include <cctype>

namespace tethersim {

std::string KeyPathProblem(const std::string& dotted) {
  if (dotted.empty()) return "an empty key path";
  auto name_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; };
  auto name_char = [&](char c) { return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) != 0; };
  auto digits = [](const std::string& s, std::size_t a, std::size_t b) {
    return b > a && b - a < 10 && std::all_of(s.begin() + static_cast<long>(a), s.begin() + static_cast<long>(b),
                                              [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string at = " at character ";
  std::size_t i = 0;
  while (true) {
    const std::size_t part = i;
    if (i == dotted.size() || dotted[i] == '.')
      return part == 0 ? "a key path must not start with a dot"
                       : (i == dotted.size() ? "a key path must not end with a dot" : "an empty part between two dots" + at + std::to_string(i + 1));
    if (name_start(dotted[i])) {
      while (i < dotted.size() && name_char(dotted[i])) ++i;
      while (i < dotted.size() && dotted[i] == '[') {
        const std::size_t close = dotted.find(']', i);
        if (close == std::string::npos) return "'[' is not closed" + at + std::to_string(i + 1);
        if (!digits(dotted, i + 1, close)) return "a list index is 1 to 9 digits, in [ ]" + at + std::to_string(i + 1);
        i = close + 1;
      }
    } else if (dotted[i] >= '0' && dotted[i] <= '9') {
      while (i < dotted.size() && dotted[i] >= '0' && dotted[i] <= '9') ++i;
      if (!digits(dotted, part, i)) return "a list index is 1 to 9 digits" + at + std::to_string(part + 1);
    } else {
      return std::string("a part of a key path is a name of letters, digits and '_' or a list index") + at +
             std::to_string(i + 1);
    }
    if (i == dotted.size()) return "";
    if (dotted[i] != '.')
      return "a part of a key path is a name of letters, digits and '_' or a list index" + at + std::to_string(i + 1);
    ++i;
  }
}

}  // namespace tethersim
