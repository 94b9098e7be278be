// What built this tethersim: its version, the git commit of its sources (when
// built from a checkout; "+" when they had uncommitted changes), Bullet's
// version and precision, the two simplex codes' versions, and the compiler. Printed by `tethersim --version`
// and recorded in every summary.json.
#pragma once

#include <string>

namespace tethersim {

struct BuildInfo {
  std::string version;           // tethersim's, from CMakeLists.txt
  std::string commit;            // "" outside a git checkout
  std::string bullet_version;
  std::string bullet_precision;  // "double" or "single"
  std::string compiler;
  std::string glpk_version;
  std::string clp_version;
};

const BuildInfo& GetBuildInfo();

// One line: "tethersim 0.1.0 (commit abc..., Bullet 3.24 double, GCC 12.2.0)".
std::string VersionLine();

}  // namespace tethersim
