/*
 * textbook_demo: the course text's raster algorithms (include/minigl/textbook.h) drawn
 * on an enlarged pixel grid through miniGL, headless, with the true geometry laid over
 * them and, where GL has its own answer, GL's pixels beside the textbook's.
 *
 *   lines     Bresenham beside GL_LINES for the textbook's line and three more
 *   circle    Bresenham's circle, r = 10: the octant the algorithm walks and its images
 *   clipping  Cohen-Sutherland and midpoint subdivision on the textbook's examples, and
 *             GL's own clipping beside "clip, round, then draw"
 *   fill      scan-line fill: a concave arrow, a pentagram under both winding rules,
 *             and what GL_POLYGON makes of the concave arrow
 *
 * Usage: textbook_demo OUT.png MODE. Prints what it computed and "wrote OUT.png".
 * The images in docs/images/ were made with it (docs/textbook.md).
 *
 * Every picture is GL drawing the textbook's results: a textbook pixel (x, y) is a cell
 * glRectf(x, y, x + 1, y + 1) under glOrtho over the grid, so its centre is at
 * (x + 0.5, y + 0.5), as in GL's own window coordinates. GL's pixels for comparison are
 * rendered at their real size first, read back, and enlarged the same way.
 */
#include <GL/gl.h>
#include <minigl/minigl.h>
#include <minigl/textbook.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_GRID 64 /* the largest panel, in textbook pixels */

typedef struct Panel {
  int x, y, cell;      /* lower-left corner in the image, screen pixels per textbook pixel */
  int ox, oy, w, h;    /* the textbook pixels shown: (ox, oy) .. (ox + w - 1, oy + h - 1) */
} Panel;

/* One textbook pixel per byte, nonzero when set; index [y - oy][x - ox]. */
typedef struct Mask {
  int ox, oy, w, h;
  unsigned char bits[MAX_GRID][MAX_GRID];
} Mask;

static const float kBackground[3] = {0.12f, 0.12f, 0.14f};
static const float kGrid[3] = {0.24f, 0.24f, 0.28f};
static const float kBoth[3] = {0.92f, 0.92f, 0.92f};
static const float kTextbookOnly[3] = {1.00f, 0.55f, 0.10f}; /* the textbook's pixel, GL's not: orange */
static const float kGLOnly[3] = {0.15f, 0.65f, 1.00f};       /* GL's pixel, the textbook's not: blue */
static const float kTruth[3] = {0.95f, 0.20f, 0.20f};
static const float kAccent[3] = {1.00f, 0.90f, 0.20f};
static const float kGreen[3] = {0.30f, 0.85f, 0.35f};

static void color(const float c[3]) { glColor3f(c[0], c[1], c[2]); }

static void mask_init(Mask *m, int ox, int oy, int w, int h) {
  memset(m, 0, sizeof *m);
  m->ox = ox;
  m->oy = oy;
  m->w = w;
  m->h = h;
}

static int mask_get(const Mask *m, int x, int y) {
  x -= m->ox;
  y -= m->oy;
  return x >= 0 && y >= 0 && x < m->w && y < m->h && m->bits[y][x];
}

static void mask_set(Mask *m, int x, int y) {
  x -= m->ox;
  y -= m->oy;
  if (x >= 0 && y >= 0 && x < m->w && y < m->h) m->bits[y][x] = 1;
}

static int mask_count(const Mask *m) {
  int n = 0;
  for (int y = 0; y < m->h; ++y)
    for (int x = 0; x < m->w; ++x) n += m->bits[y][x] != 0;
  return n;
}

/* Pixels set in a but not in b. */
static int mask_minus(const Mask *a, const Mask *b) {
  int n = 0;
  for (int y = 0; y < a->h; ++y)
    for (int x = 0; x < a->w; ++x) n += a->bits[y][x] && !mask_get(b, a->ox + x, a->oy + y);
  return n;
}

static void mask_from_spans(Mask *m, const MGLtbSpan *spans, int n) {
  for (int i = 0; i < n; ++i)
    for (int x = spans[i].x_start; x < spans[i].x_end; ++x) mask_set(m, x, spans[i].y);
}

