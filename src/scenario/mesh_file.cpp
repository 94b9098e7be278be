#include "tethersim/scenario/mesh_file.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <map>
#include <string>
#include <utility>

namespace tethersim {
namespace {

// The importer's file system: the one mesh file and nothing else. A format's
// side files (an OBJ's material library, a glTF's external buffers) are not
// read, so that the mesh file alone is the solid (a run folder's copy of it
// is complete) and no file a mesh names (a FIFO, a device) is opened.
class OnlyTheMeshFile : public Assimp::DefaultIOSystem {
 public:
  explicit OnlyTheMeshFile(std::string path) : path_(std::move(path)) {}
  bool Exists(const char* file) const override { return path_ == file && DefaultIOSystem::Exists(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return path_ == file ? DefaultIOSystem::Open(file, mode) : nullptr;
  }

 private:
  std::string path_;
};

void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale, MeshFileParts* out) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[k]];
    if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;   // points and lines bound no solid
    Polyhedron p;
    std::map<std::array<double, 3>, int> index;
    std::vector<int> weld(m.mNumVertices);
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D q = X * m.mVertices[v];
      const std::array<double, 3> key = {scale * q.x, scale * q.y, scale * q.z};
      auto [it, fresh] = index.emplace(key, static_cast<int>(p.vertices.size()));
      if (fresh) p.vertices.emplace_back(key[0], key[1], key[2]);
      weld[v] = it->second;
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      if (face.mIndices[0] >= m.mNumVertices || face.mIndices[1] >= m.mNumVertices || face.mIndices[2] >= m.mNumVertices) {
        out->error = "has a face with a vertex index out of range";
        return;
      }
      p.triangles.emplace_back(weld[face.mIndices[0]], weld[face.mIndices[1]], weld[face.mIndices[2]]);
    }
    if (p.triangles.empty()) continue;
    out->parts.push_back(std::move(p));
    out->names.emplace_back(m.mName.length > 0 ? m.mName.C_Str() : (node.mName.length > 0 ? node.mName.C_Str() : ""));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) Collect(scene, *node.mChildren[c], X, scale, out);
}

}  // namespace

MeshFileParts ReadMeshFile(const std::string& path, double scale) {
  MeshFileParts out;
  Assimp::Importer importer;
  importer.SetIOHandler(new OnlyTheMeshFile(path));   // the importer owns it
  // No smoothing, no normals: only the positions and the faces are used.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    out.error = std::string("cannot be read as a mesh: ") + importer.GetErrorString();
    return out;
  }
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, &out);
  if (out.error.empty() && out.parts.empty()) out.error = "holds no triangles";
  return out;
}

}  // namespace tethersim
