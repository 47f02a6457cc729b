/* miniGL meshes: Wavefront OBJ loading, the textbook's primitives (chapter 6: cube,
 * pyramid, cylinder, cone, UV sphere, icosphere, torus, disk), its measurements
 * (surface area, volume, centroid, bounding box) and drawing through vertex arrays,
 * buffer objects or a display list.
 *
 * Loading, generating and measuring need no GL and live in libminigl_mesh. Drawing is
 * plain GL 1.5 and defined here, static inline, so that it compiles against whichever
 * <GL/gl.h> the including file sees: miniGL's, or Mesa's (that is how the benchmarks
 * draw the same mesh through both). It includes <GL/gl.h> with GL_GLEXT_PROTOTYPES
 * defined, since Mesa's header declares the GL 1.5 buffer calls only then: include it
 * first, or define GL_GLEXT_PROTOTYPES before your own #include <GL/gl.h>.
 * MGL_MESH_NO_GL leaves the drawing out.
 *
 * A mesh is indexed triangles over one vertex per distinct position/normal/texture
 * coordinate combination, split into groups (OBJ "g"/"o" and "usemtl" runs), each with
 * a material. Triangles wind counter-clockwise seen from outside. */
#ifndef MINIGL_MESH_H
#define MINIGL_MESH_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) || !defined(__GNUC__)
#define MGL_MESH_API
#else
#define MGL_MESH_API __attribute__((visibility("default")))
#endif

typedef struct mglMeshMaterial {
  char name[64];
  float diffuse[4];   /* Kd and d (opacity); (0.8, 0.8, 0.8, 1) when none is given */
  char texture[256];  /* map_Kd's image file, relative to the OBJ file's directory (as
                         written when absolute), or "" */
} mglMeshMaterial;

typedef struct mglMeshGroup {
  char name[64];             /* the OBJ group or object name, "" before any */
  unsigned first_triangle;   /* triangles first_triangle .. first_triangle + triangle_count - 1 */
  unsigned triangle_count;
  int material;              /* index into materials, or -1 */
} mglMeshGroup;

typedef struct mglMesh {
  unsigned vertex_count;
  float *positions;          /* 3 per vertex */
  float *normals;            /* 3 per vertex; from the file, else computed (area-weighted, smooth) */
  float *texcoords;          /* 2 per vertex, or NULL when the mesh has none */
  unsigned triangle_count;
  unsigned *indices;         /* 3 per triangle */
  unsigned group_count;
  mglMeshGroup *groups;
  unsigned material_count;
  mglMeshMaterial *materials;
  char warning[256];         /* the first thing loading passed over (a missing .mtl), or "" */
} mglMesh;

/* Reads an OBJ file (and the .mtl files it names, relative to it). On failure returns
 * NULL and writes "FILE:LINE: what is wrong" into error (error_size bytes, may be 0). */
MGL_MESH_API mglMesh *mglMeshLoadOBJ(const char *path, char *error, size_t error_size);
/* The same from memory; `name` is used in messages and `directory` (or NULL: none) to
 * find .mtl files. Any bytes are accepted: malformed input gives NULL and a message. */
MGL_MESH_API mglMesh *mglMeshParseOBJ(const char *text, size_t length, const char *name, const char *directory,
                                      char *error, size_t error_size);
MGL_MESH_API void mglMeshFree(mglMesh *mesh);

/* Primitives, centred on the origin, with normals and texture coordinates. Slices go
 * around the y axis, stacks along it (the disk lies in the z = 0 plane, facing +z).
 * Counts below their minimum (3 slices, 2 stacks, 3 sides and rings) are raised to it;
 * NULL only when memory runs out. */
MGL_MESH_API mglMesh *mglMeshCube(float size);
MGL_MESH_API mglMesh *mglMeshPyramid(float base, float height);
MGL_MESH_API mglMesh *mglMeshCylinder(float radius, float height, unsigned slices);
MGL_MESH_API mglMesh *mglMeshCone(float radius, float height, unsigned slices);
MGL_MESH_API mglMesh *mglMeshUVSphere(float radius, unsigned slices, unsigned stacks);
MGL_MESH_API mglMesh *mglMeshIcosphere(float radius, unsigned subdivisions); /* 20 * 4^n triangles, n <= 10 */
MGL_MESH_API mglMesh *mglMeshTorus(float major_radius, float minor_radius, unsigned sides, unsigned rings);
MGL_MESH_API mglMesh *mglMeshDisk(float inner_radius, float outer_radius, unsigned slices);

