// Polyhedron mass properties, inside tests and mesh checks against closed
// forms: a box, a prism, an L of two boxes (parallel axes), a turned copy.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tethersim/math/convex_hull_xy.h"
#include "tethersim/math/polyhedron.h"

namespace tethersim {
namespace {

Eigen::Matrix3d BoxInertiaM5(const Eigen::Vector3d& s) {
  const double V = s.prod();
  const Eigen::Vector3d q = s.cwiseProduct(s);
  return (V / 12.0 * Eigen::Vector3d(q.y() + q.z(), q.x() + q.z(), q.x() + q.y())).asDiagonal();
}

TEST(Polyhedron, BoxMatchesClosedForm) {
  const Eigen::Vector3d size(0.3, 0.2, 0.5);
  const MassProperties m = PolyhedronMassProperties(BoxPolyhedron(size));
  EXPECT_NEAR(m.volume_m3, size.prod(), 1e-15);
  EXPECT_LT(m.centroid.norm(), 1e-15);
  EXPECT_LT((m.inertia_m5 - BoxInertiaM5(size)).norm(), 1e-16);
  EXPECT_EQ(SurfaceProblem(BoxPolyhedron(size)), "");
  EXPECT_LT(ConvexityDefect(BoxPolyhedron(size)), 1e-15);
}

TEST(Polyhedron, MovedAndTurnedBoxKeepsItsInertiaTurned) {
  const Eigen::Vector3d size(0.4, 0.1, 0.2), shift(1.0, -2.0, 0.5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const MassProperties m = PolyhedronMassProperties(Transformed(BoxPolyhedron(size), R, shift));
  EXPECT_NEAR(m.volume_m3, size.prod(), 1e-15);
  EXPECT_LT((m.centroid - shift).norm(), 1e-14);
  EXPECT_LT((m.inertia_m5 - R * BoxInertiaM5(size) * R.transpose()).norm(), 1e-16);
}

TEST(Polyhedron, PrismVolumeAndAxialInertiaAreThePolygonsExactly) {
  // A regular n-gon of circumradius r: area n r^2 sin(2 pi/n) / 2, polar
  // moment per unit thickness A r^2 (2 + cos(2 pi/n)) / 6.
  const double r = 0.15, L = 0.5;
  for (int n : {8, 64}) {
    const Polyhedron p = CylinderPrism(r, L, 2, n);
    EXPECT_EQ(SurfaceProblem(p), "");
    EXPECT_LT(ConvexityDefect(p), 1e-15);
    const double A = 0.5 * n * r * r * std::sin(2 * M_PI / n);
    const MassProperties m = PolyhedronMassProperties(p);
    EXPECT_NEAR(m.volume_m3, A * L, 1e-15);
    EXPECT_NEAR(m.inertia_m5(2, 2), A * L * r * r * (2.0 + std::cos(2 * M_PI / n)) / 6.0, 1e-16);
    EXPECT_LT(m.centroid.norm(), 1e-15);
  }
  // Along x and y the prism lies the same way, turned.
  for (int axis : {0, 1}) {
    const MassProperties m = PolyhedronMassProperties(CylinderPrism(r, L, axis, 64));
    const MassProperties z = PolyhedronMassProperties(CylinderPrism(r, L, 2, 64));
    EXPECT_NEAR(m.inertia_m5(axis, axis), z.inertia_m5(2, 2), 1e-16);
  }
}

TEST(Polyhedron, LOfTwoBoxesCombinesByParallelAxes) {
  // Two boxes that share a face: 0.4 x 0.1 and 0.1 x 0.3 in x-y, 0.2 high.
  const Polyhedron a = Transformed(BoxPolyhedron({0.4, 0.1, 0.2}), Eigen::Matrix3d::Identity(), {0.2, 0.05, 0.1});
  const Polyhedron b = Transformed(BoxPolyhedron({0.1, 0.3, 0.2}), Eigen::Matrix3d::Identity(), {0.05, 0.25, 0.1});
  const MassProperties m = CombinedMassProperties({PolyhedronMassProperties(a), PolyhedronMassProperties(b)});
  const double Va = 0.008, Vb = 0.006;
  const Eigen::Vector3d ca(0.2, 0.05, 0.1), cb(0.05, 0.25, 0.1);
  const Eigen::Vector3d c = (Va * ca + Vb * cb) / (Va + Vb);
  EXPECT_NEAR(m.volume_m3, Va + Vb, 1e-15);
  EXPECT_LT((m.centroid - c).norm(), 1e-15);
  auto steiner = [&](double V, const Eigen::Vector3d& r) {
    return Eigen::Matrix3d(V * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
  };
  const Eigen::Matrix3d I = BoxInertiaM5({0.4, 0.1, 0.2}) + steiner(Va, ca - c) + BoxInertiaM5({0.1, 0.3, 0.2}) +
                            steiner(Vb, cb - c);
  EXPECT_LT((m.inertia_m5 - I).norm(), 1e-16);
  EXPECT_GT(m.inertia_m5(0, 1), 1e-5);   // an L has a product of inertia: -integral of x y, its legs along +x and +y
}

TEST(Polyhedron, WindingNumberTellsInsideFromOutside) {
  const Polyhedron p = CylinderPrism(0.1, 0.4, 2, 16);
  EXPECT_NEAR(WindingNumber(p, {0, 0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(WindingNumber(p, {0.05, 0.02, 0.19}), 1.0, 1e-12);
  EXPECT_NEAR(WindingNumber(p, {0.0, 0.0, 0.21}), 0.0, 1e-12);
  EXPECT_NEAR(WindingNumber(p, {0.2, 0.0, 0.0}), 0.0, 1e-12);
  EXPECT_NEAR(DistanceToSurface(p, {0, 0, 0.25}), 0.05, 1e-15);
  EXPECT_NEAR(DistanceToSurface(p, {0, 0, 0}), 0.1 * std::cos(M_PI / 16), 1e-15);   // the flat between two rim vertices
}

TEST(Polyhedron, SurfaceProblemsAreFound) {
  Polyhedron open = BoxPolyhedron({1, 1, 1});
  open.triangles.pop_back();
  EXPECT_NE(SurfaceProblem(open).find("not closed"), std::string::npos);
  Polyhedron flipped = BoxPolyhedron({1, 1, 1});
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_NE(SurfaceProblem(flipped), "");
  // An L as one surface is not convex: its inner corner lies outside two faces' planes.
  Polyhedron l;
  const double pts[12][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (int k = 0; k < 6; ++k) l.vertices.emplace_back(pts[k][0], pts[k][1], 0.0);
  for (int k = 0; k < 6; ++k) l.vertices.emplace_back(pts[k][0], pts[k][1], 1.0);
  // Bottom (seen from below, clockwise in x-y) and top fans from the outer corner 0, and the sides.
  const int bottom[4][3] = {{0, 3, 1}, {1, 3, 2}, {0, 5, 4}, {0, 4, 3}};
  for (const auto& t : bottom) {
    l.triangles.emplace_back(t[0], t[1], t[2]);
    l.triangles.emplace_back(t[0] + 6, t[2] + 6, t[1] + 6);
  }
  for (int k = 0; k < 6; ++k) {
    const int k1 = (k + 1) % 6;
    l.triangles.emplace_back(k, k1, k1 + 6);
    l.triangles.emplace_back(k, k1 + 6, k + 6);
  }
  EXPECT_EQ(SurfaceProblem(l), "");
  EXPECT_NEAR(PolyhedronMassProperties(l).volume_m3, 3.0, 1e-14);
  EXPECT_NEAR(ConvexityDefect(l), 1.0, 1e-14);
  EXPECT_NEAR(WindingNumber(l, {1.5, 1.5, 0.5}), 0.0, 1e-12);   // the L's notch
  EXPECT_NEAR(WindingNumber(l, {0.5, 1.5, 0.5}), 1.0, 1e-12);
}

TEST(ConvexHullXY, KeepsCornersCounterClockwise) {
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.5, 3}, {1, 1, 0}, {0, 1, 0}, {0.5, 0, 0}};
  const std::vector<std::size_t> h = ConvexHullXY(p);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], 0u);
  EXPECT_EQ(h[1], 1u);
  EXPECT_EQ(h[2], 3u);
  EXPECT_EQ(h[3], 4u);
  EXPECT_EQ(ConvexHullXY({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}).size(), 2u);
}

}  // namespace
}  // namespace tethersim
