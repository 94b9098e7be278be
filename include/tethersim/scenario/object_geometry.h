// The object's geometry and inertia, from its scenario keys: body frame B
// (origin at the centre of mass, axes the block's), metres and kilograms.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tethersim/math/polyhedron.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

// The solid as convex parts: a box; for a cylinder the prism of
// block.cylinder_sides faces inscribed in it; a mesh's parts.
std::vector<Polyhedron> ObjectParts_B(const BlockConfig& b);

// Every vertex of the parts: the candidates for ground support.
std::vector<Eigen::Vector3d> ObjectVertices_B(const BlockConfig& b);

// The vertices the body at pose X_WB rests on: those within 1e-6 m of the
// lowest, in the world frame (a box's bottom corners, a tilted box's edge).
std::vector<Eigen::Vector3d> BaseVertices_W(const BlockConfig& b, const Eigen::Isometry3d& X_WB);

// The inertia about the centre of mass, in body axes (kg m^2): block.inertia_kg_m2
// when given; else exact for the box and the cylinder (not its prism), and for
// a mesh from its triangles.
Eigen::Matrix3d ObjectInertia_B(const BlockConfig& b);

// Whether p_B lies inside the solid or within tol_m of its surface.
bool ObjectContains_B(const BlockConfig& b, const Eigen::Vector3d& p_B, double tol_m);

// The radius the body rolls on when it turns about the body axis axis_B
// (unit): a cylinder lying along that axis; 0 for a body that tips over an
// edge instead.
double RollingRadius(const BlockConfig& b, const Eigen::Vector3d& axis_B);

const char* ToString(ObjectShape s);

}  // namespace tethersim
