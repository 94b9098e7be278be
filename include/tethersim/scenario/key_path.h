// The grammar of a key path written by a user: `--set`, a sweep's keys,
// Python's Scenario[key].
#pragma once

#include <string>

namespace tethersim {

// What is wrong with a key path, or "" if nothing. Parts are joined by single
// dots; each part is a name ([A-Za-z_][A-Za-z0-9_]*) followed by any number
// of [index] groups, or a bare index; an index is 1 to 9 digits. So
// block.mass_kg, tethers[1].length_m and tethers.1.length_m; not
// block..mass_kg, .block.mass_kg or block.mass_kg. (the message names the
// character where it goes wrong).
std::string KeyPathProblem(const std::string& dotted);

}  // namespace tethersim
