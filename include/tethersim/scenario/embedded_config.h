// The files of config/ and scenarios/default.yaml, compiled into the binary.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tethersim {

// The text of an embedded file by its path in the source tree, e.g.
// "config/block.yaml". Throws std::out_of_range for an unknown path.
std::string_view EmbeddedFile(const std::string& path);
// The embedded config/*.yaml paths, in the order they are layered.
const std::vector<std::string>& ConfigFiles();
inline constexpr const char* kDefaultScenarioPath = "scenarios/default.yaml";

}  // namespace tethersim
