// Texture parameters, environments and coordinate generation (GL 1.5 § 3.8.4, § 3.8.13,
// § 2.10.4): glTexParameter*, glTexEnv*, glTexGen* and their queries.
//
// Conversions and errors as Mesa's texparam.c, texenv.c and texgen.c, where they agree
// with the specification: a scalar float given for an enum or level rounds half away
// from zero (glTexParameterf) or truncates (glTexParameterfv); integer colours map
// [-2^31, 2^31 - 1] onto [-1, 1]; colours are clamped when they are specified. Where
// Mesa accepts more (extension values, scalar planes), the specification's error wins.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "state/matrix_inverse.hpp"
#include "state/texture_state.hpp"
#include "util/clamp.hpp"

#include <climits>
#include <cmath>

using namespace mgl;

namespace {

// x86's float-to-int conversion: out of range or NaN gives INT_MIN (what Mesa's C casts
// produce there, so a bad value meets the same error).
GLint to_int_trunc(double x) {
  if (!(x > -2147483649.0 && x < 2147483648.0)) return INT_MIN;
  return static_cast<GLint>(x);
}
GLint to_int_round(float x) {
  if (x > 0) return x > float(INT_MAX) ? INT_MAX : to_int_trunc(double(x) + 0.5);
  return x < float(INT_MIN) ? INT_MIN : to_int_trunc(double(x) - 0.5);
}
// Mesa's INT_TO_FLOAT and FLOAT_TO_INT for colours.
GLfloat int_to_float(GLint i) { return static_cast<GLfloat>((2.0f * float(i) + 1.0f) * (1.0f / 4294967294.0)); }
GLint float_to_int(GLfloat f) { return to_int_trunc(2147483647.0 * double(f)); }
// Mesa's LCLAMPF: a float state value for glGetIntegerv, rounded and saturated.
GLint lclampf(GLfloat a) {
  if (!(a > float(INT_MIN))) return INT_MIN;
  if (a >= float(INT_MAX)) return INT_MAX;
  return static_cast<GLint>(std::lround(a));
}
glm::vec4 clamp4(const GLfloat* v) { return {clamp_unit(v[0]), clamp_unit(v[1]), clamp_unit(v[2]), clamp_unit(v[3])}; }

// --- glTexParameter ---

// The object bound to `target` on the active unit, or null (GL_INVALID_ENUM).
TextureObject* parameter_object(Context& ctx, GLenum target) {
  const auto t = texture_target(target);
  if (!t) {
    record_error(ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  return &ctx.texture.bound(*t);
}

bool is_wrap(GLint w) {
  return w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER || w == GL_REPEAT || w == GL_MIRRORED_REPEAT;
}

// Parameters whose value is an enum, a level or a flag: given as integers.
bool integer_parameter(GLenum pname) {
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
    case GL_TEXTURE_MAG_FILTER:
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R:
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
    case GL_GENERATE_MIPMAP:
    case GL_TEXTURE_COMPARE_MODE:
    case GL_TEXTURE_COMPARE_FUNC:
    case GL_DEPTH_TEXTURE_MODE: return true;
    default: return false;
  }
}

void set_parameter_i(Context& ctx, TextureParams& p, GLenum pname, GLint v) {
  const auto bad = [&](GLenum e) { record_error(ctx, e); };
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (v == GL_NEAREST || v == GL_LINEAR || v == GL_NEAREST_MIPMAP_NEAREST || v == GL_LINEAR_MIPMAP_NEAREST ||
          v == GL_NEAREST_MIPMAP_LINEAR || v == GL_LINEAR_MIPMAP_LINEAR)
        p.min_filter = GLenum(v);
      else
        bad(GL_INVALID_ENUM);
      return;
    case GL_TEXTURE_MAG_FILTER:
      if (v == GL_NEAREST || v == GL_LINEAR)
        p.mag_filter = GLenum(v);
      else
        bad(GL_INVALID_ENUM);
      return;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R: {
      if (!is_wrap(v)) return bad(GL_INVALID_ENUM);
      GLenum& w = pname == GL_TEXTURE_WRAP_S ? p.wrap_s : pname == GL_TEXTURE_WRAP_T ? p.wrap_t : p.wrap_r;
      w = GLenum(v);
      return;
    }
    case GL_TEXTURE_BASE_LEVEL:
      if (v < 0) return bad(GL_INVALID_VALUE);
      p.base_level = v;
      return;
    case GL_TEXTURE_MAX_LEVEL:
      if (v < 0) return bad(GL_INVALID_VALUE);
      p.max_level = v;
      return;
    case GL_GENERATE_MIPMAP: p.generate_mipmap = v != 0; return;
    case GL_TEXTURE_COMPARE_MODE:
      if (v == GL_NONE || v == GL_COMPARE_R_TO_TEXTURE)
        p.compare_mode = GLenum(v);
      else
        bad(GL_INVALID_ENUM);
      return;
    case GL_TEXTURE_COMPARE_FUNC:
      // GL 1.5 (ARB_shadow) has these two; Mesa takes all eight of EXT_shadow_funcs.
      if (v == GL_LEQUAL || v == GL_GEQUAL)
        p.compare_func = GLenum(v);
      else
        bad(GL_INVALID_ENUM);
      return;
    case GL_DEPTH_TEXTURE_MODE:
      if (v == GL_LUMINANCE || v == GL_INTENSITY || v == GL_ALPHA)
        p.depth_texture_mode = GLenum(v);
      else
        bad(GL_INVALID_ENUM);
      return;
    default: bad(GL_INVALID_ENUM);
  }
}

// Float parameters; `v` holds four values for the border colour.
void set_parameter_f(Context& ctx, TextureParams& p, GLenum pname, const GLfloat* v) {
  switch (pname) {
    case GL_TEXTURE_MIN_LOD: p.min_lod = v[0]; return;
    case GL_TEXTURE_MAX_LOD: p.max_lod = v[0]; return;
    case GL_TEXTURE_PRIORITY: p.priority = clamp_unit(v[0]); return;
    case GL_TEXTURE_LOD_BIAS: p.lod_bias = v[0]; return;
    case GL_TEXTURE_BORDER_COLOR: p.border_color = clamp4(v); return;
    default: record_error(ctx, GL_INVALID_ENUM);
  }
}

enum class Call { f, fv, i, iv };

void tex_parameter(GLenum target, GLenum pname, Call call, const GLfloat* fv, const GLint* iv) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  TextureObject* object = parameter_object(*ctx, target);
  if (!object) return;
  TextureParams& p = object->params;
  const bool scalar = call == Call::f || call == Call::i;
  if (scalar && pname == GL_TEXTURE_BORDER_COLOR) return record_error(*ctx, GL_INVALID_ENUM);
  if ((!scalar && !(fv || iv))) return;
  if (integer_parameter(pname)) {
    GLint v = 0;
    switch (call) {
      case Call::f: v = to_int_round(fv[0]); break;
      case Call::fv: v = to_int_trunc(fv[0]); break;
      case Call::i:
      case Call::iv: v = iv[0]; break;
    }
    return set_parameter_i(*ctx, p, pname, v);
  }
  GLfloat f[4] = {0, 0, 0, 0};
  if (call == Call::f || call == Call::fv) {
    for (int k = 0; k < (pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1); ++k) f[k] = fv[k];
  } else if (pname == GL_TEXTURE_BORDER_COLOR) {
    for (int k = 0; k < 4; ++k) f[k] = int_to_float(iv[k]);
  } else {
    f[0] = static_cast<GLfloat>(iv[0]);
  }
  set_parameter_f(*ctx, p, pname, f);
}

