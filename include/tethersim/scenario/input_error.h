// The one error type for bad input: a message that names where and what.
#pragma once

#include <cstddef>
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
// "<origin>: <key>: <problem>", each part passed through ShowValue.
class InputError : public std::runtime_error {
 public:
  InputError(const Origin& origin, const std::string& key, const std::string& problem);
};

// Text from the user made safe to print in a one-line message: control bytes
// and bytes that are not UTF-8 escaped (\n, \t, \x1b), and text longer than
// max_chars cut to its start followed by "... (N bytes)". Every message that
// echoes input uses it.
std::string ShowValue(const std::string& text, std::size_t max_chars = 80);

// The length of the longest prefix of text that is valid UTF-8 (text.size()
// if all of it is).
std::size_t Utf8PrefixLength(const std::string& text);

}  // namespace tethersim