/* Lets GL draw something at real size in pixels (ox, oy) .. (ox + w, oy + h) of
 * window space, and reads which pixels it covered. The caller draws between
 * gl_capture_begin and gl_capture_end with coordinates in window pixels. */
static void gl_capture_begin(const Mask *m) {
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, m->w, m->h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  /* Window pixel (ox, oy) lands on buffer pixel (0, 0). */
  glOrtho(m->ox, m->ox + m->w, m->oy, m->oy + m->h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glLineWidth(1.0f);
  glPointSize(1.0f);
}

static void gl_capture_end(Mask *m) {
  static unsigned char rgba[MAX_GRID * MAX_GRID * 4];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m->w, m->h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  for (int y = 0; y < m->h; ++y)
    for (int x = 0; x < m->w; ++x) m->bits[y][x] = rgba[(y * m->w + x) * 4] != 0;
}

/* Sets up drawing in the textbook coordinates of a panel. */
static void panel_begin(const Panel *p) {
  glViewport(p->x, p->y, p->w * p->cell, p->h * p->cell);
  glScissor(p->x, p->y, p->w * p->cell, p->h * p->cell);
  glEnable(GL_SCISSOR_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(p->ox, p->ox + p->w, p->oy, p->oy + p->h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  color(kBackground);
  glRectf((float)p->ox, (float)p->oy, (float)(p->ox + p->w), (float)(p->oy + p->h));
}

static void panel_grid(const Panel *p) {
  color(kGrid);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  for (int x = p->ox; x <= p->ox + p->w; ++x) {
    glVertex2f((float)x, (float)p->oy);
    glVertex2f((float)x, (float)(p->oy + p->h));
  }
  for (int y = p->oy; y <= p->oy + p->h; ++y) {
    glVertex2f((float)p->ox, (float)y);
    glVertex2f((float)(p->ox + p->w), (float)y);
  }
  glEnd();
}

/* A textbook pixel, inset a little so the grid shows between cells. */
static void cell(const Panel *p, int x, int y, const float c[3]) {
  const float inset = 1.5f / (float)p->cell;
  color(c);
  glRectf(x + inset, y + inset, x + 1 - inset, y + 1 - inset);
}

/* The pixels of `here`: white where `there` has them too, else filled with `only_here`;
 * pixels only `there` has are outlined in `only_there`. `there` may be NULL. */
static void cells_compared(const Panel *p, const Mask *here, const Mask *there, const float only_here[3],
                           const float only_there[3]) {
  for (int y = 0; y < here->h; ++y)
    for (int x = 0; x < here->w; ++x) {
      const int px = here->ox + x, py = here->oy + y;
      if (here->bits[y][x]) {
        cell(p, px, py, there && !mask_get(there, px, py) ? only_here : kBoth);
      } else if (there && mask_get(there, px, py)) {
        color(only_there);
        glLineWidth(2.0f);
        glBegin(GL_LINE_LOOP);
        glVertex2f(px + 0.2f, py + 0.2f);
        glVertex2f(px + 0.8f, py + 0.2f);
        glVertex2f(px + 0.8f, py + 0.8f);
        glVertex2f(px + 0.2f, py + 0.8f);
        glEnd();
      }
    }
}

/* The true segment between two textbook pixels' centres. */
static void truth_line(float x0, float y0, float x1, float y1) {
  color(kTruth);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  glVertex2f(x0 + 0.5f, y0 + 0.5f);
  glVertex2f(x1 + 0.5f, y1 + 0.5f);
  glEnd();
}

static void marker(float x, float y, const float c[3], float size) {
  color(c);
  glPointSize(size);
  glBegin(GL_POINTS);
  glVertex2f(x, y);
  glEnd();
}

/* The whole image to its background, after the captures have used the buffer. */
static void clear_image(int width, int height) {
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, width, height);
  glClearColor(0.05f, 0.05f, 0.06f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

static MGLcontext *open_context(int width, int height) {
  MGLconfig config;
  mglDefaultConfig(&config);
  MGLcontext *ctx = mglCreateContext(&config);
  if (!ctx || !mglMakeCurrent(ctx, NULL, width, height)) {
    fprintf(stderr, "cannot create a miniGL context\n");
    exit(1);
  }
  glViewport(0, 0, width, height);
  glClearColor(0.05f, 0.05f, 0.06f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  return ctx;
}

/* ---- lines ---------------------------------------------------------------------- */

typedef struct LineCase {
  int x0, y0, x1, y1;
  int ox, oy, w, h;  /* the panel's view */
} LineCase;

static int demo_lines(const char *out) {
  static const LineCase cases[] = {
      {2, 3, 6, 6, 0, 1, 9, 8},        /* the textbook's worked example */
      {20, 10, 30, 18, 18, 8, 15, 13}, /* its Bresenham exercise */
      {1, 1, 7, 6, 0, 0, 9, 8},        /* a tie GL breaks downwards */
      {2, 1, 8, 13, 0, 0, 11, 15},     /* steep: GL takes the left pixel at every tie */
  };
  enum { CELL = 22, GAP = 14 };
  const int n = (int)(sizeof cases / sizeof cases[0]);
  int width = GAP, height = GAP;
  for (int i = 0; i < n; ++i) height += cases[i].h * CELL + GAP;
  int widest = 0;
  for (int i = 0; i < n; ++i) widest = cases[i].w > widest ? cases[i].w : widest;
  width += 2 * (widest * CELL + GAP);

  MGLcontext *ctx = open_context(width, height);
  static Mask bres[8], gl[8];
  for (int i = 0; i < n; ++i) {
    const LineCase *c = &cases[i];
    mask_init(&bres[i], c->ox, c->oy, c->w, c->h);
    mask_init(&gl[i], c->ox, c->oy, c->w, c->h);
    MGLtbPixel pixels[64];
    const int count = mgltbLineBresenham(c->x0, c->y0, c->x1, c->y1, pixels, 64);
    for (int k = 0; k < count && k < 64; ++k) mask_set(&bres[i], pixels[k].x, pixels[k].y);
    gl_capture_begin(&gl[i]);
    glBegin(GL_LINES);
    glVertex2f(c->x0 + 0.5f, c->y0 + 0.5f);
    glVertex2f(c->x1 + 0.5f, c->y1 + 0.5f);
    glEnd();
    gl_capture_end(&gl[i]);
    printf("line (%d,%d)-(%d,%d): Bresenham %d pixels, GL_LINES %d; only Bresenham %d, only GL %d\n", c->x0,
           c->y0, c->x1, c->y1, mask_count(&bres[i]), mask_count(&gl[i]), mask_minus(&bres[i], &gl[i]),
           mask_minus(&gl[i], &bres[i]));
  }

  clear_image(width, height);
  int y = height - GAP;
  for (int i = 0; i < n; ++i) {
    const LineCase *c = &cases[i];
    y -= c->h * CELL;
    for (int side = 0; side < 2; ++side) {
      const Panel p = {GAP + side * (widest * CELL + GAP), y, CELL, c->ox, c->oy, c->w, c->h};
      panel_begin(&p);
      panel_grid(&p);
      if (side) cells_compared(&p, &gl[i], &bres[i], kGLOnly, kTextbookOnly);
      else cells_compared(&p, &bres[i], &gl[i], kTextbookOnly, kGLOnly);
      truth_line((float)c->x0, (float)c->y0, (float)c->x1, (float)c->y1);
    }
    y -= GAP;
  }
  glDisable(GL_SCISSOR_TEST);
  const int ok = mglWritePNG(ctx, out);
  mglDestroyContext(ctx);
  return ok;
}

/* ---- circle --------------------------------------------------------------------- */

static int demo_circle(const char *out) {
  enum { R = 10, CELL = 18, GAP = 14, W = 2 * R + 5 };
  const int xc = R + 2, yc = R + 2;
  const int size = W * CELL + 2 * GAP;
  MGLcontext *ctx = open_context(size, size);

  MGLtbCircleStep rows[32];
  const int nrows = mgltbCircleBresenhamTable(R, rows, 32);
  printf("Bresenham circle r = %d: k p_k (x_k, y_k)\n", R);
  for (int k = 0; k < nrows; ++k) printf("  %d %4d (%d, %d)\n", rows[k].k, rows[k].p, rows[k].x, rows[k].y);
  MGLtbPixel pixels[128];
  const int npix = mgltbCircleBresenham(xc, yc, R, pixels, 128);
  printf("%d pixels after eight-way symmetry\n", npix);

  const Panel p = {GAP, GAP, CELL, 0, 0, W, W};
  panel_begin(&p);
  panel_grid(&p);
  /* The octant boundaries through the centre pixel's centre. */
  color(kGrid);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  glVertex2f(0, yc + 0.5f);
  glVertex2f(W, yc + 0.5f);
  glVertex2f(xc + 0.5f, 0);
  glVertex2f(xc + 0.5f, W);
  glVertex2f(xc + 0.5f - R - 2, yc + 0.5f - R - 2);
  glVertex2f(xc + 0.5f + R + 2, yc + 0.5f + R + 2);
  glVertex2f(xc + 0.5f - R - 2, yc + 0.5f + R + 2);
  glVertex2f(xc + 0.5f + R + 2, yc + 0.5f - R - 2);
  glEnd();
  for (int i = 0; i < npix && i < 128; ++i) cell(&p, pixels[i].x, pixels[i].y, kBoth);
  /* The points the algorithm computes, x from 0 to y (the octant above 45 degrees). */
  for (int k = 0; k < nrows; ++k) cell(&p, xc + rows[k].x, yc + rows[k].y, kAccent);
  color(kTruth);
  glLineWidth(2.0f);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 180; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / 180.0;
    glVertex2d(xc + 0.5 + R * cos(a), yc + 0.5 + R * sin(a));
  }
  glEnd();
  glDisable(GL_SCISSOR_TEST);
  const int ok = mglWritePNG(ctx, out);
  mglDestroyContext(ctx);
  return ok;
}

/* ---- clipping ------------------------------------------------------------------- */

/* A world-coordinate panel: no pixel cells, just geometry. */
static void world_panel(int x, int y, int w, int h, double xmin, double ymin, double xmax, double ymax) {
  glViewport(x, y, w, h);
  glScissor(x, y, w, h);
  glEnable(GL_SCISSOR_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(xmin, xmax, ymin, ymax, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  color(kBackground);
  glRectd(xmin, ymin, xmax, ymax);
}

/* The window and, dimmed, its boundary lines across the whole plane: the nine regions
 * of the region codes. */
static void window_regions(const MGLtbRect *w, double xmin, double ymin, double xmax, double ymax) {
  color(kGrid);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  glVertex2d(w->xmin, ymin), glVertex2d(w->xmin, ymax);
  glVertex2d(w->xmax, ymin), glVertex2d(w->xmax, ymax);
  glVertex2d(xmin, w->ymin), glVertex2d(xmax, w->ymin);
  glVertex2d(xmin, w->ymax), glVertex2d(xmax, w->ymax);
  glEnd();
  glColor3f(0.8f, 0.8f, 0.85f);
  glLineWidth(2.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2d(w->xmin, w->ymin);
  glVertex2d(w->xmax, w->ymin);
  glVertex2d(w->xmax, w->ymax);
  glVertex2d(w->xmin, w->ymax);
  glEnd();
}

static int demo_clipping(const char *out) {
  enum { PANEL = 300, GAP = 14, CELL = 23 };
  /* Third panel: pixel names 0..25 x 0..22. */
  const int gw = 26, gh = 23;
  const int width = 2 * PANEL + 3 * GAP > gw * CELL + 2 * GAP ? 2 * PANEL + 3 * GAP : gw * CELL + 2 * GAP;
  const int height = 3 * GAP + PANEL + gh * CELL;
  MGLcontext *ctx = open_context(width, height);

  /* Cohen-Sutherland, the textbook's third example. */
  const MGLtbRect cs_window = {5, 5, 20, 15};
  const MGLtbSegment pq = {3, 7, 15, 20};
  MGLtbSegment visible;
  mgltbClipLineCohenSutherland(&cs_window, &pq, &visible);
  MGLtbCohenSutherlandStep trace[16];
  const int nsteps = mgltbClipLineCohenSutherlandTrace(&cs_window, &pq, trace, 16);
  printf("Cohen-Sutherland P(3,7)-Q(15,20) against (5,5)-(20,15):\n");
  for (int i = 0; i < nsteps && i < 16; ++i) {
    const MGLtbCohenSutherlandStep *s = &trace[i];
    printf("  codes %u%u%u%u %u%u%u%u: ", (s->code0 >> 3) & 1, (s->code0 >> 2) & 1, (s->code0 >> 1) & 1,
           s->code0 & 1, (s->code1 >> 3) & 1, (s->code1 >> 2) & 1, (s->code1 >> 1) & 1, s->code1 & 1);
    if (s->action == MGLTB_CS_CLIP) printf("end point %d to boundary %u: (%.4f, %.4f)\n", s->endpoint, s->boundary, s->x, s->y);
    else printf("%s\n", s->action == MGLTB_CS_ACCEPT ? "accept" : "reject");
  }
  printf("  visible (%.2f, %.2f)-(%.2f, %.2f), rounded (%ld, %ld)-(%ld, %ld)\n", visible.x0, visible.y0, visible.x1,
         visible.y1, lround(visible.x0), lround(visible.y0), lround(visible.x1), lround(visible.y1));

  /* GL's clipping beside the textbook's: the line (3,7)-(15,20) in pixel names, drawn
   * by GL with the viewport set to the window's pixels (5..20 x 5..15), against
   * Bresenham of the rounded clipped end points (5,9)-(10,15). Captured first: the
   * capture clears the buffer. */
  Mask gl_mask, tb_mask;
  mask_init(&gl_mask, 0, 0, gw, gh);
  mask_init(&tb_mask, 0, 0, gw, gh);
  gl_capture_begin(&gl_mask);
  glViewport(5, 5, 16, 11);
  /* A scissor equal to the viewport changes nothing a conforming GL draws (Mesa draws
   * the same without it): GL's clipping keeps every fragment inside the viewport. */
  glScissor(5, 5, 16, 11);
  glEnable(GL_SCISSOR_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(5, 21, 5, 16, -1, 1); /* window coordinates in, viewport = pixels 5..20 x 5..15 */
  glBegin(GL_LINES);
  glVertex2f(3.5f, 7.5f);
  glVertex2f(15.5f, 20.5f);
  glEnd();
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, gw, gh);
  gl_capture_end(&gl_mask);
  MGLtbPixel pixels[64];
  const int count = mgltbLineBresenham((int)lround(visible.x0), (int)lround(visible.y0), (int)lround(visible.x1),
                                       (int)lround(visible.y1), pixels, 64);
  for (int k = 0; k < count && k < 64; ++k) mask_set(&tb_mask, pixels[k].x, pixels[k].y);
  printf("GL clipping the whole line: %d pixels; Bresenham of the rounded clipped end points: %d; only GL %d, only "
         "textbook %d\n",
         mask_count(&gl_mask), mask_count(&tb_mask), mask_minus(&gl_mask, &tb_mask), mask_minus(&tb_mask, &gl_mask));

  clear_image(width, height);
  world_panel(GAP, height - GAP - PANEL, PANEL, PANEL, 0, 0, 25, 25);
  window_regions(&cs_window, 0, 0, 25, 25);
  glColor3f(0.5f, 0.5f, 0.55f);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  glVertex2d(pq.x0, pq.y0), glVertex2d(pq.x1, pq.y1);
  glEnd();
  color(kGreen);
  glLineWidth(4.0f);
  glBegin(GL_LINES);
  glVertex2d(visible.x0, visible.y0), glVertex2d(visible.x1, visible.y1);
  glEnd();
  marker((float)pq.x0, (float)pq.y0, kTruth, 8.0f);
  marker((float)pq.x1, (float)pq.y1, kTruth, 8.0f);
  marker((float)visible.x0, (float)visible.y0, kAccent, 8.0f);
  marker((float)visible.x1, (float)visible.y1, kAccent, 8.0f);
  marker((float)lround(visible.x0), (float)lround(visible.y0), kGLOnly, 6.0f);
  marker((float)lround(visible.x1), (float)lround(visible.y1), kGLOnly, 6.0f);

  /* Midpoint subdivision, the textbook's example. */
  const MGLtbIRect mid_window = {0, 0, 40, 40};
  const MGLtbISegment mpq = {-10, 20, 50, 10};
  MGLtbISegment mid_visible;
  mgltbClipLineMidpoint(&mid_window, &mpq, &mid_visible);
  MGLtbMidpointStep mtrace[64];
  const int nmid = mgltbClipLineMidpointTrace(&mid_window, &mpq, mtrace, 64);
  static const char *actions[] = {"save P-Pm, go on with Pm-Q", "go on with Pm-Q", "go on with P-Pm", "success",
                                  "adjacent", "invisible"};
  printf("midpoint subdivision P(-10,20)-Q(50,10) against (0,0)-(40,40):\n");
  for (int i = 0; i < nmid && i < 64; ++i)
    printf("  P(%d,%d) Q(%d,%d) Pm(%d,%d) %s\n", mtrace[i].px, mtrace[i].py, mtrace[i].qx, mtrace[i].qy, mtrace[i].mx,
           mtrace[i].my, actions[mtrace[i].action]);
  printf("  visible (%d,%d)-(%d,%d)\n", mid_visible.x0, mid_visible.y0, mid_visible.x1, mid_visible.y1);

  const MGLtbRect mid_window_d = {0, 0, 40, 40};
  world_panel(2 * GAP + PANEL, height - GAP - PANEL, PANEL, PANEL, -15, -15, 55, 55);
  window_regions(&mid_window_d, -15, -15, 55, 55);
  glColor3f(0.5f, 0.5f, 0.55f);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  glVertex2d(mpq.x0, mpq.y0), glVertex2d(mpq.x1, mpq.y1);
  glEnd();
  color(kGreen);
  glLineWidth(4.0f);
  glBegin(GL_LINES);
  glVertex2d(mid_visible.x0, mid_visible.y0), glVertex2d(mid_visible.x1, mid_visible.y1);
  glEnd();
  for (int i = 0; i < nmid && i < 64; ++i)
    marker((float)mtrace[i].mx, (float)mtrace[i].my, mtrace[i].action == MGLTB_MID_SUCCESS ? kAccent : kGLOnly,
           mtrace[i].action == MGLTB_MID_SUCCESS ? 9.0f : 6.0f);
  marker((float)mpq.x0, (float)mpq.y0, kTruth, 8.0f);
  marker((float)mpq.x1, (float)mpq.y1, kTruth, 8.0f);

  const Panel p = {GAP, GAP, CELL, 0, 0, gw, gh};
  panel_begin(&p);
  color(kGrid);
  glRectf(5, 5, 21, 16); /* the window's pixels */
  panel_grid(&p);
  cells_compared(&p, &gl_mask, &tb_mask, kGLOnly, kTextbookOnly);
  truth_line(3, 7, 15, 20);
  glDisable(GL_SCISSOR_TEST);
  const int ok = mglWritePNG(ctx, out);
  mglDestroyContext(ctx);
  return ok;
}

/* ---- fill ----------------------------------------------------------------------- */

static void outline(const MGLtbVec2 *v, int n) {
  color(kTruth);
  glLineWidth(2.0f);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < n; ++i) glVertex2d(v[i].x, v[i].y);
  glEnd();
}

static int fill_mask(Mask *m, const MGLtbVec2 *v, int n, int rule) {
  static MGLtbSpan spans[512];
  const int count = mgltbFillPolygon(v, n, rule, spans, 512);
  mask_from_spans(m, spans, count < 512 ? count : 512);
  return count;
}

static int demo_fill(const char *out) {
  enum { G = 32, CELL = 11, GAP = 14 };
  /* The textbook's arrow-like polygon of 11 sides, vertices on a quarter-pixel grid. */
  static const MGLtbVec2 arrow[11] = {{2.5, 12.5}, {17.5, 12.5}, {15, 7.5},    {17, 7.5}, {28.25, 16},  {17, 24.5},
                                      {15, 24.5},  {17.5, 19.5}, {2.5, 19.5},  {5, 17.5}, {5, 14.5}};
  MGLtbVec2 star[5];
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * ((i * 2) % 5) / 5.0;
    star[i].x = floor((16 + 14 * sin(a)) * 4 + 0.5) / 4;
    star[i].y = floor((15.5 + 14 * cos(a)) * 4 + 0.5) / 4;
  }
  const int size = 2 * G * CELL + 3 * GAP;
  MGLcontext *ctx = open_context(size, size);

  Mask arrow_fill, arrow_gl, star_even_odd, star_nonzero;
  mask_init(&arrow_fill, 0, 0, G, G);
  mask_init(&arrow_gl, 0, 0, G, G);
  mask_init(&star_even_odd, 0, 0, G, G);
  mask_init(&star_nonzero, 0, 0, G, G);
  const int arrow_spans = fill_mask(&arrow_fill, arrow, 11, MGLTB_EVEN_ODD);
  const int eo_spans = fill_mask(&star_even_odd, star, 5, MGLTB_EVEN_ODD);
  const int nz_spans = fill_mask(&star_nonzero, star, 5, MGLTB_NONZERO);
  gl_capture_begin(&arrow_gl);
  glBegin(GL_POLYGON);
  for (int i = 0; i < 11; ++i) glVertex2d(arrow[i].x, arrow[i].y);
  glEnd();
  gl_capture_end(&arrow_gl);
  printf("arrow (11 sides, concave): %d spans, %d pixels\n", arrow_spans, mask_count(&arrow_fill));
  printf("pentagram: even-odd %d spans, %d pixels; nonzero %d spans, %d pixels\n", eo_spans, mask_count(&star_even_odd),
         nz_spans, mask_count(&star_nonzero));
  printf("arrow as GL_POLYGON: %d pixels; only GL %d, only the scan-line fill %d\n", mask_count(&arrow_gl),
         mask_minus(&arrow_gl, &arrow_fill), mask_minus(&arrow_fill, &arrow_gl));

  /* Top: the arrow filled, and as GL_POLYGON. Bottom: the pentagram even-odd, with the
   * pixels only nonzero adds outlined, and nonzero, with those pixels in blue. */
  clear_image(size, size);
  const struct {
    const Mask *here, *there;
    const float *only_here, *only_there;
    const MGLtbVec2 *poly;
    int n, col, row;
  } panels[4] = {
      {&arrow_fill, &arrow_gl, kTextbookOnly, kGLOnly, arrow, 11, 0, 1},
      {&arrow_gl, &arrow_fill, kGLOnly, kTextbookOnly, arrow, 11, 1, 1},
      {&star_even_odd, &star_nonzero, kTextbookOnly, kGLOnly, star, 5, 0, 0},
      {&star_nonzero, &star_even_odd, kGLOnly, kTextbookOnly, star, 5, 1, 0},
  };
  for (int i = 0; i < 4; ++i) {
    const Panel p = {GAP + panels[i].col * (G * CELL + GAP), GAP + panels[i].row * (G * CELL + GAP), CELL, 0, 0, G, G};
    panel_begin(&p);
    panel_grid(&p);
    cells_compared(&p, panels[i].here, panels[i].there, panels[i].only_here, panels[i].only_there);
    outline(panels[i].poly, panels[i].n);
  }
  glDisable(GL_SCISSOR_TEST);
  const int ok = mglWritePNG(ctx, out);
  mglDestroyContext(ctx);
  return ok;
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s OUT.png lines|circle|clipping|fill\n", argv[0]);
    return 2;
  }
  const char *out = argv[1], *mode = argv[2];
  int ok;
  if (!strcmp(mode, "lines")) ok = demo_lines(out);
  else if (!strcmp(mode, "circle")) ok = demo_circle(out);
  else if (!strcmp(mode, "clipping")) ok = demo_clipping(out);
  else if (!strcmp(mode, "fill")) ok = demo_fill(out);
  else {
    fprintf(stderr, "unknown mode %s\n", mode);
    return 2;
  }
  if (!ok) {
    fprintf(stderr, "cannot write %s\n", out);
    return 1;
  }
  printf("wrote %s\n", out);
  return 0;
}