// glGetTexParameter: false for a pname it does not know.
template <typename T>
bool get_parameter(const TextureParams& p, GLenum pname, T* out) {
  constexpr bool kInt = std::is_same_v<T, GLint>;
  const auto e = [&](GLenum v) { out[0] = static_cast<T>(GLint(v)); };
  const auto f = [&](GLfloat v) {
    if constexpr (kInt) out[0] = lclampf(v);
    else out[0] = v;
  };
  const auto unit = [&](GLfloat v) {
    if constexpr (kInt) out[0] = float_to_int(v);
    else out[0] = v;
  };
  switch (pname) {
    case GL_TEXTURE_MAG_FILTER: e(p.mag_filter); return true;
    case GL_TEXTURE_MIN_FILTER: e(p.min_filter); return true;
    case GL_TEXTURE_WRAP_S: e(p.wrap_s); return true;
    case GL_TEXTURE_WRAP_T: e(p.wrap_t); return true;
    case GL_TEXTURE_WRAP_R: e(p.wrap_r); return true;
    case GL_TEXTURE_BORDER_COLOR:
      for (int k = 0; k < 4; ++k) {
        if constexpr (kInt) out[k] = float_to_int(p.border_color[k]);
        else out[k] = p.border_color[k];
      }
      return true;
    case GL_TEXTURE_RESIDENT: out[0] = 1; return true;
    case GL_TEXTURE_PRIORITY: unit(p.priority); return true;
    case GL_TEXTURE_MIN_LOD: f(p.min_lod); return true;
    case GL_TEXTURE_MAX_LOD: f(p.max_lod); return true;
    case GL_TEXTURE_BASE_LEVEL: out[0] = static_cast<T>(p.base_level); return true;
    case GL_TEXTURE_MAX_LEVEL: out[0] = static_cast<T>(p.max_level); return true;
    case GL_GENERATE_MIPMAP: out[0] = p.generate_mipmap ? 1 : 0; return true;
    case GL_TEXTURE_COMPARE_MODE: e(p.compare_mode); return true;
    case GL_TEXTURE_COMPARE_FUNC: e(p.compare_func); return true;
    case GL_DEPTH_TEXTURE_MODE: e(p.depth_texture_mode); return true;
    case GL_TEXTURE_LOD_BIAS: f(p.lod_bias); return true;
    default: return false;
  }
}

