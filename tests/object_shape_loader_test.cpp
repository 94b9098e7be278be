// Objects of other shapes in the scenario loader: a cylinder's extents, mesh
// files read and checked (closed, convex parts, inside-out), the body frame at
// the solid's centroid with the mass properties of its parts, attachments
// checked against the real surface, and each bad input one clear line.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/object_geometry.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

const std::string kTwoRobots = R"(
robots:
  - {name: a, x_m: -0.75, heading_rad: 3.14159}
  - {name: b, x_m: 0.8}
tethers:
  - {name: t1, length_m: 0.7419, block_point_m: [-0.15, 0, 0.25], end: {type: robot, robot: a}}
  - {name: t2, length_m: 0.5527, block_point_m: [0.15, 0, -0.25], end: {type: robot, robot: b}}
)";

std::string ErrorOf(const std::string& text, const std::string& source = "test.yaml") {
  try {
    LoadScenarioText(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tethersim_shapes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A unit cube as an OBJ object, its corners at lo + {0, 1}^3 * size.
std::string CubeObj(const std::string& name, const Eigen::Vector3d& lo, double size, int first_index) {
  std::string s = "o " + name + "\n";
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d v = lo + size * Eigen::Vector3d(i & 1 ? 1 : 0, i & 2 ? 1 : 0, i & 4 ? 1 : 0);
    s += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    s += "f";
    for (int k : f) s += " " + std::to_string(first_index + k + 1);
    s += "\n";
  }
  return s;
}

const std::string kMeshTethers = R"(
robots:
  - {name: a, x_m: -0.9, heading_rad: 3.14159}
tethers:
  - {name: t1, length_m: 0.8, block_point_m: [-0.05, 0, 0.05], end: {type: robot, robot: a}}
)";

TEST(ObjectShapeLoader, CylinderNeedsEqualDiameters) {
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {shape: cylinder, size_m: [0.3, 0.2, 0.5]}\n"),
            "test.yaml:8:34: block.size_m: a cylinder along z needs its other two extents equal (its diameter); got 0.3 "
            "and 0.2 m");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {shape: cylinder, cylinder_axis: x, size_m: [0.3, 0.3, 0.5]}\n"),
            "test.yaml:8:52: block.size_m: a cylinder along x needs its other two extents equal (its diameter); got 0.3 "
            "and 0.5 m");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {shape: cylinder, size_m: [0.3, 0.3, 0.5]}\n"), "");
}

TEST(ObjectShapeLoader, AttachmentsAreCheckedAgainstTheCylinder) {
  // On the rim: inside. A box corner: outside the cylinder inscribed in it.
  const std::string corner = R"(
robots:
  - {name: a, x_m: -0.75, heading_rad: 3.14159}
tethers:
  - {name: t1, length_m: 0.7419, block_point_m: [-0.15, 0.15, 0.25], end: {type: robot, robot: a}}
block: {shape: cylinder}
)";
  EXPECT_EQ(ErrorOf(corner), "test.yaml:5:49: tethers[0].block_point_m: lies outside the cylinder inscribed in block.size_m "
                             "along block.cylinder_axis");
}

TEST(ObjectShapeLoader, MeshPartsAreCentredAtTheCentroidWithTheirMassProperties) {
  const fs::path d = TempDir("l");
  // Two 0.1 m cubes side by side along x, in millimetres and offset.
  Write(d / "two.obj", CubeObj("left", {100, 200, 0}, 100, 0) + CubeObj("right", {200, 200, 0}, 100, 8));
  Write(d / "s.yaml", kMeshTethers + "block: {shape: mesh, mesh_file: two.obj, mesh_scale: 0.001, mass_kg: 0.2}\n");
  const Scenario s = LoadScenario((d / "s.yaml").string());
  ASSERT_EQ(s.block.mesh_parts_B.size(), 2u);
  EXPECT_LT((s.block.mesh_centroid_m - Eigen::Vector3d(0.2, 0.25, 0.05)).norm(), 1e-12);
  EXPECT_LT((s.block.size_m - Eigen::Vector3d(0.2, 0.1, 0.1)).norm(), 1e-12);
  EXPECT_EQ(s.block.mesh_file, fs::absolute(d / "two.obj").lexically_normal().string());
  // A 0.2 x 0.1 x 0.1 box of 0.2 kg.
  const Eigen::Matrix3d I = ObjectInertia_B(s.block);
  const Eigen::Matrix3d want = Eigen::Vector3d(0.2 / 12 * 0.02, 0.2 / 12 * 0.05, 0.2 / 12 * 0.05).asDiagonal();
  EXPECT_LT((I - want).norm(), 1e-15);
  EXPECT_TRUE(ObjectContains_B(s.block, {0.1, 0.05, 0.05}, 1e-9));    // a corner
  EXPECT_FALSE(ObjectContains_B(s.block, {0.1, 0.05, 0.051}, 1e-9));
  EXPECT_TRUE(ObjectContains_B(s.block, {0.0, 0.0, 0.0}, 1e-9));      // the shared face
}

