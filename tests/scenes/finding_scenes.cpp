// Scenes of #19's findings (textbook programs and the random-state scenes): where Mesa
// departs from GL 1.5, each draws the finding's calls so that the gallery shows the two
// sides and the figures in tests/render/expected-differences.txt can be measured again
// (render_compare NAME); where miniGL was wrong, the scene failed before its fix.
// tests/render/random_state_test.cpp checks both kinds ([random-findings]).
#define GL_GLEXT_PROTOTYPES 1  // Mesa's side: glMultiDrawArrays (GL 1.4) is in glext.h
#include <GL/gl.h>

#include "scene.hpp"
#include "scene_util.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

// The Red Book's colormat.c: GL_COLOR_MATERIAL enabled after glMaterial, the current
// colour left at its default white; a head-on lit quad. § 2.14.3: once enabled, the
// tracked diffuse is the current colour (1.0); Mesa keeps the glMaterial value (0.5).
MGL_SCENE(finding_color_material_after_material, "GL_COLOR_MATERIAL enabled after glMaterial (colormat.c)") {
  clear_to(0.0f, 0.0f, 0.0f);
  const GLfloat diffuse[] = {0.5f, 0.5f, 0.5f, 1.0f}, specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  GLfloat now[4] = {};
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, now);
  for (GLfloat v : now) record(p, v);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glVertex2f(-0.8f, -0.8f);
  glVertex2f(0.8f, -0.8f);
  glVertex2f(0.8f, 0.8f);
  glVertex2f(-0.8f, 0.8f);
  glEnd();
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
}

// glRect under flat lighting with a local light, so each corner's lit colour differs:
// § 2.9 makes a rect a polygon, whose flat colour is its first vertex's (table 2.2);
// Mesa draws it as GL_QUADS, whose flat colour is the fourth's.
MGL_SCENE(finding_rect_flat_lit, "glRect under flat lighting with a local light") {
  clear_to(0.0f, 0.0f, 0.0f);
  const GLfloat position[] = {-0.9f, -0.9f, 0.3f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glRectf(-0.9f, -0.9f, -0.1f, -0.1f);
  glRectf(0.1f, 0.1f, 0.9f, 0.9f);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_LIGHTING);
}

// glMultiDrawArrays(GL_QUADS) with counts that leave incomplete quads (5, 8, 7 over 24
// vertices), compiled into a list and called: § 5.4 makes the list draw what the direct
// call draws (its left half here); Mesa's list draws more.
MGL_SCENE(finding_multidraw_quads_list, "glMultiDrawArrays(GL_QUADS) with incomplete quads, direct and in a list") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  GLfloat pos[24][2];
  for (int i = 0; i < 24; ++i) {
    const int q = i / 4, c = i % 4;
    const float x = static_cast<float>(q % 3) * 0.15f, y = static_cast<float>(q / 3) * 0.3f;
    pos[i][0] = (x + (c == 1 || c == 2 ? 0.12f : 0.0f)) * static_cast<float>(p.width);
    pos[i][1] = (y + (c >= 2 ? 0.25f : 0.0f)) * static_cast<float>(p.height);
  }
  static const GLint firsts[3] = {0, 5, 13};
  static const GLsizei counts[3] = {5, 8, 7};
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor3f(1.0f, 0.5f, 0.2f);
  glMultiDrawArrays(GL_QUADS, firsts, counts, 3);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMultiDrawArrays(GL_QUADS, firsts, counts, 3);
  glEndList();
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.5f * static_cast<float>(p.width), 0.0f, 0.0f);
  glColor3f(0.2f, 0.6f, 1.0f);
  glCallList(list);
  glDeleteLists(list, 1);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Two-sided lighting with colour material tracking the back face only: a back-facing
