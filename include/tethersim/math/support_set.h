// The object's support on the ground: the contact points the physics reports,
// merged and classified as a vertex, an edge or a face. World frame, metres.
// Pure Eigen.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tethersim {

enum class SupportType { kNone = 0, kVertex = 1, kEdge = 2, kFace = 3 };

struct SupportSet {
  SupportType type = SupportType::kNone;
  std::vector<Eigen::Vector3d> p_W;   // the support's points: 1 (vertex), the 2 ends (edge), every merged point (face)
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_W = Eigen::Vector3d::Zero();  // kEdge: unit direction from p_W[0] to p_W[1]
};

// Points closer than merge_m are one; points all within merge_m of the line
// through the two farthest apart are an edge.
SupportSet ClassifySupport(const std::vector<Eigen::Vector3d>& points_W, double merge_m);

const char* ToString(SupportType t);

}  // namespace tethersim
