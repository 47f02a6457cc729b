// libFuzzer on the OBJ reader (src/mesh): any bytes give a mesh whose indices are all in
// range, or NULL and a message naming the line; never a crash, a hang or a leak.
#define MGL_MESH_NO_GL
#include <minigl/mesh.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  char error[256];
  mglMesh* m = mglMeshParseOBJ(reinterpret_cast<const char*>(data), size, "fuzz.obj", nullptr, error, sizeof error);
  if (m) {
    for (std::size_t i = 0; i < 3 * static_cast<std::size_t>(m->triangle_count); ++i)
      if (m->indices[i] >= m->vertex_count) std::abort();
    double c[3];
    mglMeshCentroid(m, c);
    (void)mglMeshVolume(m);
    mglMeshComputeNormals(m);
  } else if (!error[0]) {
    std::abort();  // a failure always says why
  }
  mglMeshFree(m);
  return 0;
}
