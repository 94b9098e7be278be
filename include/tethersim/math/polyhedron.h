// A closed triangle mesh, in the frame of whoever holds it (metres): the
// object's geometry or one convex part of it, with its exact mass properties,
// inside/outside tests and the checks a mesh read from a file must pass.
// Pure Eigen.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tethersim {

struct Polyhedron {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;   // indices into vertices, counter-clockwise seen from outside
};

// Volume, centroid and inertia of a solid of unit density.
struct MassProperties {
  double volume_m3 = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_m5 = Eigen::Matrix3d::Zero();   // about the centroid, per kg/m^3 of density
};

// Exact for a closed, consistently oriented mesh (Eberly, "Polyhedral Mass
// Properties (Revisited)", 2002): integrals over the solid by the divergence
// theorem, one triangle at a time.
MassProperties PolyhedronMassProperties(const Polyhedron& p);

// Parts that do not overlap, as one solid.
MassProperties CombinedMassProperties(const std::vector<MassProperties>& parts);

// The generalised winding number of the surface about point: 1 inside, 0
// outside, 1/2 on a face (the sum of the triangles' solid angles over 4 pi,
// after Van Oosterom and Strackee). Robust for any closed mesh, convex or not.
double WindingNumber(const Polyhedron& p, const Eigen::Vector3d& point);

// The distance from point to the nearest triangle.
double DistanceToSurface(const Polyhedron& p, const Eigen::Vector3d& point);

// "" if every directed edge is used by exactly one triangle and its reverse
// by another (closed and consistently oriented) and no triangle is degenerate;
// else what is wrong, in a few words.
std::string SurfaceProblem(const Polyhedron& p);

// How far the mesh is from convex: the largest distance of a vertex outside
// the plane of a triangle (0 for a convex polyhedron).
double ConvexityDefect(const Polyhedron& p);

// The axis-aligned box of the given extents, centred on the origin.
Polyhedron BoxPolyhedron(const Eigen::Vector3d& size);

// A right prism of `sides` faces inscribed in the cylinder of this radius and
// length along the axis (0 x, 1 y, 2 z), centred on the origin; each rim has a
// vertex on the next axis in cyclic order (+x for a z cylinder, +y for x, +z
// for y).
Polyhedron CylinderPrism(double radius, double length, int axis, int sides);

// Every vertex v mapped to A v + b (orientation kept when A mirrors).
Polyhedron Transformed(const Polyhedron& p, const Eigen::Matrix3d& A, const Eigen::Vector3d& b);

}  // namespace tethersim
