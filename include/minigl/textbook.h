/*
 * miniGL textbook algorithms: the raster algorithms of an introductory computer
 * graphics course (DDA and Bresenham lines, the Bresenham circle, the window-to-viewport
 * mapping, point clipping, Cohen-Sutherland and midpoint-subdivision line clipping,
 * scan-line polygon filling) as pure functions, so that what they compute can be set
 * beside what GL rasterizes. docs/textbook.md compares the two, with pictures.
 *
 * C-compatible, no global state, no GL context needed. Names: functions mgltb*, types
 * MGLtb*, constants MGLTB_* (no GL command is called "tb...", so none can collide).
 *
 * Conventions shared by every function:
 *  - Lists go into caller-provided buffers. A list function takes (buffer, capacity),
 *    writes min(count, capacity) entries and returns count, the full length of the list;
 *    with buffer NULL it writes nothing and returns count, so a caller can size the
 *    buffer first. It returns -1 for invalid arguments (a NULL input pointer, a negative
 *    capacity, an unknown mode, an inverted window, a coordinate beyond the limit).
 *  - Pixels are named by integer (x, y): the pixel whose centre is (x + 0.5, y + 0.5),
 *    GL's convention, y growing upwards. Line and circle end points are pixel names.
 *  - Region codes use the textbook's bit numbering: bit 1 left, bit 2 right,
 *    bit 3 bottom, bit 4 top.
 *  - Integer coordinates and radii must lie within +-MGLTB_COORD_LIMIT, and double
 *    coordinates within +-MGLTB_COORD_LIMIT too (so every count and decision parameter
 *    fits in an int).
 */
#ifndef MINIGL_TEXTBOOK_H
#define MINIGL_TEXTBOOK_H

#if defined(__GNUC__) || defined(__clang__)
#define MGLTB_API __attribute__((visibility("default")))
#else
#define MGLTB_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define MGLTB_COORD_LIMIT 16777216 /* 2^24 */

typedef struct MGLtbPixel {
  int x, y;
} MGLtbPixel;

typedef struct MGLtbVec2 {
  double x, y;
} MGLtbVec2;

/* ---------------------------------------------------------------------------------
 * Lines
 * -------------------------------------------------------------------------------*/

/* How the DDA turns its running (x, y) into a pixel. */
#define MGLTB_DDA_ROUND 0 /* floor(v + 0.5): the "Round(x,y)" column of the textbook's table */
#define MGLTB_DDA_CEIL 1  /* ceil(v): the textbook's pseudocode, putpixel(ceil(x), ceil(y)) */

/* One row of the DDA table: step i, the running x and y (accumulated in double, as the
 * algorithm adds x_inc and y_inc at each step), and the pixel plotted. */
typedef struct MGLtbDDAStep {
  int i;
  double x, y;
  int plot_x, plot_y;
} MGLtbDDAStep;

/* DDA from (xa, ya) to (xb, yb) exactly as the textbook writes it: length =
 * max(|dx|, |dy|) steps of (dx, dy) / length from (xa, ya), length + 1 rows. */
MGLTB_API int mgltbLineDDATable(int xa, int ya, int xb, int yb, int rounding, MGLtbDDAStep *steps,
                                int capacity);
/* The plotted pixels of the same table, one per row, in order. They are all distinct: the
 * major coordinate moves by exactly 1 per step. */
MGLTB_API int mgltbLineDDA(int xa, int ya, int xb, int yb, int rounding, MGLtbPixel *pixels, int capacity);

/* One row of the Bresenham table: step k, the decision parameter p_k and the pixel
 * (x_k, y_k) plotted at that step; p_k decides pixel k + 1 (p_k >= 0: step the minor
 * axis; p_k == 0 is an exact tie, the line passing half-way between two pixels). */
typedef struct MGLtbBresenhamStep {
  int k;
  int p;
  int x, y;
} MGLtbBresenhamStep;

/* Bresenham's line, generalized from the textbook's 0 <= m <= 1 to every octant: the
 * major axis is x when |dx| >= |dy|, else y; the walk starts at the left end point
 * (x-major) or the bottom one (y-major), as the textbook's step 1 prescribes, so the
 * result does not depend on the order of the end points. p_0 = 2*d_minor - d_major;
 * p_k >= 0 steps the minor axis and adds 2*d_minor - 2*d_major, else adds 2*d_minor.
 * |d_major| + 1 rows. */
MGLTB_API int mgltbLineBresenhamTable(int x0, int y0, int x1, int y1, MGLtbBresenhamStep *steps,
                                      int capacity);
