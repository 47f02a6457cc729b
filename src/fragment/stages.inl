// The per-fragment stages of GL 1.5 § 4.1 that decide with integer arithmetic, written
// once for any number of lanes: V is a GCC vector of 32-bit integers (one element for
// the general walk, fragment_ops.hpp; 4 or 8 for the span walks, span_kernel.inl), masks
// are vectors of 0 / -1 as vector comparisons give them. The two paths call the same
// code, so they cannot drift apart.
//
// The arithmetic is llvmpipe's for an RGBA8 colour buffer and an 8-bit stencil buffer
// (lp_bld_alpha.c, lp_bld_depth.c, lp_bld_blend_logicop.c):
//  - the alpha test compares the fragment's alpha, converted to 8 bits as the colour
//    write converts it, with the reference converted alike: integers, "alpha FUNC ref";
//  - the stencil test is "(ref & value mask) FUNC (stored & value mask)"; REPLACE writes
//    the reference (clamped to [0, 255], not masked); INCR and DECR saturate, the _WRAP
//    forms wrap mod 256, INVERT complements 8 bits; the result is stored through the
//    write mask; sfail applies to fragments failing the stencil test, zfail to those
//    passing it and failing the depth test, zpass to those passing both (every fragment
//    passing the stencil test when there is no depth test);
//  - the logic op works on the four 8-bit channels of the converted colour, in place of
//    blending, before the colour write mask.
// Order (§ 4.1): alpha test, stencil test, depth test, blending or logic op, masks.
//
// No #include and no namespace here: fragment/stages.hpp includes this file in
// mgl::fragment for the general walk, and raster/span.cpp in each span walk's
// namespace, so that the AVX2 walk's copy is compiled for AVX2 (a copy compiled for the
// baseline would take and return its vectors through memory: a different ABI). Expects
// <GL/gl.h>, <cstdint>, fragment/raster_state.hpp and the MGL_STAGE macro.

// Mask of the lanes where "a FUNC b" holds, for GL's eight comparison functions.
template <typename V>
MGL_STAGE auto compare(GLenum func, V a, V b) {
  using M = decltype(a < b);
  switch (func) {
    case GL_NEVER: return M{};
    case GL_LESS: return a < b;
    case GL_EQUAL: return a == b;
    case GL_LEQUAL: return a <= b;
    case GL_GREATER: return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL: return a >= b;
    default: return M{} - 1;  // GL_ALWAYS
  }
}

// Stencil operation `op` on stored values s (0..255) with reference ref.
template <typename V>
MGL_STAGE V stencil_op(GLenum op, V s, V ref) {
  const V zero{}, max = V{} + 0xFF;
  switch (op) {
    case GL_ZERO: return zero;
    case GL_REPLACE: return ref;
    case GL_INCR: return s < max ? s + 1 : s;
    case GL_DECR: return s > zero ? s - 1 : s;
    case GL_INVERT: return ~s & 0xFF;
    case GL_INCR_WRAP: return (s + 1) & 0xFF;
    case GL_DECR_WRAP: return (s - 1) & 0xFF;
    default: return s;  // GL_KEEP
  }
}

// The stencil test and its updates (the operations of fragment::StencilOps, derived at
// validation), with the depth test's outcome `depth_pass` (all lanes when there is no
// depth test). `live` are the fragments reaching the stencil test; `s` the stored
// values, updated in place through the write mask. Returns the fragments that pass both
// tests. The reference and masks are broadcast where an operation reads them.
template <typename V>
MGL_STAGE V stencil_depth(const ::mgl::fragment::StencilOps& st, V live, V& s, V depth_pass) {
  const V pass = st.func == GL_ALWAYS ? V{} - 1
                                      : compare(st.func, V{} + static_cast<std::int32_t>(st.ref_masked),
                                                s & static_cast<std::int32_t>(st.value_mask));
  const V passed = live & pass, zpass = passed & depth_pass;
  const V ref = V{} + static_cast<std::int32_t>(st.ref);
  V n = s;
  if (st.fail != GL_KEEP) n = (live & ~pass) ? stencil_op(st.fail, s, ref) : n;
  if (st.zfail != GL_KEEP) n = (passed & ~depth_pass) ? stencil_op(st.zfail, s, ref) : n;
  if (st.zpass != GL_KEEP) n = zpass ? stencil_op(st.zpass, s, ref) : n;
  if (!st.whole_write) {
    const std::int32_t mask = static_cast<std::int32_t>(st.write_mask);
    n = (n & mask) | (s & ~mask);
  }
  s = n;
  return zpass;
}

// The alpha test on RGBA8 colours (alpha in the high byte): mask of the passing lanes.
template <typename V, typename U>
MGL_STAGE V alpha_passes(const ::mgl::fragment::AlphaSnapshot& a, U rgba8) {
  return compare(a.func, (V)(rgba8 >> 24), V{} + static_cast<std::int32_t>(a.ref));
}

// The logic op of source s and destination d on RGBA8 colours (§ 4.1.10, table 4.2).
template <typename U>
MGL_STAGE U logic_op(GLenum op, U s, U d) {
  switch (op) {
    case GL_CLEAR: return s ^ s;
    case GL_AND: return s & d;
    case GL_AND_REVERSE: return s & ~d;
    case GL_AND_INVERTED: return ~s & d;
    case GL_NOOP: return d;
    case GL_XOR: return s ^ d;
    case GL_OR: return s | d;
    case GL_NOR: return ~(s | d);
    case GL_EQUIV: return ~(s ^ d);
    case GL_INVERT: return ~d;
    case GL_OR_REVERSE: return s | ~d;
    case GL_COPY_INVERTED: return ~s;
    case GL_OR_INVERTED: return ~s | d;
    case GL_NAND: return ~(s & d);
    case GL_SET: return ~(s ^ s);
    default: return s;  // GL_COPY
  }
}

