#include "tethersim/math/convex_hull_xy.h"

#include <algorithm>
#include <numeric>

namespace tethersim {

std::vector<std::size_t> ConvexHullXY(const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Vector3d &p = points[a], &q = points[b];
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  if (order.size() < 3) return order;
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Eigen::Vector3d &O = points[o], &A = points[a], &B = points[b];
    return (A.x() - O.x()) * (B.y() - O.y()) - (A.y() - O.y()) * (B.x() - O.x());
  };
  std::vector<std::size_t> h(2 * order.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], order[i]) <= 0) --k;
    h[k++] = order[i];
  }
  for (std::size_t i = order.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && turn(h[k - 2], h[k - 1], order[i - 1]) <= 0) --k;
    h[k++] = order[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace tethersim
