// Candidate attachment points on the object's surface (SurfacePoints_B,
// control/attachment_planner.h): a grid on each planar face of the object's
// convex parts, without the faces between parts, thinned to half the
// spacing. Body frame B (origin at the centre of mass); metres.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "control/planner_geometry.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/math/polyhedron.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace {

using planning::InParts;

Eigen::Vector3d Normal(const Polyhedron& p, const Eigen::Vector3i& t) {
  const Eigen::Vector3d& a = p.vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = p.vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = p.vertices[static_cast<std::size_t>(t[2])];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
}

bool InTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& n) {
  const double tol = 1e-9;
  return (b - a).cross(p - a).dot(n) >= -tol && (c - b).cross(p - b).dot(n) >= -tol &&
         (a - c).cross(p - c).dot(n) >= -tol;
}

// The grid points of one planar face (its triangles share normal n): axes
// along its longest boundary edge and across it, steps of at most spacing_m
// that reach its ends exactly.
void FaceGrid(const Polyhedron& part, const std::vector<std::size_t>& face, const Eigen::Vector3d& n, double spacing_m,
              std::vector<Eigen::Vector3d>* out) {
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t t : face)
    for (int k = 0; k < 3; ++k) {
      const int a = part.triangles[t][k], b = part.triangles[t][(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double longest = 0.0;
  for (const auto& [e, count] : edges) {
    if (count != 1) continue;
    const Eigen::Vector3d d = part.vertices[static_cast<std::size_t>(e.second)] - part.vertices[static_cast<std::size_t>(e.first)];
    if (d.norm() > longest + 1e-12) {
      longest = d.norm();
      u = d.normalized();
    }
  }
  if (longest <= 0.0) return;
  const Eigen::Vector3d v = n.cross(u);
  const Eigen::Vector3d o = part.vertices[static_cast<std::size_t>(part.triangles[face.front()][0])];
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  for (std::size_t t : face)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = part.vertices[static_cast<std::size_t>(part.triangles[t][k])] - o;
      u0 = std::min(u0, d.dot(u));
      u1 = std::max(u1, d.dot(u));
      v0 = std::min(v0, d.dot(v));
      v1 = std::max(v1, d.dot(v));
    }
  const int nu = std::max(1, static_cast<int>(std::ceil((u1 - u0) / spacing_m - 1e-9)));
  const int nv = std::max(1, static_cast<int>(std::ceil((v1 - v0) / spacing_m - 1e-9)));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Eigen::Vector3d p = o + (u0 + (u1 - u0) * i / nu) * u + (v0 + (v1 - v0) * j / nv) * v;
      for (std::size_t t : face) {
        const Eigen::Vector3i& tri = part.triangles[t];
        if (InTriangle(p, part.vertices[static_cast<std::size_t>(tri[0])], part.vertices[static_cast<std::size_t>(tri[1])],
                       part.vertices[static_cast<std::size_t>(tri[2])], n)) {
          out->push_back(p);
          break;
        }
      }
    }
}

}  // namespace

std::vector<Eigen::Vector3d> SurfacePoints_B(const BlockConfig& b, double spacing_m) {
  const std::vector<Polyhedron> parts = ObjectParts_B(b);
  std::vector<Eigen::Vector3d> grid;
  for (const Polyhedron& part : parts) {
    // Triangles grouped into planar faces by their normal (convex parts).
    std::vector<bool> used(part.triangles.size(), false);
    for (std::size_t t = 0; t < part.triangles.size(); ++t) {
      if (used[t]) continue;
      const Eigen::Vector3d n = Normal(part, part.triangles[t]);
      if (n.isZero()) continue;
      std::vector<std::size_t> face;
      for (std::size_t u = t; u < part.triangles.size(); ++u)
        if (!used[u] && Normal(part, part.triangles[u]).dot(n) > 1.0 - 1e-9) {
          used[u] = true;
          face.push_back(u);
        }
      std::vector<Eigen::Vector3d> pts;
      FaceGrid(part, face, n, spacing_m, &pts);
      for (const Eigen::Vector3d& p : pts)
        if (!InParts(parts, p + 1e-4 * n, 0.0)) grid.push_back(p);
    }
  }
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : grid) {
    bool near = false;
    for (const Eigen::Vector3d& q : kept)
      if ((q - p).norm() < 0.5 * spacing_m) {
        near = true;
        break;
      }
    if (!near) kept.push_back(p);
  }
  return kept;
}

}  // namespace tethersim
