/* <minigl/mesh.h> from C (C99, -pedantic): an OBJ file and a primitive, measured, and
   drawn through vertex arrays, buffer objects and a display list into a miniGL context. */
#include <minigl/mesh.h>
#include <minigl/minigl.h>

#include <stdio.h>

int main(int argc, char **argv) {
  char error[256];
  mglMesh *boxes, *torus;
  mglMeshBuffers buffers;
  MGLconfig config;
  MGLcontext *ctx;
  GLuint list;
  double c[3];
  if (argc != 2) return 2;
  boxes = mglMeshLoadOBJ(argv[1], error, sizeof error);
  if (!boxes) {
    fprintf(stderr, "%s\n", error);
    return 1;
  }
  torus = mglMeshTorus(1.0f, 0.25f, 12, 24);
  mglMeshCentroid(boxes, c);
  printf("%u triangles, area %g, volume %g, centroid (%g, %g, %g); torus %u triangles\n", boxes->triangle_count,
         mglMeshArea(boxes), mglMeshVolume(boxes), c[0], c[1], c[2], torus->triangle_count);
  mglDefaultConfig(&config);
  ctx = mglCreateContext(&config);
  if (!ctx || !mglMakeCurrent(ctx, NULL, 64, 64)) return 1;
  glOrtho(-3, 3, -3, 3, -3, 3);
  mglMeshDrawArrays(boxes);
  mglMeshUpload(torus, &buffers);
  mglMeshDrawBuffers(torus, &buffers);
  mglMeshDeleteBuffers(&buffers);
  list = mglMeshCompileList(torus);
  glCallList(list);
  glDeleteLists(list, 1);
  printf("GL error 0x%04x\n", (unsigned)glGetError());
  mglMakeCurrent(NULL, NULL, 0, 0);
  mglDestroyContext(ctx);
  mglMeshFree(boxes);
  mglMeshFree(torus);
  return 0;
}