template <typename T>
void get_tex_parameter(GLenum target, GLenum pname, T* out) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  TextureObject* object = parameter_object(*ctx, target);
  if (!object || !out) return;
  if (!get_parameter(object->params, pname, out)) record_error(*ctx, GL_INVALID_ENUM);
}

// --- glTexEnv ---

bool valid_combine(GLenum pname, GLint v) {
  switch (v) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT: return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: return pname == GL_COMBINE_RGB;
    default: return false;
  }
}

bool valid_source(GLint v) {
  if (v == GL_TEXTURE || v == GL_CONSTANT || v == GL_PRIMARY_COLOR || v == GL_PREVIOUS) return true;
  // ARB_texture_env_crossbar, core in GL 1.4: any unit's texture.
  return v >= GL_TEXTURE0 && v < GL_TEXTURE0 + kMaxTextureUnits;
}

// `v` holds four values for the colour; scalars come as v[0].
void tex_env(GLenum target, GLenum pname, const GLfloat* v) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  TextureEnv& env = ctx->texture.unit().env;
  const auto bad = [&](GLenum e) { record_error(*ctx, e); };
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return bad(GL_INVALID_ENUM);
    env.lod_bias = v[0];
    return;
  }
  if (target != GL_TEXTURE_ENV) return bad(GL_INVALID_ENUM);
  const GLint i = to_int_trunc(v[0]);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (i == GL_MODULATE || i == GL_BLEND || i == GL_DECAL || i == GL_REPLACE || i == GL_ADD || i == GL_COMBINE)
        env.mode = GLenum(i);
      else
        bad(GL_INVALID_ENUM);
      return;
    case GL_TEXTURE_ENV_COLOR: env.color = clamp4(v); return;
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA:
      if (!valid_combine(pname, i)) return bad(GL_INVALID_ENUM);
      (pname == GL_COMBINE_RGB ? env.combine_rgb : env.combine_alpha) = GLenum(i);
      return;
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB:
      if (!valid_source(i)) return bad(GL_INVALID_ENUM);
      env.source_rgb[pname - GL_SOURCE0_RGB] = GLenum(i);
      return;
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA:
      if (!valid_source(i)) return bad(GL_INVALID_ENUM);
      env.source_alpha[pname - GL_SOURCE0_ALPHA] = GLenum(i);
      return;
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
      if (i != GL_SRC_COLOR && i != GL_ONE_MINUS_SRC_COLOR && i != GL_SRC_ALPHA && i != GL_ONE_MINUS_SRC_ALPHA)
        return bad(GL_INVALID_ENUM);
      env.operand_rgb[pname - GL_OPERAND0_RGB] = GLenum(i);
      return;
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA:
      if (i != GL_SRC_ALPHA && i != GL_ONE_MINUS_SRC_ALPHA) return bad(GL_INVALID_ENUM);
      env.operand_alpha[pname - GL_OPERAND0_ALPHA] = GLenum(i);
      return;
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      // Mesa checks the value before the name.
      if (v[0] != 1.0f && v[0] != 2.0f && v[0] != 4.0f) return bad(GL_INVALID_VALUE);
      (pname == GL_RGB_SCALE ? env.rgb_scale : env.alpha_scale) = GLint(v[0]);
      return;
    default: bad(GL_INVALID_ENUM);
  }
}

