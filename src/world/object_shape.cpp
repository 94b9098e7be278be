#include "world/object_shape.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "tethersim/scenario/object_geometry.h"
#include "world/bullet_util.h"

namespace tethersim {
namespace {

// Bullet's margin: 1 mm, or a quarter of the smallest extent of a small body.
double Margin(const Eigen::Vector3d& size_m) { return std::min(0.001, 0.25 * size_m.minCoeff()); }

// The part's hull with Bullet's polyhedral features, so that it and the ground
// box are clipped against each other as polyhedra (a full contact manifold).
// The clipping uses the hull's own vertices, not the margin around them: the
// surface is where the file puts it.
std::unique_ptr<btConvexHullShape> Hull(const Polyhedron& part, double margin) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& v : part.vertices) hull->addPoint(ToBt(v), false);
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
    if (b.inertia_kg_m2 == Eigen::Vector3d::Zero()) {
      out.shape->calculateLocalInertia(b.mass_kg, out.inertia_P);
    } else {
      out.inertia_P = ToBt(b.inertia_kg_m2);
    }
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
    for (const Polyhedron& p : b.mesh_parts_B) parts.push_back(Hull(p, margin));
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