MGLTB_API int mgltbLineBresenham(int x0, int y0, int x1, int y1, MGLtbPixel *pixels, int capacity);

/* ---------------------------------------------------------------------------------
 * Circle
 * -------------------------------------------------------------------------------*/

/* One row of the circle table: the octant point (x_k, y_k) relative to the centre,
 * from (0, r) while x <= y, and the decision parameter p_k that chooses the next one. */
typedef struct MGLtbCircleStep {
  int k;
  int p;
  int x, y;
} MGLtbCircleStep;

/* Bresenham's circle of radius r >= 0: p_0 = 3 - 2r; p_k < 0 keeps y and adds
 * 4*x_k + 6, p_k >= 0 decrements y and adds 4*(x_k - y_k) + 10 (the values before the
 * step, as the textbook's program does). */
MGLTB_API int mgltbCircleBresenhamTable(int r, MGLtbCircleStep *steps, int capacity);
/* The circle's pixels around (xc, yc): each octant point with its seven mirror images,
 * in the textbook's display() order, each distinct pixel once. */
MGLTB_API int mgltbCircleBresenham(int xc, int yc, int r, MGLtbPixel *pixels, int capacity);

/* ---------------------------------------------------------------------------------
 * Window to viewport
 * -------------------------------------------------------------------------------*/

typedef struct MGLtbRect {
  double xmin, ymin, xmax, ymax;
} MGLtbRect;

/* xv = xvmin + (xw - xwmin) * sx, yv likewise; equivalently xv = sx * xw + tx. */
typedef struct MGLtbWindowViewport {
  double sx, sy; /* (xvmax - xvmin) / (xwmax - xwmin), (yvmax - yvmin) / (ywmax - ywmin) */
  double tx, ty; /* xvmin - xwmin * sx, yvmin - ywmin * sy */
  double xwmin, ywmin, xvmin, yvmin;
} MGLtbWindowViewport;

/* Returns 1, or 0 (and leaves *out alone) when the window has zero width or height or
 * an argument is NULL or not finite. A viewport may be flipped (xvmax < xvmin). */
MGLTB_API int mgltbWindowToViewport(const MGLtbRect *window, const MGLtbRect *viewport,
                                    MGLtbWindowViewport *out);
/* Maps a window point to the viewport, in the textbook's form xvmin + (xw - xwmin) * sx
 * ((0, 0) for a NULL map). */
MGLTB_API MGLtbVec2 mgltbMapPoint(const MGLtbWindowViewport *map, MGLtbVec2 window_point);

/* ---------------------------------------------------------------------------------
 * Clipping against an upright rectangle (boundaries included)
 * -------------------------------------------------------------------------------*/

#define MGLTB_CODE_LEFT 1u   /* bit 1: x < xmin */
#define MGLTB_CODE_RIGHT 2u  /* bit 2: x > xmax */
#define MGLTB_CODE_BOTTOM 4u /* bit 3: y < ymin */
#define MGLTB_CODE_TOP 8u    /* bit 4: y > ymax */

/* The region code of (x, y); 0 for a NULL window. */
MGLTB_API unsigned mgltbRegionCode(const MGLtbRect *window, double x, double y);
/* 1 if xmin <= x <= xmax and ymin <= y <= ymax, else 0; -1 for a NULL window. */
MGLTB_API int mgltbClipPoint(const MGLtbRect *window, double x, double y);

typedef struct MGLtbSegment {
  double x0, y0, x1, y1;
} MGLtbSegment;

/* One pass of the Cohen-Sutherland loop. */
#define MGLTB_CS_ACCEPT 0 /* both codes 0000: the segment (as it now is) is visible */
#define MGLTB_CS_REJECT 1 /* code0 AND code1 != 0000: invisible */
#define MGLTB_CS_CLIP 2   /* an outside end point moved onto one window boundary */
typedef struct MGLtbCohenSutherlandStep {
  unsigned code0, code1; /* region codes of the current end points at this pass */
  int action;            /* MGLTB_CS_* */
  int endpoint;          /* CLIP: 0 or 1, the end point moved */
  unsigned boundary;     /* CLIP: the MGLTB_CODE_* bit clipped against */
  double x, y;           /* CLIP: the end point's new position */
} MGLtbCohenSutherlandStep;

