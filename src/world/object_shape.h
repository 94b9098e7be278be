// The object's Bullet collision shape and inertia. Bullet wants a diagonal
// inertia, so its body frame is the principal frame P of the object's inertia
// (P = B, the body frame, when B's inertia is already diagonal: the box, the
// cylinder, a symmetric mesh). Internal to src/world.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct ObjectShapeBt {
  std::unique_ptr<btCollisionShape> shape;                  // in frame P
  std::vector<std::unique_ptr<btCollisionShape>> children;  // a compound's parts
  btVector3 inertia_P;                                      // principal moments, kg m^2
  btTransform X_BP;                                         // frame P in the body frame (a rotation)
  bool polyhedral = false;                                  // mesh hulls: the ground needs polyhedral features too
};

// A box: btBoxShape. A cylinder: Bullet's cylinder along the body axis. A mesh:
// each convex part a btConvexHullShape with polyhedral features (clipped as a
// polyhedron against the ground: its surface is its vertices' hull).
ObjectShapeBt MakeObjectShape(const BlockConfig& b);

}  // namespace tethersim
