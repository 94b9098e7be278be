#include "tethersim/math/polyhedron.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace tethersim {
namespace {

// Eberly's subexpressions of the integrals over one triangle, per coordinate.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub Subexpressions(double w0, double w1, double w2) {
  Sub s;
  const double t0 = w0 + w1;
  s.f1 = t0 + w2;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

// Ericson, Real-Time Collision Detection, 5.1.5: the closest point of triangle abc to p.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

MassProperties PolyhedronMassProperties(const Polyhedron& p) {
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const Eigen::Vector3i& t : p.triangles) {
    const Eigen::Vector3d& a = p.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = p.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = p.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d d = (b - a).cross(c - a);
    const Sub x = Subexpressions(a.x(), b.x(), c.x());
    const Sub y = Subexpressions(a.y(), b.y(), c.y());
    const Sub z = Subexpressions(a.z(), b.z(), c.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (a.y() * x.g0 + b.y() * x.g1 + c.y() * x.g2);
    in[8] += d.y() * (a.z() * y.g0 + b.z() * y.g1 + c.z() * y.g2);
    in[9] += d.z() * (a.x() * z.g0 + b.x() * z.g1 + c.x() * z.g2);
  }
  const double mult[10] = {1.0 / 6, 1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 60, 1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= mult[i];
  MassProperties m;
  m.volume_m3 = in[0];
  if (!(std::abs(in[0]) > 0)) return m;
  const Eigen::Vector3d c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);
  m.centroid = c;
  Eigen::Matrix3d& I = m.inertia_m5;
  I(0, 0) = in[5] + in[6] - in[0] * (c.y() * c.y() + c.z() * c.z());
  I(1, 1) = in[4] + in[6] - in[0] * (c.z() * c.z() + c.x() * c.x());
  I(2, 2) = in[4] + in[5] - in[0] * (c.x() * c.x() + c.y() * c.y());
  I(0, 1) = I(1, 0) = -(in[7] - in[0] * c.x() * c.y());
  I(1, 2) = I(2, 1) = -(in[8] - in[0] * c.y() * c.z());
  I(0, 2) = I(2, 0) = -(in[9] - in[0] * c.z() * c.x());
  return m;
}

MassProperties CombinedMassProperties(const std::vector<MassProperties>& parts) {
  MassProperties all;
  for (const MassProperties& q : parts) {
    all.volume_m3 += q.volume_m3;
    all.centroid += q.volume_m3 * q.centroid;
  }
  if (!(all.volume_m3 > 0)) return all;
  all.centroid /= all.volume_m3;
  for (const MassProperties& q : parts) {
    const Eigen::Vector3d r = q.centroid - all.centroid;
    all.inertia_m5 += q.inertia_m5 + q.volume_m3 * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  return all;
}

double WindingNumber(const Polyhedron& p, const Eigen::Vector3d& point) {
  double omega = 0.0;
  for (const Eigen::Vector3i& t : p.triangles) {
    const Eigen::Vector3d a = p.vertices[static_cast<std::size_t>(t[0])] - point;
    const Eigen::Vector3d b = p.vertices[static_cast<std::size_t>(t[1])] - point;
    const Eigen::Vector3d c = p.vertices[static_cast<std::size_t>(t[2])] - point;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

double DistanceToSurface(const Polyhedron& p, const Eigen::Vector3d& point) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : p.triangles)
    best = std::min(best, (ClosestOnTriangle(point, p.vertices[static_cast<std::size_t>(t[0])],
                                             p.vertices[static_cast<std::size_t>(t[1])],
                                             p.vertices[static_cast<std::size_t>(t[2])]) -
                           point)
                              .norm());
  return best;
}

std::string SurfaceProblem(const Polyhedron& p) {
  if (p.triangles.size() < 4) return "has " + std::to_string(p.triangles.size()) + " triangles; a solid needs at least 4";
  const int n = static_cast<int>(p.vertices.size());
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& t : p.triangles) {
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= n) return "has a triangle with a vertex index out of range";
    const Eigen::Vector3d a = p.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d d =
        (p.vertices[static_cast<std::size_t>(t[1])] - a).cross(p.vertices[static_cast<std::size_t>(t[2])] - a);
    if (!(d.norm() > 0)) return "has a degenerate triangle (zero area)";
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : uses) {
    if (count > 1) return "is not consistently oriented (an edge is used twice in the same direction)";
    if (!uses.count({edge.second, edge.first})) return "is not closed (an edge belongs to one triangle only)";
  }
  return "";
}

double ConvexityDefect(const Polyhedron& p) {
  double worst = 0.0;
  for (const Eigen::Vector3i& t : p.triangles) {
    const Eigen::Vector3d a = p.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d d =
        (p.vertices[static_cast<std::size_t>(t[1])] - a).cross(p.vertices[static_cast<std::size_t>(t[2])] - a);
    const double len = d.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d n = d / len;
    for (const Eigen::Vector3d& v : p.vertices) worst = std::max(worst, n.dot(v - a));
  }
  return worst;
}

Polyhedron BoxPolyhedron(const Eigen::Vector3d& size) {
  Polyhedron p;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    p.vertices.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    p.triangles.emplace_back(f[0], f[1], f[2]);
    p.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return p;
}

Polyhedron CylinderPrism(double radius, double length, int axis, int sides) {
  Polyhedron p;
  const int a = axis, u = (axis + 1) % 3, v = (axis + 2) % 3;
  for (int rim = 0; rim < 2; ++rim)
    for (int k = 0; k < sides; ++k) {
      const double phi = 2.0 * M_PI * k / sides;
      Eigen::Vector3d q;
      q[a] = (rim ? 0.5 : -0.5) * length;
      q[u] = radius * std::cos(phi);
      q[v] = radius * std::sin(phi);
      p.vertices.push_back(q);
    }
  const int bottom_c = static_cast<int>(p.vertices.size());
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  c[a] = -0.5 * length;
  p.vertices.push_back(c);
  c[a] = 0.5 * length;
  p.vertices.push_back(c);
  const int top_c = bottom_c + 1;
  for (int k = 0; k < sides; ++k) {
    const int k1 = (k + 1) % sides;
    // The side (u, v, a right-handed, so the rims run counter-clockwise about +a).
    p.triangles.emplace_back(k, k1, sides + k1);
    p.triangles.emplace_back(k, sides + k1, sides + k);
    p.triangles.emplace_back(bottom_c, k1, k);
    p.triangles.emplace_back(top_c, sides + k, sides + k1);
  }
  return p;
}

Polyhedron Transformed(const Polyhedron& p, const Eigen::Matrix3d& A, const Eigen::Vector3d& b) {
  Polyhedron q = p;
  for (Eigen::Vector3d& v : q.vertices) v = A * v + b;
  if (A.determinant() < 0)
    for (Eigen::Vector3i& t : q.triangles) std::swap(t[1], t[2]);
  return q;
}

}  // namespace tethersim