/* Measurements. Volume is that enclosed by a closed mesh (signed: negative when it
 * winds inward); the centroid is the area-weighted centre of the surface. */
MGL_MESH_API double mglMeshArea(const mglMesh *mesh);
MGL_MESH_API double mglMeshVolume(const mglMesh *mesh);
MGL_MESH_API void mglMeshCentroid(const mglMesh *mesh, double centroid[3]);
MGL_MESH_API void mglMeshBounds(const mglMesh *mesh, float min[3], float max[3]);
/* Replaces the normals with area-weighted smooth normals of the triangles. */
MGL_MESH_API void mglMeshComputeNormals(mglMesh *mesh);

#ifdef __cplusplus
}
#endif

/* ---- Drawing (GL 1.5, compiled against the includer's GL) ---- */
#ifndef MGL_MESH_NO_GL
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES /* Mesa's <GL/gl.h> declares the GL 1.5 buffer calls only so */
#endif
#include <GL/gl.h>
#include <stdlib.h>

/* Textures (map_Kd). libminigl_mesh reads no image files: the caller decodes each
 * material's image (mgl-mesh uses libpng) into 8-bit RGBA, rows top first as image files
 * store them, and mglMeshCreateTextures makes texture object textures[i] of material i
 * (0 where images[i].rgba is NULL): rows flipped, so that an OBJ file's vt v = 0 is the
 * image's bottom row, sizes that are not powers of two resampled (nearest) to the next
 * power of two (GL 1.5 section 3.8.1), LINEAR filtering, REPEAT. The drawing below
 * modulates the material's colour, lit or not, by the texture (OBJ's Kd times map_Kd). */
typedef struct mglMeshImage {
  int width, height;
  const unsigned char *rgba; /* width * height * 4 bytes, top row first; NULL: no image */
} mglMeshImage;

static inline int mglMeshPowerOfTwo_(int n) {
  int p = 1;
  while (p < n && p < 4096) p *= 2;
  return p;
}

static inline void mglMeshCreateTextures(const mglMesh *m, const mglMeshImage *images, GLuint *textures) {
  unsigned i;
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  for (i = 0; i < m->material_count; ++i) {
    const mglMeshImage *im = &images[i];
    textures[i] = 0;
    if (!im->rgba || im->width <= 0 || im->height <= 0) continue;
    {
      const int w = mglMeshPowerOfTwo_(im->width), h = mglMeshPowerOfTwo_(im->height);
      unsigned char *t = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
      GLint saved = 0;
      int x, y, c;
      if (!t) continue;
      for (y = 0; y < h; ++y) {
        const int sy = im->height - 1 - (int)((long long)y * im->height / h);
        for (x = 0; x < w; ++x) {
          const int sx = (int)((long long)x * im->width / w);
          for (c = 0; c < 4; ++c) t[((size_t)y * w + x) * 4 + c] = im->rgba[((size_t)sy * im->width + sx) * 4 + c];
        }
      }
      glGetIntegerv(GL_TEXTURE_BINDING_2D, &saved);
      glGenTextures(1, &textures[i]);
      glBindTexture(GL_TEXTURE_2D, textures[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
      glBindTexture(GL_TEXTURE_2D, (GLuint)saved);
      free(t);
    }
  }
  glPopClientAttrib();
}

static inline void mglMeshDeleteTextures(const mglMesh *m, GLuint *textures) {
  unsigned i;
  for (i = 0; i < m->material_count; ++i)
    if (textures[i]) glDeleteTextures(1, &textures[i]), textures[i] = 0;
}

/* Per group: the material's diffuse colour as the current colour and as the ambient and
 * diffuse material, so it shows lit or unlit; its texture, if `textures` has one. */
static inline void mglMeshApplyMaterial_(const mglMesh *m, const mglMeshGroup *g, const GLuint *textures) {
  const int has = g->material >= 0 && (unsigned)g->material < m->material_count;
  if (has) {
    const float *c = m->materials[g->material].diffuse;
    glColor4fv(c);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
  }
  if (!textures) return;
  if (has && textures[g->material] && m->texcoords) {
    glBindTexture(GL_TEXTURE_2D, textures[g->material]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
  } else {
    glDisable(GL_TEXTURE_2D);
  }
}

/* indices: the client array, or NULL for offsets into the bound element buffer. */
static inline void mglMeshDrawGroups_(const mglMesh *m, const unsigned *indices, int materials,
                                      const GLuint *textures) {
  unsigned i;
  for (i = 0; i < m->group_count; ++i) {
    const mglMeshGroup *g = &m->groups[i];
    const size_t first = 3 * (size_t)g->first_triangle;
    if (!g->triangle_count) continue;
    if (materials) mglMeshApplyMaterial_(m, g, textures);
    glDrawElements(GL_TRIANGLES, (GLsizei)(3 * g->triangle_count), GL_UNSIGNED_INT,
                   indices ? (const void *)(indices + first) : (const void *)(first * sizeof(unsigned)));
  }
  if (materials && textures) glDisable(GL_TEXTURE_2D);
}

/* Client vertex arrays: one glDrawElements per group, each group's material applied
 * unless `materials` is 0 (drawing in one colour, as a wireframe over the model), with
 * its texture when `textures` (from mglMeshCreateTextures, or NULL) has one. */
static inline void mglMeshDrawArraysTextured(const mglMesh *m, int materials, const GLuint *textures) {
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, m->positions);
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, m->normals);
  if (m->texcoords) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, m->texcoords);
  }
  mglMeshDrawGroups_(m, m->indices, materials, textures);
  glPopClientAttrib();
}

