/*
 * A program that loads its GL entry points itself, as GLEW and glad do: only the
 * OSMesa calls are linked, every gl* function comes from OSMesaGetProcAddress into a
 * pointer of its own name. Such a program cannot use miniGL's macro-mangled headers
 * (it would declare pointers named mglClear); it is built against the standard names
 * of the drop-in libOSMesa.so.8 with the system headers, and the test compares its
 * image with the same source run on Mesa.
 * Usage: loader_prog OUT.rgba  -- prints GL_RENDERER; the image is 160x120 RGBA8.
 */
#include <GL/osmesa.h>

#include <stdio.h>
#include <stdlib.h>

#define W 160
#define H 120

typedef void (*PFN_CLEARCOLOR)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (*PFN_ENUM)(GLenum);
typedef void (*PFN_BITFIELD)(GLbitfield);
typedef void (*PFN_VOID)(void);
typedef void (*PFN_VIEWPORT)(GLint, GLint, GLsizei, GLsizei);
typedef void (*PFN_ORTHO)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
typedef void (*PFN_COLOR3F)(GLfloat, GLfloat, GLfloat);
typedef void (*PFN_VERTEX2F)(GLfloat, GLfloat);
typedef void (*PFN_ENUM2)(GLenum, GLenum);
typedef void (*PFN_SECONDARY)(GLfloat, GLfloat, GLfloat);
typedef const GLubyte *(*PFN_GETSTRING)(GLenum);
typedef GLenum (*PFN_GETERROR)(void);

static PFN_CLEARCOLOR pglClearColor, pglBlendColorEXT;
static PFN_BITFIELD pglClear;
static PFN_ENUM pglMatrixMode, pglBegin, pglEnable, pglBlendEquationEXT;
static PFN_VOID pglLoadIdentity, pglEnd, pglFinish;
static PFN_VIEWPORT pglViewport;
static PFN_ORTHO pglOrtho;
static PFN_COLOR3F pglColor3f;
static PFN_VERTEX2F pglVertex2f;
static PFN_ENUM2 pglBlendFunc;
static PFN_SECONDARY pglSecondaryColor3fEXT;
static PFN_GETSTRING pglGetString;
static PFN_GETERROR pglGetError;

#define LOAD(name)                                                          \
  do {                                                                      \
    *(OSMESAproc *)&p##name = OSMesaGetProcAddress(#name);                  \
    if (!p##name) { fprintf(stderr, "no entry point " #name "\n"); return 1; } \
  } while (0)

int main(int argc, char **argv) {
  if (argc != 2) return 2;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  unsigned char *buffer = malloc(W * H * 4);
  if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) return 1;
  LOAD(glClearColor); LOAD(glClear); LOAD(glMatrixMode); LOAD(glBegin); LOAD(glEnable);
  LOAD(glBlendColorEXT); LOAD(glBlendFunc); LOAD(glBlendEquationEXT); LOAD(glLoadIdentity); LOAD(glEnd);
  LOAD(glFinish); LOAD(glViewport); LOAD(glOrtho); LOAD(glColor3f); LOAD(glVertex2f);
  LOAD(glSecondaryColor3fEXT); LOAD(glGetString); LOAD(glGetError);

  pglViewport(0, 0, W, H);
  pglClearColor(0, 0, 0, 1);
  pglClear(GL_COLOR_BUFFER_BIT);
  pglMatrixMode(GL_PROJECTION);
  pglLoadIdentity();
  pglOrtho(0, W, 0, H, -1, 1);
  pglMatrixMode(GL_MODELVIEW);
  pglLoadIdentity();
  pglSecondaryColor3fEXT(0.0f, 0.0f, 0.0f);
  pglBegin(GL_TRIANGLES);
  pglColor3f(1, 0, 0); pglVertex2f(10.5f, 10.25f);
  pglColor3f(0, 1, 0); pglVertex2f(150.0f, 30.0f);
  pglColor3f(0, 0, 1); pglVertex2f(70.0f, 110.0f);
  pglEnd();
  /* Reverse-subtract blending with a constant colour, through the EXT names. */
  pglEnable(GL_BLEND);
  pglBlendColorEXT(0.5f, 0.25f, 1.0f, 1.0f);
  pglBlendFunc(GL_CONSTANT_COLOR, GL_ONE);
  pglBlendEquationEXT(GL_FUNC_REVERSE_SUBTRACT);
  pglBegin(GL_TRIANGLES);
  pglColor3f(0.3f, 0.3f, 0.3f); pglVertex2f(40, 5); pglVertex2f(120, 60); pglVertex2f(20, 90);
  pglEnd();
  pglFinish();
  if (pglGetError() != GL_NO_ERROR) return 1;
  printf("%s\n", (const char *)pglGetString(GL_RENDERER));
  FILE *out = fopen(argv[1], "wb");
  if (!out || fwrite(buffer, 4, W * H, out) != W * H || fclose(out) != 0) return 1;
  OSMesaDestroyContext(ctx);
  free(buffer);
  return 0;
}
