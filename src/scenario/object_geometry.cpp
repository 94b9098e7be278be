#include "tethersim/scenario/object_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tethersim {
namespace {

// The cylinder inscribed in size_m along axis a: radius from the first of the other extents.
double CylinderRadius(const BlockConfig& b) { return 0.5 * b.size_m[(static_cast<int>(b.cylinder_axis) + 1) % 3]; }
double CylinderLength(const BlockConfig& b) { return b.size_m[static_cast<int>(b.cylinder_axis)]; }

}  // namespace

std::vector<Polyhedron> ObjectParts_B(const BlockConfig& b) {
  switch (b.shape) {
    case ObjectShape::kBox: return {BoxPolyhedron(b.size_m)};
    case ObjectShape::kCylinder:
      return {CylinderPrism(CylinderRadius(b), CylinderLength(b), static_cast<int>(b.cylinder_axis), b.cylinder_sides)};
    case ObjectShape::kMesh: return b.mesh_parts_B;
  }
  return {};
}

std::vector<Eigen::Vector3d> ObjectVertices_B(const BlockConfig& b) {
  std::vector<Eigen::Vector3d> out;
  for (const Polyhedron& p : ObjectParts_B(b)) out.insert(out.end(), p.vertices.begin(), p.vertices.end());
  return out;
}

std::vector<Eigen::Vector3d> BaseVertices_W(const BlockConfig& b, const Eigen::Isometry3d& X_WB) {
  std::vector<Eigen::Vector3d> all, base;
  for (const Eigen::Vector3d& v : ObjectVertices_B(b)) all.push_back(X_WB * v);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : all) lowest = std::min(lowest, v.z());
  for (const Eigen::Vector3d& v : all)
    if (v.z() <= lowest + 1e-6) base.push_back(v);
  return base;
}

Eigen::Matrix3d ObjectInertia_B(const BlockConfig& b) {
  if (b.inertia_kg_m2 != Eigen::Vector3d::Zero()) return b.inertia_kg_m2.asDiagonal();
  const double m = b.mass_kg;
  switch (b.shape) {
    case ObjectShape::kBox: {
      const Eigen::Vector3d sq = b.size_m.cwiseProduct(b.size_m);
      return (m / 12.0 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y())).asDiagonal();
    }
    case ObjectShape::kCylinder: {
      const double r = CylinderRadius(b), l = CylinderLength(b);
      Eigen::Vector3d d = Eigen::Vector3d::Constant(m * (3.0 * r * r + l * l) / 12.0);
      d[static_cast<int>(b.cylinder_axis)] = 0.5 * m * r * r;
      return d.asDiagonal();
    }
    case ObjectShape::kMesh: {
      std::vector<MassProperties> parts;
      for (const Polyhedron& p : b.mesh_parts_B) parts.push_back(PolyhedronMassProperties(p));
      const MassProperties all = CombinedMassProperties(parts);
      return all.volume_m3 > 0 ? Eigen::Matrix3d(all.inertia_m5 * (m / all.volume_m3)) : Eigen::Matrix3d::Zero();
    }
  }
  return Eigen::Matrix3d::Zero();
}

bool ObjectContains_B(const BlockConfig& b, const Eigen::Vector3d& p_B, double tol_m) {
  switch (b.shape) {
    case ObjectShape::kBox: return (p_B.cwiseAbs() - 0.5 * b.size_m).maxCoeff() <= tol_m;
    case ObjectShape::kCylinder: {
      const int a = static_cast<int>(b.cylinder_axis);
      Eigen::Vector3d radial = p_B;
      radial[a] = 0.0;
      return radial.norm() <= CylinderRadius(b) + tol_m && std::abs(p_B[a]) <= 0.5 * CylinderLength(b) + tol_m;
    }
    case ObjectShape::kMesh:
      for (const Polyhedron& p : b.mesh_parts_B)
        if (WindingNumber(p, p_B) > 0.5 || DistanceToSurface(p, p_B) <= tol_m) return true;
      return false;
  }
  return false;
}

double RollingRadius(const BlockConfig& b, const Eigen::Vector3d& axis_B) {
  if (b.shape != ObjectShape::kCylinder) return 0.0;
  const double along = std::abs(axis_B[static_cast<int>(b.cylinder_axis)]);
  return along > 1.0 - 1e-9 ? CylinderRadius(b) : 0.0;
}

const char* ToString(ObjectShape s) {
  switch (s) {
    case ObjectShape::kBox: return "box";
    case ObjectShape::kCylinder: return "cylinder";
    case ObjectShape::kMesh: return "mesh";
  }
  return "?";
}

}  // namespace tethersim
