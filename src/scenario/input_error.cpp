#include "tethersim/scenario/input_error.h"

namespace tethersim {

std::string Origin::ToString() const {
  std::string s = source;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  return s;
}

namespace {
std::string Compose(const Origin& origin, const std::string& key, const std::string& problem) {
  std::string msg;
  for (const std::string& part : {origin.ToString(), key, problem}) {
    if (part.empty()) continue;
    if (!msg.empty()) msg.append(": ");
    msg.append(part);
  }
  for (char& c : msg)
    if (c == '\n' || c == '\r') c = ' ';
  return msg;
}
}  // namespace

InputError::InputError(const Origin& origin, const std::string& key, const std::string& problem)
    : std::runtime_error(Compose(origin, key, problem)) {}

}  // namespace tethersim