TEST(ObjectShapeLoader, ShippedLMeshHasTheLsInertia) {
  const Scenario s = LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/shapes/l_turn_torque.yaml");
  ASSERT_EQ(s.block.shape, ObjectShape::kMesh);
  EXPECT_LT(s.block.mesh_centroid_m.norm(), 1e-8);   // the file is centred on it (to its 9 digits)
  // Two boxes by the parallel-axis theorem, per kg: leg_x 0.4 x 0.15 x 0.3 at
  // (0.2, 0.075), leg_y 0.15 x 0.25 x 0.3 at (0.075, 0.275), in the file's
  // uncentred frame.
  const double Va = 0.4 * 0.15 * 0.3, Vb = 0.15 * 0.25 * 0.3, m = s.block.mass_kg;
  const Eigen::Vector3d ca(0.2, 0.075, 0.15), cb(0.075, 0.275, 0.15), c = (Va * ca + Vb * cb) / (Va + Vb);
  auto box = [](double V, const Eigen::Vector3d& e) {
    const Eigen::Vector3d q = e.cwiseProduct(e);
    return Eigen::Matrix3d((V / 12 * Eigen::Vector3d(q.y() + q.z(), q.x() + q.z(), q.x() + q.y())).asDiagonal());
  };
  auto steiner = [](double V, const Eigen::Vector3d& r) {
    return Eigen::Matrix3d(V * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
  };
  const Eigen::Matrix3d want = (box(Va, {0.4, 0.15, 0.3}) + steiner(Va, ca - c) + box(Vb, {0.15, 0.25, 0.3}) +
                                steiner(Vb, cb - c)) * (m / (Va + Vb));
  EXPECT_LT((ObjectInertia_B(s.block) - want).norm(), 1e-7 * want.norm());   // the file's 9 digits
  EXPECT_GT(ObjectInertia_B(s.block)(0, 1), 0.0);
}

TEST(ObjectShapeLoader, GivenInertiaReplacesTheShapesAndIsChecked) {
  const Scenario s = LoadScenarioText(kTwoRobots + "block: {inertia_kg_m2: [0.002, 0.003, 0.004]}\n", "test.yaml");
  EXPECT_EQ(ObjectInertia_B(s.block), Eigen::Vector3d(0.002, 0.003, 0.004).asDiagonal().toDenseMatrix());
  const Scenario box = LoadScenarioText(kTwoRobots, "test.yaml");
  EXPECT_NEAR(ObjectInertia_B(box.block)(0, 0), 0.1 / 12 * (0.09 + 0.25), 1e-15);   // from the shape
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {inertia_kg_m2: [0.002, 0, 0.004]}\n"),
            "test.yaml:8:24: block.inertia_kg_m2: must be [0, 0, 0] (from the shape) or all > 0");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {inertia_kg_m2: [0.001, 0.001, 0.003]}\n"),
            "test.yaml:8:24: block.inertia_kg_m2: is no body's inertia: the moment about z exceeds the sum of the other two");
}

