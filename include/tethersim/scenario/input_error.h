// The one error type for bad input: a message that names where and what.
#pragma once

#include <stdexcept>
#include <string>

namespace tethersim {

// Where a value came from: a file with a 1-based line and column (0 = unknown),
// or a command-line override such as "--set block.mass_kg=-1".
struct Origin {
  std::string source;
  int line = 0;
  int column = 0;
  std::string ToString() const;  // "file:line:col", "file", or the --set text
};

// Thrown for any input the user must fix. what() is one line:
// "<origin>: <key>: <problem>".
class InputError : public std::runtime_error {
 public:
  InputError(const Origin& origin, const std::string& key, const std::string& problem);
};

}  // namespace tethersim
