// Multisampling state (GL 1.3, GL 1.5 § 3.2.1, § 4.1.3, table 6.16): glSampleCoverage
// and, through glEnable, GL_MULTISAMPLE (on by default), GL_SAMPLE_ALPHA_TO_COVERAGE,
// GL_SAMPLE_ALPHA_TO_ONE and GL_SAMPLE_COVERAGE. OSMesa's and miniGL's buffers have one
// sample (GL_SAMPLE_BUFFERS 0, GL_SAMPLES 0), so by § 3.2.1 none of it changes what is
// drawn: the state is kept and queried as Mesa keeps it (the value clamped to [0, 1]),
// in GL_MULTISAMPLE_BIT. Mesa keeps the invert flag's GLboolean as given and reports 2
// for glSampleCoverage(v, 2) by glGetBooleanv and glGetIntegerv; § 6.1.2 says GL_TRUE.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"

#include <algorithm>

using namespace mgl;

MGLAPI void APIENTRY mglSampleCoverage(GLfloat value, GLboolean invert) {
  MGL_COMPILE(mglSampleCoverage, value, invert);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  // Mesa's SATURATE: NaN stays NaN.
  ctx->multisample.coverage_value = value < 0.0f ? 0.0f : value > 1.0f ? 1.0f : value;
  ctx->multisample.coverage_invert = invert != GL_FALSE;
}