TEST(ObjectShapeLoader, BadMeshesAreOneClearLine) {
  const fs::path d = TempDir("bad");
  const std::string cube = CubeObj("c", {0, 0, 0}, 0.2, 0);
  // An L of three cubes, each its own (convex) part: it loads, and an
  // attachment in its notch is refused (below).
  Write(d / "l.obj", CubeObj("l", {0, 0, 0}, 0.2, 0) + CubeObj("l2", {0.2, 0, 0}, 0.2, 8) +
                         CubeObj("l3", {0, 0.2, 0}, 0.2, 16));
  // Open: a cube missing its last face.
  Write(d / "open.obj", cube.substr(0, cube.rfind("f ")));
  // Inside out: every face reversed.
  std::string flipped;
  for (std::size_t at = 0; at < cube.size();) {
    const std::size_t end = cube.find('\n', at);
    std::string line = cube.substr(at, end - at);
    if (line.rfind("f ", 0) == 0) {
      int a, b, c, e;
      std::sscanf(line.c_str(), "f %d %d %d %d", &a, &b, &c, &e);
      line = "f " + std::to_string(e) + " " + std::to_string(c) + " " + std::to_string(b) + " " + std::to_string(a);
    }
    flipped += line + "\n";
    at = end + 1;
  }
  Write(d / "flipped.obj", flipped);
  Write(d / "junk.obj", "this is not a mesh\n");
  Write(d / "junk.qqq", "nor this\n");
  auto error = [&](const std::string& file) {
    Write(d / "s.yaml", kMeshTethers + "block: {shape: mesh, mesh_file: " + file + "}\n");
    return ErrorOf(kMeshTethers + "block: {shape: mesh, mesh_file: " + file + "}\n", (d / "s.yaml").string());
  };
  const std::string at = (d / "s.yaml").string() + ":6:33: block.mesh_file: ";
  EXPECT_EQ(error("missing.obj"), at + "no such file: " + (d / "missing.obj").string());
  EXPECT_EQ(error("open.obj"), at + "open.obj: part 'c' is not closed (an edge belongs to one triangle only)");
  EXPECT_EQ(error("flipped.obj"), at + "flipped.obj: part 'c' encloses no volume or is inside out (its triangles must run "
                                       "counter-clockwise seen from outside)");
  EXPECT_EQ(error("junk.obj").rfind(at + (d / "junk.obj").string() + " cannot be read as a mesh: Validation failed", 0), 0u)
      << error("junk.obj");   // an OBJ of no faces: Open Asset Import's validation refuses it
  EXPECT_EQ(error("junk.qqq").rfind(at + (d / "junk.qqq").string() + " cannot be read as a mesh: ", 0), 0u) << error("junk.qqq");
  for (const std::string& file : {"open.obj", "flipped.obj", "junk.obj", "junk.qqq", "missing.obj"})
  {
    const std::string message = error(file);
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 0) << file;
  }
  EXPECT_EQ(ErrorOf(kMeshTethers + "block: {shape: mesh}\n"), "test.yaml:6:16: block.shape: is mesh, but block.mesh_file is not set");
  // Separate convex parts load; the attachment must then lie in one of them.
  Write(d / "parts.yaml", R"(
robots:
  - {name: a, x_m: -0.9, heading_rad: 3.14159}
tethers:
  - {name: t1, length_m: 0.75, block_point_m: [0.15, 0.15, 0.05], end: {type: robot, robot: a}}
block: {shape: mesh, mesh_file: l.obj}
)");
  const std::string e = ErrorOf(R"(
robots:
  - {name: a, x_m: -0.9, heading_rad: 3.14159}
tethers:
  - {name: t1, length_m: 0.75, block_point_m: [0.15, 0.15, 0.05], end: {type: robot, robot: a}}
block: {shape: mesh, mesh_file: l.obj}
)",
                                (d / "parts.yaml").string());
  EXPECT_NE(e.find("tethers[0].block_point_m: lies outside the mesh's solid"), std::string::npos) << e;
}

TEST(ObjectShapeLoader, OneNonConvexPartIsRefused) {
  const fs::path d = TempDir("nonconvex");
  // An L prism as one object: 6 outline corners, fans top and bottom.
  const std::string obj = R"(o notch
v 0 0 0
v 2 0 0
v 2 1 0
v 1 1 0
v 1 2 0
v 0 2 0
v 0 0 1
v 2 0 1
v 2 1 1
v 1 1 1
v 1 2 1
v 0 2 1
f 1 4 2
f 2 4 3
f 1 6 5
f 1 5 4
f 7 8 10
f 8 9 10
f 7 11 12
f 7 10 11
f 1 2 8 7
f 2 3 9 8
f 3 4 10 9
f 4 5 11 10
f 5 6 12 11
f 6 1 7 12
)";
  Write(d / "notch.obj", obj);
  const std::string text = kMeshTethers + "block: {shape: mesh, mesh_file: notch.obj, mesh_scale: 0.1}\n";
  EXPECT_EQ(ErrorOf(text, (d / "s.yaml").string()),
            (d / "s.yaml").string() +
                ":6:33: block.mesh_file: notch.obj: part 'notch' is not convex (a vertex lies 0.1 m outside a face's "
                "plane); split it into convex parts, one mesh (OBJ object) each");
}

}  // namespace
}  // namespace tethersim
