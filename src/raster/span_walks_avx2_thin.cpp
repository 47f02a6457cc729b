// The AVX2 span walks of untextured, unfogged states, thin primitives (span_walks.inl).
#define MGL_SPAN_AVX2 1
#define MGL_SPAN_PART 2
#include "raster/span_walks.inl"
