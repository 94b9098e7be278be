// Conversions between Eigen and Bullet, and the collision groups. Internal.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tethersim {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
inline btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), ToBt(X.translation()));
}
inline Eigen::Quaterniond ToEigen(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

// The rotation that takes the x axis to direction d, built as an orthonormal
// frame (not a shortest-arc quaternion, which fails for opposite vectors).
inline btQuaternion FrameAlongX(const Eigen::Vector3d& d) {
  const Eigen::Vector3d x = d.normalized();
  Eigen::Vector3d helper = std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = helper.cross(x).normalized();
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// Collision groups: what touches what.
enum CollisionGroup : int {
  kGroundGroup = 1 << 6,
  kBlockGroup = 1 << 7,
  kRobotGroup = 1 << 8,
  kTetherGroup = 1 << 9,
};

}  // namespace tethersim
