/*
 * Textbook extension names against miniGL's compat headers: the ARB/EXT command
 * names, the promoted enums, the name macros and GL_ARB_imaging's declarations must
 * compile (as C here, as C++ in glext_names_cxx.cpp), link to libminigl and reach
 * the core commands. Exits non-zero on the first disagreement.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdio.h>
#include <string.h>

#if !defined(GL_ARB_multitexture) || !defined(GL_EXT_texture3D) || !defined(GL_EXT_fog_coord) || \
    !defined(GL_EXT_secondary_color) || !defined(GL_ARB_imaging) || !defined(GL_EXT_compiled_vertex_array) || \
    !defined(GL_ARB_texture_env_combine) || !defined(GL_EXT_texture_cube_map) || !defined(GL_GLEXT_VERSION)
#error "a name macro is missing"
#endif

/* Enums of extensions promoted into GL 1.2-1.5 keep their core values. */
typedef char check_texture0[GL_TEXTURE0_ARB == GL_TEXTURE0 ? 1 : -1];
typedef char check_combine[GL_COMBINE_ARB == GL_COMBINE ? 1 : -1];
typedef char check_normal_map[GL_NORMAL_MAP_EXT == GL_NORMAL_MAP ? 1 : -1];
typedef char check_fog_source[GL_FOG_COORDINATE_SOURCE_EXT == GL_FOG_COORDINATE_SOURCE ? 1 : -1];
typedef char check_clamp[GL_CLAMP_TO_EDGE_SGIS == GL_CLAMP_TO_EDGE ? 1 : -1];
typedef char check_vbo[GL_ARRAY_BUFFER_ARB == GL_ARRAY_BUFFER ? 1 : -1];

static int failures = 0;
#define EXPECT(cond)                                                   \
  do {                                                                 \
    if (!(cond)) {                                                     \
      fprintf(stderr, "%s:%d: failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                      \
    }                                                                  \
  } while (0)

/* Taking the address of each name proves it is declared and linked. */
typedef void (*any_proc)(void);
static const any_proc every_name[] = {
    (any_proc)glActiveTextureARB, (any_proc)glClientActiveTextureARB, (any_proc)glMultiTexCoord2fARB,
    (any_proc)glMultiTexCoord4fvARB, (any_proc)glPointParameterfARB, (any_proc)glPointParameterfvEXT,
    (any_proc)glBlendEquationEXT, (any_proc)glBlendColorEXT, (any_proc)glTexImage3DEXT,
    (any_proc)glTexSubImage3DEXT, (any_proc)glBindTextureEXT, (any_proc)glGenTexturesEXT,
    (any_proc)glFogCoordfEXT, (any_proc)glFogCoordPointerEXT, (any_proc)glSecondaryColor3fEXT,
    (any_proc)glSecondaryColorPointerEXT, (any_proc)glLockArraysEXT, (any_proc)glUnlockArraysEXT,
    (any_proc)glDrawRangeElementsEXT, (any_proc)glMultiDrawArraysEXT, (any_proc)glLoadTransposeMatrixfARB,
    (any_proc)glBindBufferARB, (any_proc)glBufferDataARB, (any_proc)glWindowPos2iARB,
    (any_proc)glSampleCoverageARB, (any_proc)glCompressedTexImage2DARB, (any_proc)glBlendFuncSeparateEXT,
    (any_proc)glVertexPointerEXT, (any_proc)glGenQueriesARB,
    /* GL_ARB_imaging, declared as Mesa's gl.h declares it */
    (any_proc)glColorTable, (any_proc)glConvolutionFilter2D, (any_proc)glHistogram, (any_proc)glMinmax,
    (any_proc)glResetHistogram, (any_proc)glSeparableFilter2D, (any_proc)glGetColorTableParameteriv,
};

/* glext.h's function-pointer types, as loaders declare them. */
static PFNGLACTIVETEXTUREARBPROC p_active_texture = glActiveTextureARB;
static PFNGLBLENDEQUATIONEXTPROC p_blend_equation = glBlendEquationEXT;
static PFNGLCOLORTABLEPROC p_color_table = glColorTable;

static int has_extension(const char *list, const char *name) {
  size_t n = strlen(name);
  for (const char *p = list; (p = strstr(p, name)) != NULL; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

int main(void) {
  static unsigned char buffer[8 * 8 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 8, 8)) {
    fprintf(stderr, "no context\n");
    return 1;
  }
  for (size_t i = 0; i < sizeof every_name / sizeof every_name[0]; ++i) EXPECT(every_name[i] != NULL);
  EXPECT(p_active_texture != NULL && p_blend_equation != NULL && p_color_table != NULL);

  /* The aliases reach the core commands: what they set, the core queries read. */
  glBlendEquationEXT(GL_FUNC_REVERSE_SUBTRACT_EXT);
  GLint v = 0;
  glGetIntegerv(GL_BLEND_EQUATION_EXT, &v);
  EXPECT(v == GL_FUNC_REVERSE_SUBTRACT);
  glBlendColorEXT(0.25f, 0.5f, 0.75f, 1.0f);
  GLfloat c[4] = {0, 0, 0, 0};
  glGetFloatv(GL_BLEND_COLOR, c);
  EXPECT(c[0] == 0.25f && c[2] == 0.75f);
  glPointParameterfARB(GL_POINT_SIZE_MIN_ARB, 2.0f);
  GLfloat f = 0;
  glGetFloatv(GL_POINT_SIZE_MIN, &f);
  EXPECT(f == 2.0f);
  glSecondaryColor3fEXT(0.5f, 0.25f, 1.0f);
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR_EXT, c);
  EXPECT(c[0] == 0.5f && c[1] == 0.25f);
  glFogCoordfEXT(3.0f);
  glGetFloatv(GL_CURRENT_FOG_COORDINATE_EXT, &f);
  EXPECT(f == 3.0f);
  GLuint buf = 0;
  glGenBuffersARB(1, &buf);
  glBindBufferARB(GL_ARRAY_BUFFER_ARB, buf);
  EXPECT(glIsBufferARB(buf));
  glDeleteBuffersARB(1, &buf);
  const GLfloat m[16] = {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
  glMatrixMode(GL_MODELVIEW);
  glLoadTransposeMatrixfARB(m);
  GLfloat got[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, got);
  EXPECT(got[12] == 5 && got[13] == 6 && got[14] == 7);
  EXPECT(glGetError() == GL_NO_ERROR);

  const char *ext = (const char *)glGetString(GL_EXTENSIONS);
  EXPECT(ext && has_extension(ext, "GL_EXT_blend_minmax") && has_extension(ext, "GL_ARB_transpose_matrix"));
  EXPECT(OSMesaGetProcAddress("glActiveTextureARB") == (OSMESAproc)glActiveTextureARB);
  EXPECT(OSMesaGetProcAddress("glBlendEquationEXT") == (OSMESAproc)glBlendEquationEXT);

  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  if (failures == 0) printf("glext names: %zu entry points, all checks passed\n", sizeof every_name / sizeof every_name[0]);
  return failures != 0;
}
