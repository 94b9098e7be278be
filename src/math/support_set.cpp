#include "tethersim/math/support_set.h"

#include <cmath>

namespace tethersim {

SupportSet ClassifySupport(const std::vector<Eigen::Vector3d>& points_W, double merge_m) {
  SupportSet s;
  std::vector<Eigen::Vector3d> pts;
  for (const Eigen::Vector3d& p : points_W) {
    bool merged = false;
    for (const Eigen::Vector3d& q : pts) merged = merged || (p - q).norm() < merge_m;
    if (!merged) pts.push_back(p);
  }
  if (pts.empty()) return s;
  if (pts.size() == 1) {
    s.type = SupportType::kVertex;
    s.p_W = pts;
    s.centroid_W = pts[0];
    return s;
  }
  std::size_t ia = 0, ib = 1;
  double far = -1.0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      if ((pts[i] - pts[j]).norm() > far) {
        far = (pts[i] - pts[j]).norm();
        ia = i;
        ib = j;
      }
  // Order the ends deterministically (lower x, then lower y, first).
  if (pts[ib].x() < pts[ia].x() - 1e-12 || (std::abs(pts[ib].x() - pts[ia].x()) <= 1e-12 && pts[ib].y() < pts[ia].y()))
    std::swap(ia, ib);
  const Eigen::Vector3d a = pts[ia], u = (pts[ib] - pts[ia]).normalized();
  bool line = true;
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector3d d = p - a;
    line = line && (d - d.dot(u) * u).norm() < merge_m;
  }
  if (line) {
    s.type = SupportType::kEdge;
    s.p_W = {pts[ia], pts[ib]};
    s.axis_W = u;
    s.centroid_W = 0.5 * (pts[ia] + pts[ib]);
    return s;
  }
  s.type = SupportType::kFace;
  s.p_W = pts;
  for (const Eigen::Vector3d& p : pts) s.centroid_W += p;
  s.centroid_W /= static_cast<double>(pts.size());
  return s;
}

const char* ToString(SupportType t) {
  switch (t) {
    case SupportType::kNone: return "none";
    case SupportType::kVertex: return "vertex";
    case SupportType::kEdge: return "edge";
    case SupportType::kFace: return "face";
  }
  return "?";
}

}  // namespace tethersim
