#include "tethersim/scenario/embedded_config.h"

#include <map>
#include <stdexcept>

namespace tethersim {

const std::map<std::string, std::string_view>& EmbeddedFiles();  // generated

std::string_view EmbeddedFile(const std::string& path) {
  const auto& files = EmbeddedFiles();
  auto it = files.find(path);
  if (it == files.end()) throw std::out_of_range("no embedded file " + path);
  return it->second;
}

const std::vector<std::string>& ConfigFiles() {
  static const std::vector<std::string> files = {
      "config/world.yaml", "config/solver.yaml", "config/block.yaml", "config/tether.yaml",
      "config/robot.yaml", "config/control.yaml", "config/run.yaml", "config/plan.yaml"};
  return files;
}

}  // namespace tethersim
