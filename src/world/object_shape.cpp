#include "world/object_shape.h"

#include <LinearMath/btGeometryUtil.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "tethersim/scenario/object_geometry.h"
#include "world/bullet_util.h"

namespace tethersim {
namespace {

// Bullet's margin: 1 mm, or a quarter of the smallest extent of a small body.
double Margin(const Eigen::Vector3d& size_m) { return std::min(0.001, 0.25 * size_m.minCoeff()); }

// Above this many distinct face planes a part is not shrunk: Bullet's vertex
// enumeration from planes takes time of the fourth power of their number.
constexpr int kMaxShrunkPlanes = 64;

// The part's hull, with its faces moved in by margin so that Bullet's margin
// (added around a hull) puts the surface back where the file has it.
std::unique_ptr<btConvexHullShape> ShrunkHull(const Polyhedron& part, double margin) {
  btAlignedObjectArray<btVector3> planes, shrunk;
  for (const Eigen::Vector3i& t : part.triangles) {
    const Eigen::Vector3d a = part.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (part.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(part.vertices[static_cast<std::size_t>(t[2])] - a)
                                  .normalized();
    btVector3 plane(n.x(), n.y(), n.z());
    plane.setW(-n.dot(a) + margin);
    bool seen = false;
    for (int i = 0; i < planes.size() && !seen; ++i)
      seen = (planes[i] - plane).length() < 1e-9 && std::abs(planes[i][3] - plane[3]) < 1e-9;
    if (!seen) planes.push_back(plane);
  }
  if (planes.size() <= kMaxShrunkPlanes) btGeometryUtil::getVerticesFromPlaneEquations(planes, shrunk);
  auto hull = std::make_unique<btConvexHullShape>();
  if (shrunk.size() >= 4) {
    for (int i = 0; i < shrunk.size(); ++i) hull->addPoint(shrunk[i], false);
  } else {
    for (const Eigen::Vector3d& v : part.vertices) hull->addPoint(ToBt(v), false);
  }
  hull->recalcLocalAabb();
  hull->setMargin(margin);
  hull->optimizeConvexHull();
  hull->initializePolyhedralFeatures();
  return hull;
}

}  // namespace

ObjectShapeBt MakeObjectShape(const BlockConfig& b) {
  ObjectShapeBt out;
  out.X_BP.setIdentity();
  const double margin = Margin(b.size_m);
  if (b.shape == ObjectShape::kBox) {
    out.shape = std::make_unique<btBoxShape>(ToBt(0.5 * b.size_m));
    out.shape->setMargin(margin);
    out.shape->calculateLocalInertia(b.mass_kg, out.inertia_P);
    return out;
  }
  // Principal axes of the inertia about the centre of mass.
  const Eigen::Matrix3d I = ObjectInertia_B(b);
  const double off = std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))});
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
  Eigen::Vector3d moments = I.diagonal();
  if (off > 1e-12 * I.trace()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    R_BP = eig.eigenvectors();
    if (R_BP.determinant() < 0) R_BP.col(2) *= -1.0;
    moments = eig.eigenvalues();
  }
  out.inertia_P = ToBt(moments);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_BP;
  out.X_BP = ToBt(X);
  const bool turned = !R_BP.isIdentity(0.0);
  std::vector<std::unique_ptr<btCollisionShape>> parts;
  if (b.shape == ObjectShape::kCylinder) {
    const btVector3 half = ToBt(0.5 * b.size_m);
    switch (b.cylinder_axis) {
      case BodyAxis::kX: parts.push_back(std::make_unique<btCylinderShapeX>(half)); break;
      case BodyAxis::kY: parts.push_back(std::make_unique<btCylinderShape>(half)); break;
      case BodyAxis::kZ: parts.push_back(std::make_unique<btCylinderShapeZ>(half)); break;
    }
    parts.back()->setMargin(margin);
  } else {
    for (const Polyhedron& p : b.mesh_parts_B) parts.push_back(ShrunkHull(p, margin));
    out.polyhedral = true;
  }
  if (parts.size() == 1 && !turned) {
    out.shape = std::move(parts.front());
    return out;
  }
  auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(parts.size()));
  const btTransform X_PB = out.X_BP.inverse();
  for (auto& p : parts) {
    compound->addChildShape(X_PB, p.get());
    out.children.push_back(std::move(p));
  }
  out.shape = std::move(compound);
  return out;
}

}  // namespace tethersim
