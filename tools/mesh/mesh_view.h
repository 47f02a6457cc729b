/* One view of a mesh, as mgl-mesh renders it: a camera framing the model's bounding
 * box from an azimuth and elevation, one or two directional lights, the mesh drawn
 * through vertex arrays, buffer objects or a display list, optionally a wireframe over
 * it. Plain GL 1.5 and static inline, like the drawing in <minigl/mesh.h>, so the tool,
 * the render test (miniGL against Mesa) and the benchmark all draw exactly this. */
#ifndef MGL_MESH_VIEW_H
#define MGL_MESH_VIEW_H

#include "../../include/minigl/mesh.h"

#include <math.h>

typedef enum { MGL_VIEW_ARRAYS, MGL_VIEW_BUFFERS, MGL_VIEW_LIST } mglViewDraw;

typedef struct mglMeshView {
  float azimuth, elevation;  /* degrees: around the y axis, then up towards it */
  int lights;                /* 1 or 2 */
  int wireframe;             /* black edges over the lit fill */
  float background[4];
  mglViewDraw draw;
  const GLuint *textures;    /* per material (mglMeshCreateTextures), or NULL: untextured */
} mglMeshView;

static inline mglMeshView mglMeshViewDefault(void) {
  mglMeshView v = {30.0f, 20.0f, 2, 0, {0.15f, 0.17f, 0.2f, 1.0f}, MGL_VIEW_BUFFERS, NULL};
  return v;
}

/* What a view's drawing needs kept between frames: the buffers or the list. */
typedef struct mglMeshViewState {
  mglMeshBuffers buffers;
  GLuint list;
  int ready;
} mglMeshViewState;

static inline void mglMeshViewDraw_(const mglMesh *m, const mglMeshView *v, mglMeshViewState *s, int materials) {
  if (!s->ready) {
    if (v->draw == MGL_VIEW_BUFFERS) mglMeshUpload(m, &s->buffers);
    if (v->draw == MGL_VIEW_LIST) s->list = mglMeshCompileListTextured(m, v->textures);
    s->ready = 1;
  }
  if (v->draw == MGL_VIEW_BUFFERS) mglMeshDrawBuffersTextured(m, &s->buffers, materials, materials ? v->textures : NULL);
  else if (v->draw == MGL_VIEW_LIST && materials) glCallList(s->list);
  else mglMeshDrawArraysTextured(m, materials, materials ? v->textures : NULL);
}

/* Sets all the state the view needs (viewport of width x height, camera, lights,
 * material, clear colour): everything but the clear and the drawing. */
static inline void mglMeshViewSetup(const mglMesh *m, const mglMeshView *v, int width, int height) {
  static const GLfloat key[4] = {-0.5f, 0.8f, 1.0f, 0.0f}, fill[4] = {1.0f, 0.2f, 0.4f, 0.0f};
  static const GLfloat white[4] = {1, 1, 1, 1}, dim[4] = {0.35f, 0.35f, 0.4f, 1}, none[4] = {0, 0, 0, 1};
  static const GLfloat grey[4] = {0.8f, 0.8f, 0.8f, 1}, spec[4] = {0.3f, 0.3f, 0.3f, 1}, ambient[4] = {0.15f, 0.15f, 0.15f, 1};
  float lo[3], hi[3], c[3];
  double r;
  double aspect = height > 0 ? (double)width / height : 1.0, d, n, f, t;
  int k;
  mglMeshBounds(m, lo, hi);
  for (k = 0; k < 3; ++k) c[k] = 0.5f * (lo[k] + hi[k]);
  {
    double s = 0.0;
    for (k = 0; k < 3; ++k) s += ((double)hi[k] - lo[k]) * ((double)hi[k] - lo[k]);
    r = 0.5 * sqrt(s);
  }
  if (!(r > 1e-20) || !isfinite(r)) r = 1.0; /* a point, or infinite or NaN coordinates */
  /* A 30-degree vertical field of view. The distance is the least at which every vertex,
   * turned to the view, projects inside it (with a 5 % margin); near and far planes
   * enclose the bounding sphere. */
  t = tan(15.0 * 3.14159265358979323846 / 180.0);
  {
    const double ay = -v->azimuth * 3.14159265358979323846 / 180.0, ex = v->elevation * 3.14159265358979323846 / 180.0;
    const double ca = cos(ay), sa = sin(ay), ce = cos(ex), se = sin(ex);
    unsigned i;
    d = 0.0;
    for (i = 0; i < m->vertex_count; ++i) {
      const float *p = m->positions + 3 * (size_t)i;
      const double x = p[0] - c[0], y = p[1] - c[1], z = p[2] - c[2];
      const double x1 = x * ca + z * sa, z1 = -x * sa + z * ca;
      const double y2 = y * ce - z1 * se, z2 = y * se + z1 * ce;
      const double need_x = z2 + fabs(x1) / (t * aspect), need_y = z2 + fabs(y2) / t;
      if (need_x > d) d = need_x;
      if (need_y > d) d = need_y;
    }
    d *= 1.05;
    if (!(d > 1.2 * r) || !isfinite(d)) d = 1.2 * r; /* the whole sphere stays beyond the near plane */
  }
  n = d - 1.1 * r;
  if (n < d * 0.01) n = d * 0.01;
  f = d + 1.1 * r;
  if (!(f > n)) f = 2.0 * n; /* glFrustum needs far beyond near */
  glViewport(0, 0, width, height);
  glClearColor(v->background[0], v->background[1], v->background[2], v->background[3]);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-n * t * aspect, n * t * aspect, -n * t, n * t, n, f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* Lights in eye coordinates: the key from the upper left, the fill from the right. */
  glLightfv(GL_LIGHT0, GL_POSITION, key);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT1, GL_POSITION, fill);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glTranslated(0, 0, -d);
  glRotatef(v->elevation, 1, 0, 0);
  glRotatef(-v->azimuth, 0, 1, 0);
  glTranslatef(-c[0], -c[1], -c[2]);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  if (v->lights > 1) glEnable(GL_LIGHT1);
  else glDisable(GL_LIGHT1);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glColor4fv(grey);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

/* The model, after mglMeshViewSetup: the lit fill, then the wireframe over it. */
static inline void mglMeshViewDraw(const mglMesh *m, const mglMeshView *v, mglMeshViewState *s) {
  static const GLfloat grey[4] = {0.8f, 0.8f, 0.8f, 1};
  if (v->wireframe) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  mglMeshViewDraw_(m, v, s, 1);
  if (v->wireframe) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor4f(0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    mglMeshViewDraw_(m, v, s, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_LIGHTING);
    glColor4fv(grey);
  }
}

/* One whole frame: setup, clear, draw. */
static inline void mglMeshViewRender(const mglMesh *m, const mglMeshView *v, mglMeshViewState *s, int width, int height) {
  mglMeshViewSetup(m, v, width, height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  mglMeshViewDraw(m, v, s);
}

static inline void mglMeshViewRelease(mglMeshViewState *s) {
  if (!s->ready) return;
  if (s->buffers.buffers[0]) mglMeshDeleteBuffers(&s->buffers);
  if (s->list) glDeleteLists(s->list, 1);
  s->ready = 0;
}

#endif /* MGL_MESH_VIEW_H */