static inline void mglMeshDrawArraysWith(const mglMesh *m, int materials) { mglMeshDrawArraysTextured(m, materials, NULL); }
static inline void mglMeshDrawArrays(const mglMesh *m) { mglMeshDrawArraysWith(m, 1); }

/* Buffer objects: vertices (positions, normals, texture coordinates one after the other)
 * in buffers[0], indices in buffers[1]. */
typedef struct mglMeshBuffers {
  GLuint buffers[2];
} mglMeshBuffers;

static inline void mglMeshUpload(const mglMesh *m, mglMeshBuffers *b) {
  const size_t n = m->vertex_count, p = n * 3 * sizeof(float), t = m->texcoords ? n * 2 * sizeof(float) : 0;
  glGenBuffers(2, b->buffers);
  glBindBuffer(GL_ARRAY_BUFFER, b->buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(2 * p + t), NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)p, m->positions);
  glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)p, (GLsizeiptr)p, m->normals);
  if (t) glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(2 * p), (GLsizeiptr)t, m->texcoords);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b->buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(m->triangle_count * 3 * sizeof(unsigned)), m->indices, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

static inline void mglMeshDrawBuffersTextured(const mglMesh *m, const mglMeshBuffers *b, int materials,
                                              const GLuint *textures) {
  const size_t p = (size_t)m->vertex_count * 3 * sizeof(float);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glBindBuffer(GL_ARRAY_BUFFER, b->buffers[0]);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b->buffers[1]);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, (const void *)p);
  if (m->texcoords) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, (const void *)(2 * p));
  }
  mglMeshDrawGroups_(m, (const unsigned *)0, materials, textures);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glPopClientAttrib();
}

static inline void mglMeshDrawBuffersWith(const mglMesh *m, const mglMeshBuffers *b, int materials) {
  mglMeshDrawBuffersTextured(m, b, materials, NULL);
}
static inline void mglMeshDrawBuffers(const mglMesh *m, const mglMeshBuffers *b) { mglMeshDrawBuffersWith(m, b, 1); }

static inline void mglMeshDeleteBuffers(mglMeshBuffers *b) {
  glDeleteBuffers(2, b->buffers);
  b->buffers[0] = b->buffers[1] = 0;
}

/* A display list of the vertex-array drawing (the arrays are read when it compiles),
 * binding `textures` (or NULL) as it goes. */
static inline GLuint mglMeshCompileListTextured(const mglMesh *m, const GLuint *textures) {
  GLuint list = glGenLists(1);
  if (list) {
    glNewList(list, GL_COMPILE);
    mglMeshDrawArraysTextured(m, 1, textures);
    glEndList();
  }
  return list;
}
static inline GLuint mglMeshCompileList(const mglMesh *m) { return mglMeshCompileListTextured(m, NULL); }
#endif /* MGL_MESH_NO_GL */

#endif /* MINIGL_MESH_H */
