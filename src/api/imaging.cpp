// GL_ARB_imaging's commands (GL 1.5 § 3.6.3, the imaging subset: colour tables,
// convolution, the colour matrix's histogram and minmax) as Mesa 22.3 has them: it
// dropped the subset, leaving each entry point a no-op that records
// GL_INVALID_OPERATION ("unsupported function called", main/context.c's
// generic_nop), at any time, and compiled into no display list (the list's dispatch
// table has the same no-op, so the error is immediate). Their enums are not state there
// either: glEnable(GL_COLOR_TABLE), glGet(GL_COLOR_MATRIX) and the like are
// GL_INVALID_ENUM, as they are here, and GL_ARB_imaging is not in GL_EXTENSIONS. So a
// program that uses them links, and behaves as it would on Mesa.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"

using namespace mgl;

namespace {
void unsupported() {
  if (Context* ctx = api::context()) record_error(*ctx, GL_INVALID_OPERATION);
}
}  // namespace

MGLAPI void APIENTRY mglColorTable(GLenum, GLenum, GLsizei, GLenum, GLenum, const void *) { unsupported(); }
MGLAPI void APIENTRY mglColorTableParameterfv(GLenum, GLenum, const GLfloat *) { unsupported(); }
MGLAPI void APIENTRY mglColorTableParameteriv(GLenum, GLenum, const GLint *) { unsupported(); }
MGLAPI void APIENTRY mglCopyColorTable(GLenum, GLenum, GLint, GLint, GLsizei) { unsupported(); }
MGLAPI void APIENTRY mglGetColorTable(GLenum, GLenum, GLenum, void *) { unsupported(); }
MGLAPI void APIENTRY mglGetColorTableParameterfv(GLenum, GLenum, GLfloat *) { unsupported(); }
MGLAPI void APIENTRY mglGetColorTableParameteriv(GLenum, GLenum, GLint *) { unsupported(); }
MGLAPI void APIENTRY mglColorSubTable(GLenum, GLsizei, GLsizei, GLenum, GLenum, const void *) { unsupported(); }
MGLAPI void APIENTRY mglCopyColorSubTable(GLenum, GLsizei, GLint, GLint, GLsizei) { unsupported(); }
MGLAPI void APIENTRY mglConvolutionFilter1D(GLenum, GLenum, GLsizei, GLenum, GLenum, const void *) { unsupported(); }
MGLAPI void APIENTRY mglConvolutionFilter2D(GLenum, GLenum, GLsizei, GLsizei, GLenum, GLenum, const void *) { unsupported(); }
MGLAPI void APIENTRY mglConvolutionParameterf(GLenum, GLenum, GLfloat) { unsupported(); }
MGLAPI void APIENTRY mglConvolutionParameterfv(GLenum, GLenum, const GLfloat *) { unsupported(); }
MGLAPI void APIENTRY mglConvolutionParameteri(GLenum, GLenum, GLint) { unsupported(); }
MGLAPI void APIENTRY mglConvolutionParameteriv(GLenum, GLenum, const GLint *) { unsupported(); }
MGLAPI void APIENTRY mglCopyConvolutionFilter1D(GLenum, GLenum, GLint, GLint, GLsizei) { unsupported(); }
MGLAPI void APIENTRY mglCopyConvolutionFilter2D(GLenum, GLenum, GLint, GLint, GLsizei, GLsizei) { unsupported(); }
MGLAPI void APIENTRY mglGetConvolutionFilter(GLenum, GLenum, GLenum, void *) { unsupported(); }
MGLAPI void APIENTRY mglGetConvolutionParameterfv(GLenum, GLenum, GLfloat *) { unsupported(); }
MGLAPI void APIENTRY mglGetConvolutionParameteriv(GLenum, GLenum, GLint *) { unsupported(); }
MGLAPI void APIENTRY mglGetSeparableFilter(GLenum, GLenum, GLenum, void *, void *, void *) { unsupported(); }
MGLAPI void APIENTRY mglSeparableFilter2D(GLenum, GLenum, GLsizei, GLsizei, GLenum, GLenum, const void *, const void *) { unsupported(); }
MGLAPI void APIENTRY mglGetHistogram(GLenum, GLboolean, GLenum, GLenum, void *) { unsupported(); }
MGLAPI void APIENTRY mglGetHistogramParameterfv(GLenum, GLenum, GLfloat *) { unsupported(); }
MGLAPI void APIENTRY mglGetHistogramParameteriv(GLenum, GLenum, GLint *) { unsupported(); }
MGLAPI void APIENTRY mglGetMinmax(GLenum, GLboolean, GLenum, GLenum, void *) { unsupported(); }
MGLAPI void APIENTRY mglGetMinmaxParameterfv(GLenum, GLenum, GLfloat *) { unsupported(); }
MGLAPI void APIENTRY mglGetMinmaxParameteriv(GLenum, GLenum, GLint *) { unsupported(); }
MGLAPI void APIENTRY mglHistogram(GLenum, GLsizei, GLenum, GLboolean) { unsupported(); }
MGLAPI void APIENTRY mglMinmax(GLenum, GLenum, GLboolean) { unsupported(); }
MGLAPI void APIENTRY mglResetHistogram(GLenum) { unsupported(); }
MGLAPI void APIENTRY mglResetMinmax(GLenum) { unsupported(); }
