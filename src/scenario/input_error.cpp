#include "tethersim/scenario/input_error.h"

namespace tethersim {

std::string Origin::ToString() const {
  if (line <= 0) return source;
  std::string s = source + ":" + std::to_string(line);
  if (column > 0) s += ":" + std::to_string(column);
  return s;
}

namespace {
std::string Compose(const Origin& origin, const std::string& key, const std::string& problem) {
  std::string msg = origin.ToString();
  if (!key.empty()) msg += (msg.empty() ? "" : ": ") + key;
  msg += (msg.empty() ? "" : ": ") + problem;
  for (char& c : msg)
    if (c == '\n' || c == '\r') c = ' ';
  return msg;
}
}  // namespace

InputError::InputError(const Origin& origin, const std::string& key, const std::string& problem)
    : std::runtime_error(Compose(origin, key, problem)) {}

}  // namespace tethersim
