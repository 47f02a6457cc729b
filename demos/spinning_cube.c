/*
 * spinning_cube: the textbook first GL program, headless. A cube with a colour at each
 * corner, seen in perspective and turned a little each frame, rendered off-screen
 * through the OSMesa API and saved as PNG with libpng.
 *
 * Plain GL 1.x and OSMesa: this file compiles unchanged against Mesa's headers
 * (cc spinning_cube.c -lOSMesa -lpng); the build compiles it against miniGL's.
 *
 * Usage: spinning_cube [OUT.png [FRAMES]]   (default spinning_cube.png, 1 frame)
 * With FRAMES > 1 each frame is written, as OUT-000.png, OUT-001.png, ...
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <png.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 320
#define HEIGHT 240

static const GLfloat corners[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},
};
/* Counter-clockwise seen from outside, so back faces can be culled. */
static const int faces[6][4] = {
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3},
};

static void draw_cube(void) {
  glBegin(GL_TRIANGLES);
  for (int f = 0; f < 6; ++f) {
    /* Each quad as two triangles: GL_QUADS may not be in every implementation yet. */
    static const int split[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < 6; ++i) {
      const GLfloat *v = corners[faces[f][split[i]]];
      glColor3f(0.5f + 0.5f * v[0], 0.5f + 0.5f * v[1], 0.5f + 0.5f * v[2]);
      glVertex3fv(v);
    }
  }
  glEnd();
}

static void render_frame(float angle) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8 * WIDTH / HEIGHT, 0.8 * WIDTH / HEIGHT, -0.8, 0.8, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(angle, 0.0f, 1.0f, 0.0f);
  glRotatef(0.5f * angle, 0.0f, 0.0f, 1.0f);
  draw_cube();
  glFinish();
}

/* Writes the current colour buffer; GL rows run bottom-up, PNG rows top-down. */
static int write_png(const char *path) {
  static unsigned char pixels[WIDTH * HEIGHT * 4];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

  FILE *file = fopen(path, "wb");
  if (!file) return 0;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fclose(file);
    return 0;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, WIDTH, HEIGHT, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = HEIGHT - 1; y >= 0; --y) png_write_row(png, pixels + (size_t)y * WIDTH * 4);
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  return fclose(file) == 0;
}

int main(int argc, char **argv) {
  const char *out = argc > 1 ? argv[1] : "spinning_cube.png";
  const int frames = argc > 2 ? atoi(argv[2]) : 1;
  if (frames < 1 || strlen(out) > 4000) {
    fprintf(stderr, "usage: %s [OUT.png [FRAMES]]\n", argv[0]);
    return 2;
  }

  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  static unsigned char buffer[WIDTH * HEIGHT * 4];
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
    fprintf(stderr, "cannot create an OSMesa context\n");
    return 1;
  }
  glViewport(0, 0, WIDTH, HEIGHT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);

  for (int frame = 0; frame < frames; ++frame) {
    render_frame(30.0f + 360.0f * frame / frames);
    char path[4096 + 16];
    if (frames == 1) {
      snprintf(path, sizeof path, "%s", out);
    } else {
      /* OUT.png -> OUT-007.png */
      const char *dot = strrchr(out, '.');
      const int stem = dot ? (int)(dot - out) : (int)strlen(out);
      snprintf(path, sizeof path, "%.*s-%03d%s", stem, out, frame, dot ? dot : ".png");
    }
    if (!write_png(path)) {
      fprintf(stderr, "cannot write %s\n", path);
      return 1;
    }
    printf("wrote %s\n", path);
  }
  if (glGetError() != GL_NO_ERROR) {
    fprintf(stderr, "a GL error was raised\n");
    return 1;
  }
  OSMesaDestroyContext(ctx);
  return 0;
}
