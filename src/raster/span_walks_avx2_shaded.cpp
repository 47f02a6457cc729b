// The AVX2 span walks of textured or fogged states (span_walks.inl).
#define MGL_SPAN_AVX2 1
#define MGL_SPAN_PART 3
#include "raster/span_walks.inl"