// triangle lit head-on, front diffuse green, back diffuse blue, the tracked colour red.
// § 2.14.3 makes the back diffuse red, so the face is red. Mesa 22.3.6's fixed-function
// vertex program (ffvertex_prog.c, back-face lighting) multiplies the light by the
// tracked back material with write mask 1 (x only) when the colour comes per vertex, so
// only red is the product and the other channels keep what the temporary held before.
MGL_SCENE(finding_color_material_back_only, "two-sided lighting, glColorMaterial(GL_BACK, GL_DIFFUSE)") {
  clear_to(0.0f, 0.0f, 0.0f);
  const GLfloat green[] = {0.0f, 1.0f, 0.0f, 1.0f}, blue[] = {0.0f, 0.0f, 1.0f, 1.0f};
  const GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f}, position[] = {0.0f, 0.0f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
  glMaterialfv(GL_BACK, GL_DIFFUSE, blue);
  glColorMaterial(GL_BACK, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glNormal3f(0.0f, 0.0f, -1.0f);  // back faces light with the reversed normal, toward the light
  glBegin(GL_TRIANGLES);          // clockwise: back-facing
  const GLfloat corners[3][2] = {{-0.8f, -0.8f}, {-0.8f, 0.8f}, {0.8f, 0.8f}};
  for (const auto& c : corners) {
    glColor3f(1.0f, 0.0f, 0.0f);  // a colour per vertex: Mesa's program then reads it as an input
    glVertex2fv(c);
  }
  glEnd();
  GLfloat now[4] = {};
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, now);
  for (GLfloat v : now) record(p, v);
  glDisable(GL_COLOR_MATERIAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glDisable(GL_LIGHTING);
}

// GL_LINE_SMOOTH with one face filled and the other drawn as lines (the random-state
// scenes, seed 234): three triangles in one glBegin/glEnd, the first and last clockwise
// (back faces, GL_FILL), the middle one counter-clockwise (front, GL_LINE), no blending,
// alpha read back. § 3.5's filled polygons have no line coverage, so both filled
// triangles keep alpha 1. Mesa 22.3.6's draw module binds its aaline fragment shader at
// the first smooth line of a draw and keeps it until the draw ends, so the filled
// triangle after the outline gets the coverage of a line it is not (all of the draw's
// primitives do, measured: the filled triangle before the outline too, and points of
// GL_POINT faces are lost).
MGL_SCENE(finding_smooth_lines_filled_faces, "GL_LINE_SMOOTH, front faces GL_LINE, back faces GL_FILL, one draw") {
  clear_to(0.0f, 0.0f, 0.0f);
  // Seeds 3 and 4: the same with front faces GL_POINT and GL_POINT_SMOOTH (size 4);
  // seed 5: smooth lines, the back faces GL_POINT instead of GL_FILL.
  const bool points = p.seed == 3 || p.seed == 4;
  glPolygonMode(GL_FRONT, points ? GL_POINT : GL_LINE);
  glPolygonMode(GL_BACK, p.seed == 5 ? GL_POINT : GL_FILL);
  glEnable(points ? GL_POINT_SMOOTH : GL_LINE_SMOOTH);
  glPointSize(4.0f);
  // Seeds 2 and 4: the outline (or corners) alone.
  const bool filled = p.seed != 2 && p.seed != 4;
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.5f, 0.2f);
  if (filled) glVertex2f(-0.9f, -0.9f), glVertex2f(-0.9f, -0.1f), glVertex2f(-0.1f, -0.9f);  // clockwise
  glColor3f(0.2f, 0.9f, 0.5f);
  glVertex2f(0.1f, -0.9f), glVertex2f(0.9f, -0.9f), glVertex2f(0.5f, -0.1f);  // counter-clockwise
  glColor3f(0.3f, 0.4f, 0.9f);
  if (filled) glVertex2f(-0.9f, 0.1f), glVertex2f(-0.9f, 0.9f), glVertex2f(0.8f, 0.5f);  // clockwise
  glEnd();
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POINT_SMOOTH);
  glPointSize(1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

// Bitmaps under fog (the random-state scenes' group of every feature). § 3.10 fogs a
// bitmap's fragments with the raster distance; Mesa 22.3.6 draws the bitmap as a quad
// whose vertex shader writes no fog coordinate, so the fog factor is that of coordinate
// 0, as it is for glDrawPixels (expected-differences.txt, pixel-rectangle-fog). Seed 1: LINEAR
// from -1 to 1 (f = 0.5), seed 2: LINEAR from 2 to 1 (f clamped to 0), seed 3: EXP
// (f = 1); the raster position is 2 units from the eye, where § 3.10 would give 0, 0
// and e^-1.4.
MGL_SCENE(finding_bitmap_fog, "glBitmap under GL_FOG (LINEAR, EXP), the raster position 2 units away") {
  clear_to(0.1f, 0.1f, 0.1f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 4.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat fog_color[4] = {0.0f, 0.2f, 1.0f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogi(GL_FOG_MODE, p.seed == 3 ? GL_EXP : GL_LINEAR);
  glFogf(GL_FOG_DENSITY, 0.7f);
  glFogf(GL_FOG_START, p.seed == 2 ? 2.0f : -1.0f);
  glFogf(GL_FOG_END, 1.0f);
  glEnable(GL_FOG);
  std::vector<GLubyte> bits(4 * 24);
  for (std::size_t i = 0; i < bits.size(); ++i) bits[i] = static_cast<GLubyte>(0x5A ^ (i * 37));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1.0f, 0.8f, 0.2f);
  glRasterPos3f(-1.5f, -1.5f, -2.0f);
  for (int i = 0; i < 5; ++i) glBitmap(32, 24, 0.0f, 0.0f, 0.0f, static_cast<float>(p.height) / 6.0f, bits.data());
  glFlush();
  glDisable(GL_FOG);
}

// A textured bitmap after a draw that gave unit 0 its coordinates from an array. § 3.7
// textures a bitmap's fragments at the raster position's coordinates (0.25, 0.25): one
// texel of the 2x2 texture. Mesa 22.3.6's fixed-function fragment program reads the
// coordinates of a unit whose coordinates the last draw varied (or that has texgen or a
// texture matrix) from the varying, and the bitmap quad's vertex shader writes there the
// quad's own coordinates over its bitmap cache (st_cb_bitmap.c): the bitmap is painted
// with the texture stretched over the 512x32 cache (expected-differences.txt,
// bitmap-texture-coordinates). Seed 2: no array, a texture matrix instead (a translation
// by (0.5, 0.5): the raster position's coordinates are (0.75, 0.75)).
MGL_SCENE(finding_bitmap_textured_varying, "glBitmap textured after a texture-coordinate array draw") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  const GLuint tex = bind_quad_texture(GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  if (p.seed == 2) {
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
  } else {
    // A small triangle in a corner, its coordinates from an array.
    const GLfloat v[6] = {0.0f, 0.0f, 0.1f * w, 0.0f, 0.0f, 0.1f * h};
    const GLfloat t[6] = {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glTexCoordPointer(2, GL_FLOAT, 0, t);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  std::vector<GLubyte> bits(4 * 32, 0xFF);  // a solid 32x32 bitmap
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexCoord2f(0.25f, 0.25f);
  glRasterPos2f(0.2f * w, 0.2f * h);
  for (int i = 0; i < 4; ++i) glBitmap(32, 32, 0.0f, 0.0f, 40.0f, 0.0f, bits.data());
  glFlush();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glDeleteTextures(1, &tex);
}

// Overlapping bitmaps under additive blending. § 3.7: each glBitmap generates its own
// fragments, so where two bitmaps overlap the colour is blended twice. Mesa 22.3.6 ORs the
// bits of consecutive bitmaps of one raster colour and depth into its 512x32 bitmap
// cache (st_cb_bitmap.c, accum_bitmap) and draws the cache once, so an overlap is drawn
// once (expected-differences.txt, bitmap-cache-overlap). Seed 2: a glFlush after each
// glBitmap, which draws Mesa's cache bitmap by bitmap.
MGL_SCENE(finding_bitmap_overlap, "overlapping glBitmap calls under GL_ONE, GL_ONE blending") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  std::vector<GLubyte> bits(2 * 16, 0xFF);  // a solid 16x16 bitmap
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor4f(0.3f, 0.2f, 0.1f, 1.0f);
  glRasterPos2f(0.25f * static_cast<float>(p.width), 0.5f * static_cast<float>(p.height));
  for (int i = 0; i < 4; ++i) {
    glBitmap(16, 16, 0.0f, 0.0f, 8.0f, 4.0f, bits.data());  // each overlaps the one before
    if (p.seed == 2) glFlush();
  }
  glFlush();
  glDisable(GL_BLEND);
}

// Smooth GL_QUADS from glDrawArrays whose incomplete last quad lies outside the view
// volume (the random-state base group's seeds 1175, 3701, 9932, ...). Mesa's draw module
// trims the incomplete quad before it clip-tests the vertices, so no clipping is needed,
// the draw bypasses its pipeline and llvmpipe splits each quad along q0-q2; counting the
// trimmed vertices as clipped split them along q1-q3, and the colours of a quad with four
// different corners are interpolated over the other diagonal. Seed 2: the trailing
// vertices inside, seed 3: a user clip plane that only they cross.
MGL_SCENE(finding_quads_trailing_clipped, "smooth GL_QUADS, glDrawArrays, the incomplete last quad outside") {
  clear_to(0.0f, 0.0f, 0.0f);
  const float far = p.seed == 2 ? 0.5f : 3.0f;
  const GLfloat v[] = {-0.9f, -0.9f, 0.0f, -0.1f, -0.8f, 0.0f, -0.2f, -0.1f, 0.0f, -0.8f, -0.3f, 0.0f,  // quad 1
                       0.1f,  0.1f,  0.0f, 0.9f,  0.2f,  0.0f, 0.8f,  0.9f,  0.0f, 0.2f,  0.7f,  0.0f,  // quad 2
                       far,   far,   0.0f, -far,  far,   0.0f, far,   -far,  0.0f};                      // 3 left over
  const GLfloat c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0.2f, 0.2f, 0.2f,
                       1, 1, 1, 1, 1, 1, 1, 1, 1};
  glVertexPointer(3, GL_FLOAT, 0, v);
  glColorPointer(3, GL_FLOAT, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  const GLdouble plane[4] = {-1.0, -1.0, 0.0, 2.5};  // x + y <= 2.5
  if (p.seed == 3) glClipPlane(GL_CLIP_PLANE0, plane), glEnable(GL_CLIP_PLANE0);
  glDrawArrays(GL_QUADS, 0, 11);
  glDisable(GL_CLIP_PLANE0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

// Smooth filled GL_QUADS with GL_LINE_STIPPLE enabled (no line is drawn) and polygon
// offset (seed 1) or two-sided lighting (seed 2); seed 3 without either. llvmpipe leaves
// offset and two-sided colours to Mesa's draw module once its rasterizer state needs the
// module for line stipple or smooth points and lines (lp_state_rasterizer.c), and the
// module then runs the filled quads through its pipeline, which splits them along q1-q3
// (the random-state base group's seeds 2563, 6256, 6358, 6992, ...).
MGL_SCENE(finding_quads_stipple_offset, "smooth GL_QUADS with line stipple on, and polygon offset or two-sided lighting") {
  clear_to(0.0f, 0.0f, 0.0f);
  const GLfloat v[] = {-0.9f, -0.9f, 0.0f, -0.1f, -0.8f, 0.0f, -0.2f, -0.1f, 0.0f, -0.8f, -0.3f, 0.0f,
                       0.1f,  0.1f,  0.0f, 0.9f,  0.2f,  0.0f, 0.8f,  0.9f,  0.0f, 0.2f,  0.7f,  0.0f};
  const GLfloat c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0.2f, 0.2f, 0.2f};
  glVertexPointer(3, GL_FLOAT, 0, v);
  glColorPointer(3, GL_FLOAT, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0F0F);
  if (p.seed == 1) {
    glPolygonOffset(1.0f, 2.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
  }
  if (p.seed == 2) {
    // Lit by the ambient light alone, each vertex's colour through GL_AMBIENT_AND_DIFFUSE.
    const GLfloat ambient[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
  }
  glDrawArrays(GL_QUADS, 0, 8);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  const GLfloat default_ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, default_ambient);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_LINE_STIPPLE);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

// Filled triangles under a large polygon offset with GL_LINE_STIPPLE on (seed 1), off
// (seed 2) or on with the pattern 0xFFFF (seed 3), depth-tested against a plane at window depth 0.6. With line stipple on,
// llvmpipe leaves the offset to Mesa's draw module (lp_state_rasterizer.c), whose offset
// stage adds it to each vertex's z and clamps there (draw_pipe_offset.c), so a triangle
// whose corner passes 1 is interpolated from the clamped corner; llvmpipe's own setup
// offsets the depth plane (the random-state base group's seeds 676, 3874, 5604, 7154).
MGL_SCENE(finding_offset_draw_stage, "filled triangles, a large polygon offset, line stipple on or off, depth-tested") {
  clear_to(0.0f, 0.0f, 0.0f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);  // window z = (1 - z) / 2
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.2f, 0.2f, 0.6f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);  // z 0: window depth 0.5
  glDepthFunc(GL_LESS);
  glLineStipple(1, p.seed == 3 ? 0xFFFF : 0x0F0F);  // seed 3: a pattern of ones is no stipple to Mesa
  if (p.seed != 2) glEnable(GL_LINE_STIPPLE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0.5f, 1000000.0f);  // units * 2 / (2^24 - 1): about 0.12
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex3f(-0.9f, -0.9f, 0.9f), glVertex3f(0.9f, -0.7f, -0.95f), glVertex3f(-0.2f, 0.9f, 0.1f);
  glColor3f(0.0f, 0.9f, 0.3f);
  glVertex3f(0.9f, 0.9f, 0.95f), glVertex3f(-0.9f, 0.6f, 0.2f), glVertex3f(0.5f, -0.9f, -0.9f);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_LINE_STIPPLE);
  glLineStipple(1, 0xFFFF);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
}

// Smooth filled GL_QUADS from glDrawArrays with the culled face unfilled: back faces
// culled and GL_LINE (seed 1) or GL_POINT (seed 2), or front faces culled and GL_LINE with
// the quads facing back (seed 3). Mesa's state tracker gives a culled face the other
// face's mode (st_atom_rasterizer.c), so nothing unfilled is drawn, the draw bypasses
// its pipeline and llvmpipe splits the quads along q0-q2; miniGL took the unfilled mode
// as needing the pipeline and split them along q1-q3 (the random-state base group's seeds
// 1147, 2108, 2035, 2522, 5484, 7837, 8942).
MGL_SCENE(finding_quads_culled_unfilled, "smooth GL_QUADS, glDrawArrays, the culled face GL_LINE or GL_POINT") {
  clear_to(0.0f, 0.0f, 0.0f);
  const GLfloat v[] = {-0.9f, -0.9f, 0.0f, -0.1f, -0.8f, 0.0f, -0.2f, -0.1f, 0.0f, -0.8f, -0.3f, 0.0f,
                       0.1f,  0.1f,  0.0f, 0.9f,  0.2f,  0.0f, 0.8f,  0.9f,  0.0f, 0.2f,  0.7f,  0.0f};
  const GLfloat c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0.2f, 0.2f, 0.2f};
  glVertexPointer(3, GL_FLOAT, 0, v);
  glColorPointer(3, GL_FLOAT, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnable(GL_CULL_FACE);
  glPointSize(3.0f);
  if (p.seed == 3) {
    glFrontFace(GL_CW);
    glCullFace(GL_FRONT);
    glPolygonMode(GL_FRONT, GL_LINE);
  } else {
    glPolygonMode(GL_BACK, p.seed == 1 ? GL_LINE : GL_POINT);
  }
  glDrawArrays(GL_QUADS, 0, 8);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glDisable(GL_CULL_FACE);
  glPointSize(1.0f);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

// Two stippled line strips in two draws, the second's first segment wholly outside the
// view volume. Mesa's stipple stage keeps its counter from draw to draw and restarts it
// only at a line that starts a strip, or at a triangle or point that passes the stage
// (draw_pipe_stipple.c): the clipper drops the restarting segment, so the second strip
// continues the first's pattern (seed 1). Between them, filled triangles under polygon
// offset, which Mesa's draw pipeline sees, restart it (seed 2); filled triangles it does
// not see leave it (seed 3). (The random-state base group's seeds 2954 and 8309.)
MGL_SCENE(finding_stipple_counter_across_draws, "two stippled GL_LINE_STRIP draws, the second's first segment clipped") {
  clear_to(0.0f, 0.0f, 0.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x33F5);
  glColor3f(1.0f, 0.6f, 0.2f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(-0.9f, -0.9f), glVertex2f(0.83f, -0.6f), glVertex2f(-0.77f, -0.2f);
  glEnd();
  if (p.seed != 1) {
    if (p.seed == 2) glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glColor3f(0.2f, 0.2f, 0.7f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.5f, 0.5f), glVertex2f(0.9f, 0.5f), glVertex2f(0.7f, 0.9f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 0.0f);
  }
  glColor3f(0.3f, 1.0f, 0.5f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(-1.5f, 0.1f), glVertex2f(-1.2f, 0.8f), glVertex2f(-0.85f, 0.1f), glVertex2f(0.9f, 0.3f),
      glVertex2f(-0.6f, 0.85f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glLineStipple(1, 0xFFFF);
}

// Slivers whose third corner lies within 1/1024 of a pixel from the line through the
// other two, so that the sign of the triangle's area in floating point and the sign of
// its area once snapped to llvmpipe's 1/256-pixel grid differ: the first sliver is
// counter-clockwise (front) unsnapped and clockwise snapped, its mirror image the other
// way. Each draw runs through Mesa's draw pipeline, whose cull stage takes the facing
// from the floating-point determinant (draw_pipe_cull.c) for the unfilled stage, the
// two-side stage and culling; miniGL took it from the snapped area. Seed 1: front faces
// GL_POINT (size 5), back faces GL_FILL; seed 2: both GL_LINE under two-sided lighting
// (the front colour tracked, the back one the default material's ambient); seed 3: both
// GL_LINE with back faces culled. (The random-state base group's seeds 2124 and 6679,
// pieces of triangles cut by a user clip plane, and the fragment group's 7885.)
MGL_SCENE(finding_sliver_facing, "slivers whose snapped area and floating-point area face opposite ways") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  const float w = static_cast<float>(p.width);
  if (p.seed == 1) {
    glPolygonMode(GL_FRONT, GL_POINT);
    glPointSize(5.0f);
  } else {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  }
  if (p.seed == 2) {
    const GLfloat ambient[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
  }
  if (p.seed == 3) glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  for (int mirror = 0; mirror < 2; ++mirror) {
    // In pixels of a 128-pixel window: the line from (10, 10) to (100, 50.3) passes
    // x = 55 at y = 30.15, snapped at 30.1504 (7718.5 / 256); the corner's y of 30.1502
    // is above the one and snaps below the other (to 7718 / 256).
    const auto x = [&](float px) { return mirror ? w - px : px; };
    glColor3f(1.0f, mirror ? 0.3f : 0.9f, 0.2f);
    glVertex2f(x(10.0f), 10.0f), glVertex2f(x(100.0f), 50.3f), glVertex2f(x(55.0f), 30.1502f);
    glColor3f(0.3f, 0.8f, mirror ? 0.4f : 1.0f);
    glVertex2f(x(10.0f), 70.0f), glVertex2f(x(100.0f), 110.3f), glVertex2f(x(55.0f), 90.1502f);
  }
  glEnd();
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  const GLfloat default_ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, default_ambient);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(1.0f);
}

// The Red Book's anti.c: a white wireframe icosahedron as one GL_LINE_LOOP per face,
// antialiased lines of width 1.5 blended with SRC_ALPHA / ONE_MINUS_SRC_ALPHA, depth
// test GL_LESS: every edge is drawn twice, in opposite directions, and where the second
// pass's depth equals the first's it fails the test. Mesa's aaline stage takes the
// line's direction through its angle (cosf and sinf of atan2f: draw_pipe_aaline.c);
// miniGL took dx / length, whose last bits moved the quad's corners and so its depth
// plane by one in 2^24, and 109 pixels of the program's image (0.27-0.40 % here, by up
// to 64) then blended twice or once where Mesa's did not.
MGL_SCENE(finding_anti_lines_twice, "antialiased depth-tested line loops over an icosahedron's faces (anti.c)") {
  clear_to(0.0f, 0.0f, 0.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(20.0f + 10.0f * static_cast<float>(p.seed), 1.0f, 0.6f, 0.2f);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
  glLineWidth(1.5f);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
  const float v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  glColor3f(1.0f, 1.0f, 1.0f);
  for (const auto& face : f) {
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 3; ++k) glVertex3f(0.5f * v[face[k]][0], 0.5f * v[face[k]][1], 0.5f * v[face[k]][2]);
    glEnd();
  }
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ZERO);
  glLineWidth(1.0f);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_DEPTH_TEST);
}

// GL_CLAMP with different minification and magnification filters, the LOD crossing 0 on a
// slanted line across a quad whose t / q is -0.25 everywhere (below the image). § 3.8.8:
// NEAREST reads the edge row there, LINEAR half the edge row and half the border colour.
// llvmpipe's float sampler filters 8 pixels (the quads at x and x ^ 2 of a 4x4 block's two
// rows) linearly once one of its two quads needs LINEAR, its NEAREST pixels taking the
// texel of larger linear weight: the border (expected-differences.txt,
// nearest-beside-linear-quad; 99.27 % exact (120 pixels) before miniGL did the same, 100 % after).
// Seed 1: min LINEAR, mag NEAREST; seed 2: min NEAREST, mag LINEAR (texture seed 1 of
// the random-state scenes); seed 3: GL_CLAMP_TO_EDGE, where the two agree anyway.
MGL_SCENE(finding_clamp_nearest_beside_linear, "GL_CLAMP below t = 0, min and mag filters differ, the LOD crossing 0") {
  clear_to(0.0f, 0.0f, 0.0f);
  std::vector<GLubyte> texels(16 * 16 * 4);
  for (int i = 0; i < 16 * 16; ++i) {
    const bool odd = ((i & 15) + (i >> 4)) & 1;
    const GLubyte c[4] = {GLubyte(odd ? 40 : 90), GLubyte(odd ? 200 : 120), GLubyte(16 * (i & 15)), 255};
    for (int k = 0; k < 4; ++k) texels[static_cast<std::size_t>(4 * i + k)] = c[k];
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, p.seed == 2 ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, p.seed == 2 ? GL_LINEAR : GL_NEAREST);
  const GLint wrap = p.seed == 3 ? GL_CLAMP_TO_EDGE : GL_CLAMP;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  const GLfloat border[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  // s / q from 0 to 8 across, q from 1 to 3 (2 and 1.5 at the top): the LOD falls from
  // about 2 at the left to below 0 a third of the way across.
  const GLfloat v[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const GLfloat q[4] = {1.0f, 3.0f, 2.0f, 1.5f}, s[4] = {0.0f, 8.0f, 8.0f, 0.0f};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    glTexCoord4f(s[i] * q[i], -0.25f * q[i], 0.0f, q[i]);
    glVertex2fv(v[i]);
  }
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glDeleteTextures(1, &tex);
}

// #19's "lit, two-sided, flat-shaded GL_POLYGON of 4 vertices, one directional light,
// depth test GL_GREATER with the depth mask off": a sphere of 4-vertex GL_POLYGONs with
// a normal per vertex, both faces in view (the depth mask off and GL_GREATER over a depth
// cleared to 0 let every polygon through, in the order drawn), and random non-planar
// 4-vertex polygons across the near plane, every third a bow tie whose two fan triangles
// face opposite ways. Table 2.2 gives a flat polygon its first vertex's lit colour, front
// or back. Seeds 1-3 turn the sphere; seed 3 clears the depth to 0.5; seed 4 draws
// everything twice, GL_LESS with depth writes, then GL_GREATER over that depth; seed 5
// gives the directional light a spot cutoff of 30; seed 6 has a local viewer and the
// default materials. Every seed agreed at 2fd6db1 too (the code when #19 was filed):
// the finding's state alone does not reproduce it. Taking each fan triangle's last
// vertex as the provoking one instead makes seeds 1-4 and 6 81.6-88.8 % exact.
MGL_SCENE(finding_lit_two_sided_flat_polygon_greater, "lit two-sided flat 4-vertex GL_POLYGONs, GL_GREATER, depth mask off") {
  clear_to(0.05f, 0.05f, 0.1f);
  glClearDepth(p.seed == 3 ? 0.5 : 0.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glClearDepth(1.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 6.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat position[] = {0.4f, 0.7f, 1.0f, 0.0f}, white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat front[] = {0.9f, 0.6f, 0.2f, 1.0f}, back[] = {0.2f, 0.5f, 0.9f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  if (p.seed != 6) {
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
  }
  if (p.seed == 5) glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  if (p.seed == 6) glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_FALSE);
  glTranslatef(0.0f, 0.0f, -2.5f);
  glRotatef(25.0f * static_cast<float>(p.seed), 0.3f, 1.0f, 0.2f);
  if (p.seed == 4) {  // the polygons' own depth first: GL_GREATER over it passes only where z is larger
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  constexpr int kSlices = 14, kStacks = 9;
  constexpr float kPi = 3.14159265f;
  const auto sphere_vertex = [](int slice, int stack) {
    const float theta = 2.0f * kPi * static_cast<float>(slice) / kSlices;
    const float phi = kPi * (static_cast<float>(stack) / kStacks - 0.5f);
    const float n[3] = {std::cos(phi) * std::cos(theta), std::sin(phi), std::cos(phi) * std::sin(theta)};
    glNormal3fv(n);
    glVertex3f(0.8f * n[0], 0.8f * n[1], 0.8f * n[2]);
  };
  const auto draw = [&] {
    for (int stack = 0; stack < kStacks; ++stack)
      for (int slice = 0; slice < kSlices; ++slice) {
        if ((slice + stack) % 5 == 0) continue;  // holes, to see the inside's back faces
        glBegin(GL_POLYGON);
        sphere_vertex(slice, stack);
        sphere_vertex(slice + 1, stack);
        sphere_vertex(slice + 1, stack + 1);
        sphere_vertex(slice, stack + 1);
        glEnd();
      }
    Rng rng(p.seed);
    for (int i = 0; i < 20; ++i) {
      const float c[3] = {rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f), rng.range(-1.2f, 1.6f)};
      const float turn = i % 2 ? -0.5f * kPi : 0.5f * kPi;  // every other one clockwise: a back face
      const int order[2][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}};  // every third one a bow tie
      glBegin(GL_POLYGON);
      for (int j = 0; j < 4; ++j) {
        const int k = order[i % 3 == 2][j];
        const float a = turn * static_cast<float>(k) + rng.range(-0.3f, 0.3f), r = rng.range(0.15f, 0.35f);
        glNormal3f(rng.range(-1.0f, 1.0f), rng.range(-1.0f, 1.0f), rng.range(0.2f, 1.0f));
        glVertex3f(c[0] + r * std::cos(a), c[1] + r * std::sin(a), c[2] + rng.range(-0.3f, 0.3f));
      }
      glEnd();
    }
  };
  draw();
  if (p.seed == 4) {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    draw();
  }
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glDisable(GL_LIGHTING);
}

// #19's "polygon mode GL_POINT for front faces, GL_FILL for back faces, point size 5,
// polygon stipple, flat shading, no depth test, ~600 small triangles": § 3.5.4 draws
// the front faces' vertices as points (§ 3.3), which the polygon stipple does not mask.
// Mesa's pstipple stage, bound at the first filled triangle of a flush, stipples the
// points drawn after it (expected-differences.txt, stipple-on-unfilled-faces). Seed 2:
// the same with front faces GL_LINE; seed 3: no stipple, where the two agree.
MGL_SCENE(finding_stipple_unfilled_faces, "polygon stipple, front faces GL_POINT (size 5) or GL_LINE, back faces GL_FILL") {
  clear_to(0.0f, 0.0f, 0.0f);
  pixel_projection(p.width, p.height);
  GLubyte pattern[128];
  for (int i = 0; i < 128; ++i) pattern[i] = static_cast<GLubyte>((i / 4) % 2 ? 0xCC : 0x33);
  glPolygonStipple(pattern);
  if (p.seed != 3) glEnable(GL_POLYGON_STIPPLE);
  glPolygonMode(GL_FRONT, p.seed == 2 ? GL_LINE : GL_POINT);
  glPolygonMode(GL_BACK, GL_FILL);
  glPointSize(5.0f);
  glShadeModel(GL_FLAT);
  Rng rng(7);
  const float w = static_cast<float>(p.width), h = static_cast<float>(p.height);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 200; ++i) {
    const float x = rng.range(0.0f, w), y = rng.range(0.0f, h), s = rng.range(3.0f, 12.0f);
    const float turn = rng.below(2) ? 1.0f : -1.0f;
    glColor3f(rng.uniform(), rng.uniform(), rng.uniform());
    glVertex2f(x, y);
    glVertex2f(x + s, y + turn * rng.range(0.0f, s));
    glVertex2f(x + rng.range(-s, 0.0f), y + turn * s);
  }
  glEnd();
  glDisable(GL_POLYGON_STIPPLE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(1.0f);
  glShadeModel(GL_SMOOTH);
}
