// The one rule for names that end up in paths and CSV headers: scenario,
// sweep, robot and tether names, and run ids.
#pragma once

#include <string>

namespace tethersim {

// The documented character set: 1 to 64 of ASCII letters, digits, '_', '-'
// and '.', starting with a letter or a digit, with no "..". So a name is one
// path component and one CSV field as it stands.
constexpr const char* kNameRule =
    "1 to 64 of the letters A-Z a-z, digits, '_', '-', '.', starting with a letter or digit, no '..'";

// What is wrong with name under the rule, as "must be ..." text; "" if it is
// a valid name.
std::string NameProblem(const std::string& name);

// A valid name made from text that is not one (a file's stem): every other
// byte replaced by '_', cut to 64, "unnamed" if nothing is left.
std::string NameFrom(const std::string& text);

}  // namespace tethersim
