// The SSE2 span walks of untextured, unfogged states, filled primitives (span_walks.inl).
#define MGL_SPAN_AVX2 0
#define MGL_SPAN_PART 1
#include "raster/span_walks.inl"