// The integer-valued environment state, or -1 (GL_INVALID_ENUM).
GLint env_integer(const TextureEnv& env, GLenum pname) {
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: return GLint(env.mode);
    case GL_COMBINE_RGB: return GLint(env.combine_rgb);
    case GL_COMBINE_ALPHA: return GLint(env.combine_alpha);
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB: return GLint(env.source_rgb[pname - GL_SOURCE0_RGB]);
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA: return GLint(env.source_alpha[pname - GL_SOURCE0_ALPHA]);
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB: return GLint(env.operand_rgb[pname - GL_OPERAND0_RGB]);
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA: return GLint(env.operand_alpha[pname - GL_OPERAND0_ALPHA]);
    case GL_RGB_SCALE: return env.rgb_scale;
    case GL_ALPHA_SCALE: return env.alpha_scale;
    default: return -1;
  }
}

template <typename T>
void get_tex_env(GLenum target, GLenum pname, T* out) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx || !out) return;
  const TextureEnv& env = ctx->texture.unit().env;
  constexpr bool kInt = std::is_same_v<T, GLint>;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return record_error(*ctx, GL_INVALID_ENUM);
    if constexpr (kInt) out[0] = to_int_trunc(env.lod_bias);  // Mesa truncates here
    else out[0] = env.lod_bias;
    return;
  }
  if (target != GL_TEXTURE_ENV) return record_error(*ctx, GL_INVALID_ENUM);
  if (pname == GL_TEXTURE_ENV_COLOR) {
    for (int k = 0; k < 4; ++k) {
      if constexpr (kInt) out[k] = float_to_int(env.color[k]);
      else out[k] = env.color[k];
    }
    return;
  }
  const GLint v = env_integer(env, pname);
  if (v < 0) return record_error(*ctx, GL_INVALID_ENUM);
  out[0] = static_cast<T>(v);
}

// --- glTexGen ---

TexGenCoord* gen_coord(Context& ctx, GLenum coord) {
  if (coord < GL_S || coord > GL_Q) {
    record_error(ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  return &ctx.texture.unit().gen[coord - GL_S];  // enums: GL_S .. GL_Q
}

// `v` holds four values for the planes, `vector` says whether the call was a v form
// (§ 2.10.4: the planes only through those).
void tex_gen(GLenum coord, GLenum pname, const GLfloat* v, bool vector) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  TexGenCoord* g = gen_coord(*ctx, coord);
  if (!g) return;
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLint m = to_int_trunc(v[0]);
      bool ok = m == GL_OBJECT_LINEAR || m == GL_EYE_LINEAR;
      if (m == GL_SPHERE_MAP) ok = coord == GL_S || coord == GL_T;
      if (m == GL_REFLECTION_MAP || m == GL_NORMAL_MAP) ok = coord != GL_Q;
      if (!ok) return record_error(*ctx, GL_INVALID_ENUM);
      g->mode = GLenum(m);
      return;
    }
    case GL_OBJECT_PLANE:
      if (!vector) return record_error(*ctx, GL_INVALID_ENUM);
      g->object_plane = glm::vec4(v[0], v[1], v[2], v[3]);
      return;
    case GL_EYE_PLANE: {
      if (!vector) return record_error(*ctx, GL_INVALID_ENUM);
      // Kept in eye coordinates: the plane times Mesa's inverse of the modelview.
      MatrixStack& mv = ctx->transform.modelview;
      g->eye_plane = row_times(glm::vec4(v[0], v[1], v[2], v[3]), gl_inverse(mv.top(), mv.top_flags()));
      return;
    }
    default: record_error(*ctx, GL_INVALID_ENUM);
  }
}

template <typename T>
void get_tex_gen(GLenum coord, GLenum pname, T* out) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  TexGenCoord* g = gen_coord(*ctx, coord);
  if (!g || !out) return;
  const auto plane = [&](const glm::vec4& p) {
    for (int k = 0; k < 4; ++k) {
      if constexpr (std::is_same_v<T, GLint>) out[k] = to_int_trunc(p[k]);
      else out[k] = p[k];
    }
  };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: out[0] = static_cast<T>(GLint(g->mode)); return;
    case GL_OBJECT_PLANE: plane(g->object_plane); return;
    case GL_EYE_PLANE: plane(g->eye_plane); return;
    default: record_error(*ctx, GL_INVALID_ENUM);
  }
}

