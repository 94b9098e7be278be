// The convex hull of points seen from above: their x-y coordinates only.
// Pure Eigen.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tethersim {

// Indices of the hull's corners, counter-clockwise seen from +z, starting at
// the point of least x (then least y); points on an edge are left out
// (Andrew's monotone chain). Fewer than 3 corners when the points are on a line.
std::vector<std::size_t> ConvexHullXY(const std::vector<Eigen::Vector3d>& points);

}  // namespace tethersim