/* Cohen-Sutherland: while the segment is neither trivially visible nor trivially
 * invisible, moves an outside end point (end point 0 first) to the boundary of its
 * lowest set code bit (left, right, bottom, top), intersecting with the segment's
 * current end points. Returns 1 (visible, *out is the visible part, oriented as *in),
 * 0 (invisible, *out untouched) or -1. */
MGLTB_API int mgltbClipLineCohenSutherland(const MGLtbRect *window, const MGLtbSegment *in, MGLtbSegment *out);
/* The passes of the same run, the last one ACCEPT or REJECT. */
MGLTB_API int mgltbClipLineCohenSutherlandTrace(const MGLtbRect *window, const MGLtbSegment *in,
                                                MGLtbCohenSutherlandStep *steps, int capacity);

typedef struct MGLtbIRect {
  int xmin, ymin, xmax, ymax;
} MGLtbIRect;

typedef struct MGLtbISegment {
  int x0, y0, x1, y1;
} MGLtbISegment;

/* One row of the midpoint-subdivision table: the current P, Q, their midpoint
 * Pm = ((px + qx) / 2, (py + qy) / 2) in C integer division (truncating toward zero),
 * and what the algorithm does next. */
#define MGLTB_MID_SAVE_FIRST_HALF 0  /* Pm visible: keep P-Pm for the near end, go on with Pm-Q */
#define MGLTB_MID_SECOND_HALF 1      /* go on with Pm-Q (P-Pm is totally visible or totally invisible) */
#define MGLTB_MID_FIRST_HALF 2       /* go on with P-Pm (Pm-Q is totally visible or totally invisible) */
#define MGLTB_MID_SUCCESS 3          /* Pm is visible and on the window edge being sought: an end of the result */
#define MGLTB_MID_ADJACENT 4         /* Pm equals P or Q: nothing left to divide; the visible one of P, Q is the end */
#define MGLTB_MID_INVISIBLE 5        /* the segment holds no visible point: rejected */
typedef struct MGLtbMidpointStep {
  int px, py, qx, qy, mx, my;
  int action; /* MGLTB_MID_* */
} MGLtbMidpointStep;

/* Midpoint-subdivision clipping in integers, as the textbook works it: trivial accept
 * or reject by region codes; otherwise bisect until a visible midpoint appears, save
 * the half towards P, find the far end by bisecting towards Q, then the near end by
 * bisecting the saved half. A bisection ends at a visible midpoint lying on a boundary
 * the outside end point violates, or when the segment cannot be divided further.
 * Returns 1 (visible, *out from the P side to the Q side), 0 (invisible) or -1. */
MGLTB_API int mgltbClipLineMidpoint(const MGLtbIRect *window, const MGLtbISegment *in, MGLtbISegment *out);
MGLTB_API int mgltbClipLineMidpointTrace(const MGLtbIRect *window, const MGLtbISegment *in,
                                         MGLtbMidpointStep *steps, int capacity);

/* ---------------------------------------------------------------------------------
 * Scan-line polygon fill
 * -------------------------------------------------------------------------------*/

#define MGLTB_EVEN_ODD 0 /* inside where a ray crosses the boundary an odd number of times */
#define MGLTB_NONZERO 1  /* inside where the boundary winds around the point a nonzero number of times */

/* The pixels x_start <= x < x_end of row y: exactly those whose centre (x + 0.5, y + 0.5)
 * is inside the polygon. */
typedef struct MGLtbSpan {
  int y, x_start, x_end;
} MGLtbSpan;

/* Fills the closed polygon v[0], ..., v[n-1] (any shape: convex, concave,
 * self-intersecting; n < 3 gives no spans). Each pixel row y is sampled along the line
 * through its centres, Y = y + 0.5. An edge crosses that line when
 * min(y0, y1) <= Y < max(y0, y1) (horizontal edges never do), counting +1 going up and
 * -1 going down. A centre exactly on an edge counts as inside when the edge is a left
 * edge (the inside starts there) or the polygon's bottom edge, and outside on right and
 * top edges: the bottom-left rule llvmpipe applies in GL's y-up window coordinates, so
 * that polygons sharing an edge never share or miss a pixel.
 * Spans come bottom row first, left to right, disjoint and maximal (two spans of a row
 * never touch). Exact when every coordinate is a multiple of 1/256 below 4096 in
 * magnitude (GL's snapped window coordinates); otherwise as exact as double arithmetic. */
MGLTB_API int mgltbFillPolygon(const MGLtbVec2 *v, int n, int rule, MGLtbSpan *spans, int capacity);

#ifdef __cplusplus
}
#endif

#endif /* MINIGL_TEXTBOOK_H */