// The number of values a parameter takes, for copying pointer arguments into lists.
std::size_t parameter_count(GLenum pname) {
  switch (pname) {
    case GL_TEXTURE_BORDER_COLOR:
    case GL_TEXTURE_ENV_COLOR:
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE: return 4;
    default: return 1;
  }
}

template <typename T>
void widen(const T* in, GLenum pname, GLfloat (&out)[4]) {
  for (std::size_t k = 0; k < parameter_count(pname); ++k) out[k] = static_cast<GLfloat>(in[k]);
}

}  // namespace

MGLAPI void APIENTRY mglTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  MGL_COMPILE(mglTexParameterf, target, pname, param);
  tex_parameter(target, pname, Call::f, &param, nullptr);
}
MGLAPI void APIENTRY mglTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  MGL_COMPILE(mglTexParameterfv, target, pname, lists::copy(params, parameter_count(pname)));
  tex_parameter(target, pname, Call::fv, params, nullptr);
}
MGLAPI void APIENTRY mglTexParameteri(GLenum target, GLenum pname, GLint param) {
  MGL_COMPILE(mglTexParameteri, target, pname, param);
  tex_parameter(target, pname, Call::i, nullptr, &param);
}
MGLAPI void APIENTRY mglTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  MGL_COMPILE(mglTexParameteriv, target, pname, lists::copy(params, parameter_count(pname)));
  tex_parameter(target, pname, Call::iv, nullptr, params);
}
MGLAPI void APIENTRY mglGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  get_tex_parameter(target, pname, params);
}
MGLAPI void APIENTRY mglGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  get_tex_parameter(target, pname, params);
}

MGLAPI void APIENTRY mglTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  MGL_COMPILE(mglTexEnvf, target, pname, param);
  const GLfloat v[4] = {param, 0, 0, 0};
  tex_env(target, pname, v);
}
MGLAPI void APIENTRY mglTexEnvi(GLenum target, GLenum pname, GLint param) {
  MGL_COMPILE(mglTexEnvi, target, pname, param);
  const GLfloat v[4] = {static_cast<GLfloat>(param), 0, 0, 0};
  tex_env(target, pname, v);
}
MGLAPI void APIENTRY mglTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  MGL_COMPILE(mglTexEnvfv, target, pname, lists::copy(params, parameter_count(pname)));
  if (!params) return;
  GLfloat v[4] = {0, 0, 0, 0};
  widen(params, pname, v);
  tex_env(target, pname, v);
}
MGLAPI void APIENTRY mglTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  MGL_COMPILE(mglTexEnviv, target, pname, lists::copy(params, parameter_count(pname)));
  if (!params) return;
  GLfloat v[4] = {0, 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR)
    for (int k = 0; k < 4; ++k) v[k] = int_to_float(params[k]);
  else
    v[0] = static_cast<GLfloat>(params[0]);
  tex_env(target, pname, v);
}
MGLAPI void APIENTRY mglGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) { get_tex_env(target, pname, params); }
MGLAPI void APIENTRY mglGetTexEnviv(GLenum target, GLenum pname, GLint* params) { get_tex_env(target, pname, params); }

#define MGL_TEXGEN_VARIANTS(suffix, T)                                                          \
  MGLAPI void APIENTRY mglTexGen##suffix(GLenum coord, GLenum pname, T param) {                  \
    MGL_COMPILE(mglTexGen##suffix, coord, pname, param);                                        \
    const GLfloat v[4] = {static_cast<GLfloat>(param), 0, 0, 0};                                \
    tex_gen(coord, pname, v, false);                                                            \
  }                                                                                             \
  MGLAPI void APIENTRY mglTexGen##suffix##v(GLenum coord, GLenum pname, const T* params) {       \
    MGL_COMPILE(mglTexGen##suffix##v, coord, pname, lists::copy(params, parameter_count(pname))); \
    if (!params) return;                                                                        \
    GLfloat v[4] = {0, 0, 0, 0};                                                                \
    widen(params, pname, v);                                                                    \
    tex_gen(coord, pname, v, true);                                                             \
  }                                                                                             \
  MGLAPI void APIENTRY mglGetTexGen##suffix##v(GLenum coord, GLenum pname, T* params) {          \
    get_tex_gen(coord, pname, params);                                                          \
  }
MGL_TEXGEN_VARIANTS(i, GLint)
MGL_TEXGEN_VARIANTS(f, GLfloat)
MGL_TEXGEN_VARIANTS(d, GLdouble)
#undef MGL_TEXGEN_VARIANTS
