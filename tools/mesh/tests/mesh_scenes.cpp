// The mesh tool's view (mesh_view.h) as scenes, compiled against miniGL and against
// Mesa: every primitive, the three drawing paths, the wireframe over the fill, and an
// OBJ file with groups and materials. The meshes come from libminigl_mesh, which has no
// GL in it, so both sides draw the same vertices.
#include "../mesh_view.h"  // <minigl/mesh.h>, then <GL/gl.h> with the GL 1.5 prototypes
#include "../mesh_png.h"
#include "scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

void draw(mglMesh* m, mglViewDraw how, int wireframe, float azimuth, const mgl::harness::SceneParams& p,
          const GLuint* textures = nullptr) {
  // A mesh that failed to load would leave both sides' images blank, and equal.
  if (!m) {
    std::fprintf(stderr, "mesh scene: the mesh did not load\n");
    std::abort();
  }
  mglMeshView v = mglMeshViewDefault();
  v.draw = how;
  v.wireframe = wireframe;
  v.azimuth = azimuth;
  v.textures = textures;
  mglMeshViewState s{};
  mglMeshViewRender(m, &v, &s, p.width, p.height);
  glFinish();
  mglMeshViewRelease(&s);
  mglMeshFree(m);
}

}  // namespace

MGL_SCENE(mesh_cube, "mgl-mesh's view of the cube primitive, buffer objects") { draw(mglMeshCube(1.5f), MGL_VIEW_BUFFERS, 0, 30, p); }
MGL_SCENE(mesh_pyramid, "the pyramid primitive, vertex arrays") { draw(mglMeshPyramid(1.5f, 1.5f), MGL_VIEW_ARRAYS, 0, 30, p); }
MGL_SCENE(mesh_cylinder, "the cylinder primitive, display list") { draw(mglMeshCylinder(0.7f, 1.6f, 48), MGL_VIEW_LIST, 0, 30, p); }
MGL_SCENE(mesh_cone, "the cone primitive, buffer objects") { draw(mglMeshCone(0.8f, 1.6f, 48), MGL_VIEW_BUFFERS, 0, 200, p); }
MGL_SCENE(mesh_uvsphere, "the UV sphere primitive, buffer objects") { draw(mglMeshUVSphere(1, 48, 24), MGL_VIEW_BUFFERS, 0, 30, p); }
MGL_SCENE(mesh_icosphere, "the icosphere primitive (3 subdivisions), vertex arrays") { draw(mglMeshIcosphere(1, 3), MGL_VIEW_ARRAYS, 0, 30, p); }
MGL_SCENE(mesh_torus, "the torus primitive, buffer objects") { draw(mglMeshTorus(1, 0.35f, 32, 64), MGL_VIEW_BUFFERS, 0, 30, p); }
MGL_SCENE(mesh_disk, "the disk primitive, display list") { draw(mglMeshDisk(0.4f, 1, 48), MGL_VIEW_LIST, 0, 10, p); }
MGL_SCENE(mesh_torus_wireframe, "the torus with its wireframe over the fill (polygon offset, GL_LINE)") {
  draw(mglMeshTorus(1, 0.35f, 16, 24), MGL_VIEW_BUFFERS, 1, 30, p);
}
MGL_SCENE(mesh_obj_materials, "two_boxes.obj: two groups with .mtl colours, quads, negative indices") {
  char error[256];
  draw(mglMeshLoadOBJ(MGL_MESH_TEST_DIR "/models/two_boxes.obj", error, sizeof error), MGL_VIEW_BUFFERS, 1, 35, p);
}
// Seed 1: buffer objects, 2: vertex arrays, 3: a display list; 4: without the textures
// (the test checks that they show).
MGL_SCENE(mesh_obj_textured, "textured_box.obj: map_Kd (a 6x5 PNG beside the .mtl) on five faces, a plain sixth") {
  const char* path = MGL_MESH_TEST_DIR "/models/textured_box.obj";
  char error[256];
  mglMesh* m = mglMeshLoadOBJ(path, error, sizeof error);
  if (!m) return;
  const mgl_mesh_png::Images images = mgl_mesh_png::read_images(m, path);
  std::vector<GLuint> textures(m->material_count, 0);
  if (p.seed != 4) mglMeshCreateTextures(m, images.images.data(), textures.data());
  const mglViewDraw how[] = {MGL_VIEW_BUFFERS, MGL_VIEW_ARRAYS, MGL_VIEW_LIST, MGL_VIEW_BUFFERS};
  draw(m, how[(p.seed - 1) % 4], 0, 35, p, textures.data());  // frees the mesh
  glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
}
