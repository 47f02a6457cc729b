// The mesh module's inside: a mesh is built in std::vectors, then published as the
// C struct of <minigl/mesh.h> (one allocation per array, freed by mglMeshFree).
#pragma once

#define MGL_MESH_NO_GL
#include <minigl/mesh.h>

#include <string>
#include <vector>

namespace mgl::mesh {

struct Mesh {
  std::vector<float> positions, normals, texcoords;
  std::vector<unsigned> indices;
  std::vector<mglMeshGroup> groups;
  std::vector<mglMeshMaterial> materials;
};

// Moves the mesh into a new mglMesh (nullptr when out of memory). A mesh without groups
// gets one spanning every triangle.
mglMesh* publish(Mesh&& m, const std::string& warning = {});

// Area-weighted smooth normals of the triangles, replacing m.normals.
void compute_normals(Mesh& m);

}  // namespace mgl::mesh
