#include "tethersim/app/build_info.h"

#include "tethersim/math/linear_programme.h"
#include "tethersim/world/bullet_info.h"
#include "tethersim_git_commit.h"

namespace tethersim {

namespace {

std::string Compiler() {
#if defined(__clang__)
  return std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("GCC ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

}  // namespace

const BuildInfo& GetBuildInfo() {
  static const BuildInfo info{TETHERSIM_VERSION, TETHERSIM_GIT_COMMIT, BulletVersion(), BulletPrecision(), Compiler(),
                              LpSolverVersion(LpSolver::kGlpk), LpSolverVersion(LpSolver::kClp)};
  return info;
}

std::string VersionLine() {
  const BuildInfo& b = GetBuildInfo();
  return "tethersim " + b.version + " (commit " + (b.commit.empty() ? std::string("unknown") : b.commit) + ", Bullet " +
         b.bullet_version + " " + b.bullet_precision + " precision, GLPK " + b.glpk_version + ", CLP " + b.clp_version + ", " +
         b.compiler + ")";
}

}  // namespace tethersim
