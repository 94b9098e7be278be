// Reading a solid from a mesh file (OBJ, STL, PLY, OFF and the other formats
// Open Asset Import reads): each mesh in the file (an OBJ object or group) is
// one part, its vertices in the file's coordinates times scale, with the
// node transforms of the file applied.
#pragma once

#include <string>
#include <vector>

#include "tethersim/math/polyhedron.h"

namespace tethersim {

struct MeshFileParts {
  std::vector<Polyhedron> parts;
  std::vector<std::string> names;   // each part's name in the file ("" if it has none)
  std::string error;                // "" on success; else what is wrong, in a few words
};

// Vertices at the same position are one (files often repeat a corner once per
// face, with the face's normal), so that each part's surface can be checked
// for closure.
MeshFileParts ReadMeshFile(const std::string& path, double scale);

}  // namespace tethersim
