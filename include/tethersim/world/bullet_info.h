// The physics library tethersim is built against, for provenance
// (`tethersim --version`, summary.json).
#pragma once

#include <string>

namespace tethersim {

std::string BulletVersion();    // e.g. "3.24"
std::string BulletPrecision();  // "double" or "single"

}  // namespace tethersim
