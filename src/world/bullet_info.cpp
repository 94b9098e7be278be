#include "tethersim/world/bullet_info.h"

#include <LinearMath/btScalar.h>

namespace tethersim {

std::string BulletVersion() {
  const int v = btGetVersion();
  return std::to_string(v / 100) + "." + (v % 100 < 10 ? "0" : "") + std::to_string(v % 100);
}

std::string BulletPrecision() {
#ifdef BT_USE_DOUBLE_PRECISION
  return "double";
#else
  return "single";
#endif
}

}  // namespace tethersim
