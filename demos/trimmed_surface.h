/* The trimmed NURBS surfaces drawn by the demo (demos/trimmed_nurbs.c), the GLU tests
 * (tests/glu: against Mesa with Debian's libGLU, and call for call against libGLU) and
 * the bench (nurbs_trimmed), written once. C and C++; each program hands the data to
 * its own GLU entry points.
 *
 * The wave: a bicubic surface of 3x2 patches over [0, 3] x [0, 3], trimmed as the Red
 * Book's trim.c trims its patch: the domain's border counter-clockwise, a hole of a
 * cubic NURBS arc closed by a polyline (clockwise), and an island in the hole
 * (counter-clockwise again).
 *
 * The hill: the Red Book's surface.c patch (one bicubic Bezier patch over [0, 1]^2) with
 * trim.c's border and hole. */
#ifndef MGL_DEMOS_TRIMMED_SURFACE_H
#define MGL_DEMOS_TRIMMED_SURFACE_H

#include <GL/gl.h>

typedef struct {
  GLfloat s_knots[10], t_knots[9]; /* order 4 both ways */
  GLfloat ctl[6][5][3];            /* s stride 5 * 3, t stride 3 */
  GLfloat border[5][2];
  GLfloat arc_knots[8], arc[4][2]; /* the hole: the arc, then back */
  GLfloat back[3][2];
  GLfloat island[4][2];
} MglTrimmedWave;

static inline void mgl_trimmed_wave(MglTrimmedWave *w) {
  static const GLfloat sk[10] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
  static const GLfloat tk[9] = {0, 0, 0, 0, 1.5f, 3, 3, 3, 3};
  static const GLfloat border[5][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 0}};
  static const GLfloat arc[4][2] = {{0.6f, 1.2f}, {0.8f, 2.6f}, {2.3f, 2.6f}, {2.4f, 1.2f}};
  static const GLfloat back[3][2] = {{2.4f, 1.2f}, {1.5f, 0.5f}, {0.6f, 1.2f}};
  static const GLfloat island[4][2] = {{1.3f, 1.5f}, {1.8f, 1.5f}, {1.55f, 2.1f}, {1.3f, 1.5f}};
  int i, j;
  for (i = 0; i < 10; ++i) w->s_knots[i] = sk[i];
  for (i = 0; i < 9; ++i) w->t_knots[i] = tk[i];
  for (i = 0; i < 8; ++i) w->arc_knots[i] = i < 4 ? 0.0f : 1.0f;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 5; ++j) {
      w->ctl[i][j][0] = -2.0f + 0.8f * (GLfloat)i;
      w->ctl[i][j][1] = -1.6f + 0.8f * (GLfloat)j;
      w->ctl[i][j][2] = ((i + j) % 3 == 0 ? 1.2f : -0.4f) * (i == 0 || i == 5 ? 0.3f : 1.0f);
    }
  for (i = 0; i < 5; ++i) w->border[i][0] = border[i][0], w->border[i][1] = border[i][1];
  for (i = 0; i < 4; ++i) w->arc[i][0] = arc[i][0], w->arc[i][1] = arc[i][1];
  for (i = 0; i < 3; ++i) w->back[i][0] = back[i][0], w->back[i][1] = back[i][1];
  for (i = 0; i < 4; ++i) w->island[i][0] = island[i][0], w->island[i][1] = island[i][1];
}

typedef struct {
  GLfloat knots[8]; /* both directions, and the hole's arc */
  GLfloat ctl[4][4][3];
  GLfloat border[5][2];
  GLfloat arc[4][2];
  GLfloat back[3][2];
} MglTrimmedHill;

static inline void mgl_trimmed_hill(MglTrimmedHill *h) {
  static const GLfloat border[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  static const GLfloat arc[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
  static const GLfloat back[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
  int u, v, i;
  for (i = 0; i < 8; ++i) h->knots[i] = i < 4 ? 0.0f : 1.0f;
  for (u = 0; u < 4; ++u)
    for (v = 0; v < 4; ++v) {
      h->ctl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      h->ctl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      h->ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
    }
  for (i = 0; i < 5; ++i) h->border[i][0] = border[i][0], h->border[i][1] = border[i][1];
  for (i = 0; i < 4; ++i) h->arc[i][0] = arc[i][0], h->arc[i][1] = arc[i][1];
  for (i = 0; i < 3; ++i) h->back[i][0] = back[i][0], h->back[i][1] = back[i][1];
}

#endif
