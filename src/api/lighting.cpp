// Lighting commands (GL 1.5 § 2.7, § 2.14): glNormal, glSecondaryColor, glLight,
// glLightModel, glMaterial, glColorMaterial and their queries. Argument checks follow
// the specification; where it leaves a choice (NaN parameters pass the range checks,
// glMaterial of a property that colour material tracks is ignored) Mesa's answer.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "state/state_query.hpp"
#include "tnl/eye_space.hpp"
#include "vertex/convert.hpp"

#include <cmath>
#include <numbers>

using namespace mgl;

namespace {

// --- Current normal and secondary colour (§ 2.7) ---

void normal(GLfloat x, GLfloat y, GLfloat z) {
  Context* ctx = api::context();
  if (!ctx) return;
  ctx->current.normal = glm::vec3(x, y, z);
  // The batch open stores normals per vertex from the first that differs (state/vertex_batch.hpp).
  if (ctx->inside_begin_end()) ctx->batch.normal.set_next(ctx->batch.size(), ctx->current.normal);
}

// Normals are signed normalized values (table 2.9), floating-point ones as given.
template <typename T>
void normal3(T x, T y, T z) {
  MGL_COMPILE_VERTEX(normal3<T>, x, y, z);
  normal(color_component(x), color_component(y), color_component(z));
}

template <typename T>
void secondary_color3(T r, T g, T b) {
  MGL_COMPILE_VERTEX(secondary_color3<T>, r, g, b);
  // The secondary colour has no alpha: GL keeps its fourth component 0 (§ 2.7; Mesa
  // reports 1).
  Context* ctx = api::context();
  if (!ctx) return;
  ctx->current.secondary_color = glm::vec4(color_component(r), color_component(g), color_component(b), 0.0f);
  if (!ctx->immediate_format.secondary) [[unlikely]]
    api::add_to_immediate_format(*ctx, true);
  if (ctx->inside_begin_end()) ctx->batch.secondary_color.set_next(ctx->batch.size(), ctx->current.secondary_color);
}

// --- Light sources (§ 2.14.1, table 2.10) ---

LightSource* light_source(Context& ctx, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) {
    record_error(ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  return &ctx.lighting.light[light - GL_LIGHT0];
}

// How many values a light parameter has; 0 for a name that is none.
int light_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

bool is_light_color(GLenum pname) { return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR; }

void light(GLenum which, GLenum pname, const GLfloat* p) {
  Context* ctx = api::context_changing(dirty::kLighting);
  if (!ctx) return;
  LightSource* l = light_source(*ctx, which);
  if (!l) return;
  if (light_param_count(pname) == 0) return record_error(*ctx, GL_INVALID_ENUM);
  if (!p) return;
  const glm::mat4& mv = ctx->transform.modelview.top();
  switch (pname) {
    case GL_AMBIENT: l->ambient = glm::vec4(p[0], p[1], p[2], p[3]); break;
    case GL_DIFFUSE: l->diffuse = glm::vec4(p[0], p[1], p[2], p[3]); break;
    case GL_SPECULAR: l->specular = glm::vec4(p[0], p[1], p[2], p[3]); break;
    // Positions are transformed by the modelview, directions by its upper 3x3, when given,
    // the products summed left to right as Mesa's TRANSFORM_POINT sums them (glm's
    // matrix-vector product adds them in pairs, a different rounding).
    case GL_POSITION: l->position = tnl::eye_position(mv, glm::vec4(p[0], p[1], p[2], p[3])); break;
    case GL_SPOT_DIRECTION:
      l->spot_direction = glm::vec3(mv[0]) * p[0] + glm::vec3(mv[1]) * p[1] + glm::vec3(mv[2]) * p[2];
      break;
    case GL_SPOT_EXPONENT:
      if (p[0] < 0.0f || p[0] > kMaxSpotExponent) return record_error(*ctx, GL_INVALID_VALUE);
      l->spot_exponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0.0f || p[0] > 90.0f) && p[0] != 180.0f) return record_error(*ctx, GL_INVALID_VALUE);
      l->spot_cutoff = p[0];
      // As Mesa: the cosine of the angle converted in double, negative cosines as 0.
      l->cos_cutoff = std::max(0.0f, std::cos(static_cast<float>(p[0] * std::numbers::pi / 180.0)));
      break;
    default: {  // the attenuation factors
      if (p[0] < 0.0f) return record_error(*ctx, GL_INVALID_VALUE);
      float& f = pname == GL_CONSTANT_ATTENUATION ? l->constant_attenuation
                 : pname == GL_LINEAR_ATTENUATION ? l->linear_attenuation
                                                  : l->quadratic_attenuation;
      f = p[0];
      break;
    }
  }
}

void light_int(GLenum which, GLenum pname, const GLint* p) {
  GLfloat f[4] = {0, 0, 0, 0};
  if (p) {
    const int n = light_param_count(pname);
    for (int i = 0; i < n; ++i) f[i] = is_light_color(pname) ? color_component(p[i]) : static_cast<GLfloat>(p[i]);
  }
  light(which, pname, p ? f : nullptr);
}

// The values of a light parameter, in eye coordinates for position and direction.
int get_light(Context& ctx, GLenum which, GLenum pname, GLfloat* out) {
  LightSource* l = light_source(ctx, which);
  if (!l) return 0;
  const auto put4 = [&](const glm::vec4& v) { out[0] = v.x, out[1] = v.y, out[2] = v.z, out[3] = v.w; };
  switch (pname) {
    case GL_AMBIENT: put4(l->ambient); return 4;
    case GL_DIFFUSE: put4(l->diffuse); return 4;
    case GL_SPECULAR: put4(l->specular); return 4;
    case GL_POSITION: put4(l->position); return 4;
    case GL_SPOT_DIRECTION: out[0] = l->spot_direction.x, out[1] = l->spot_direction.y, out[2] = l->spot_direction.z; return 3;
    case GL_SPOT_EXPONENT: out[0] = l->spot_exponent; return 1;
    case GL_SPOT_CUTOFF: out[0] = l->spot_cutoff; return 1;
    case GL_CONSTANT_ATTENUATION: out[0] = l->constant_attenuation; return 1;
    case GL_LINEAR_ATTENUATION: out[0] = l->linear_attenuation; return 1;
    case GL_QUADRATIC_ATTENUATION: out[0] = l->quadratic_attenuation; return 1;
    default: record_error(ctx, GL_INVALID_ENUM); return 0;
  }
}

// --- Light model (§ 2.14.1, table 2.11) ---

void light_model(GLenum pname, const GLfloat* p) {
  Context* ctx = api::context_changing(dirty::kLighting | dirty::kRaster);
  if (!ctx) return;
  LightingState& ls = ctx->lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      if (p) ls.model_ambient = glm::vec4(p[0], p[1], p[2], p[3]);
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      if (p) ls.local_viewer = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      if (p) ls.two_side = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      if (!p) return;
      if (p[0] == static_cast<GLfloat>(GL_SINGLE_COLOR))
        ls.color_control = GL_SINGLE_COLOR;
      else if (p[0] == static_cast<GLfloat>(GL_SEPARATE_SPECULAR_COLOR))
        ls.color_control = GL_SEPARATE_SPECULAR_COLOR;
      else
        record_error(*ctx, GL_INVALID_ENUM);
      return;
    default: record_error(*ctx, GL_INVALID_ENUM);
  }
}

std::size_t light_model_copy_count(GLenum pname);

void light_model_int(GLenum pname, const GLint* p) {
  GLfloat f[4] = {0, 0, 0, 0};
  if (p) {
    // As many values as a display list copies: none for a bad name (found by fuzzing:
    // a compiled glLightModeliv with a bad name read past its empty copy).
    const int n = static_cast<int>(light_model_copy_count(pname));
    for (int i = 0; i < n; ++i)
      f[i] = pname == GL_LIGHT_MODEL_AMBIENT ? color_component(p[i]) : static_cast<GLfloat>(p[i]);
  }
  light_model(pname, p ? f : nullptr);
}

// --- Materials (§ 2.14.2-2.14.3) ---

// The material bits a face names, or 0 (GL_INVALID_ENUM) for a name that is no face.
unsigned face_bits(GLenum face) {
  switch (face) {
    case GL_FRONT: return kFrontMaterialBits;
    case GL_BACK: return kBackMaterialBits;
    case GL_FRONT_AND_BACK: return kFrontMaterialBits | kBackMaterialBits;
    default: return 0;
  }
}

// The material bits of a property name for both faces, or 0 if it names none.
unsigned property_bits(GLenum pname) {
  const auto both = [](int p) { return material_bit(p, 0) | material_bit(p, 1); };
  switch (pname) {
    case GL_EMISSION: return both(kMaterialEmission);
    case GL_AMBIENT: return both(kMaterialAmbient);
    case GL_DIFFUSE: return both(kMaterialDiffuse);
    case GL_SPECULAR: return both(kMaterialSpecular);
    case GL_AMBIENT_AND_DIFFUSE: return both(kMaterialAmbient) | both(kMaterialDiffuse);
    case GL_SHININESS: return both(kMaterialShininess);
    case GL_COLOR_INDEXES: return both(kMaterialIndexes);
    default: return 0;
  }
}

int material_param_count(GLenum pname) {
  return pname == GL_SHININESS ? 1 : pname == GL_COLOR_INDEXES ? 3 : 4;
}

// How many values a display list copies from a glLight*v / glLightModel*v / glMaterial*v
// array: none for a name that is not a parameter (the call fails when it executes).
std::size_t light_copy_count(GLenum pname) { return static_cast<std::size_t>(light_param_count(pname)); }
std::size_t light_model_copy_count(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE: case GL_LIGHT_MODEL_COLOR_CONTROL: return 1;
    default: return 0;
  }
}
std::size_t material_copy_count(GLenum pname) {
  return property_bits(pname) ? static_cast<std::size_t>(material_param_count(pname)) : 0;
}

void material(GLenum face, GLenum pname, const GLfloat* p) {
  // Legal between glBegin and glEnd (§ 2.6.3): there it changes the material of the
  // vertices that follow, so it travels with the batch.
  Context* ctx = api::context();
  if (!ctx) return;
  const unsigned faces = face_bits(face);
  if (!faces) return record_error(*ctx, GL_INVALID_ENUM);
  const unsigned props = property_bits(pname);
  if (!props) return record_error(*ctx, GL_INVALID_ENUM);
  if (!p) return;
  if (pname == GL_SHININESS && (p[0] < 0.0f || p[0] > kMaxShininess)) return record_error(*ctx, GL_INVALID_VALUE);
  unsigned mask = faces & props;
  // Properties that follow the current colour ignore glMaterial, as in Mesa.
  if (ctx->enabled[GL_COLOR_MATERIAL]) mask &= ~ctx->lighting.color_material_mask;
  glm::vec4 value(0.0f);
  const int n = material_param_count(pname);
  for (int i = 0; i < n; ++i) value[i] = p[i];
  if (ctx->inside_begin_end()) {
    ctx->batch.material_changes.push_back({static_cast<std::uint32_t>(ctx->batch.size()), mask, value});
  } else {
    if (ctx->batch_pending) pipeline::draw_pending_vertices(*ctx);  // drawn with the material so far
    set_material(ctx->lighting.material, mask, value);
    ctx->dirty |= dirty::kLighting;
  }
}

void material_int(GLenum face, GLenum pname, const GLint* p) {
  GLfloat f[4] = {0, 0, 0, 0};
  if (p) {
    // As many values as a display list copies: none for a bad name (found by fuzzing:
    // a compiled glMaterialiv with a bad name read past its empty copy).
    const int n = static_cast<int>(material_copy_count(pname));
    const bool color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
    for (int i = 0; i < n; ++i) f[i] = color ? color_component(p[i]) : static_cast<GLfloat>(p[i]);
  }
  material(face, pname, p ? f : nullptr);
}

// The values of a material property of one face and their count, or 0 after an error.
int get_material(Context& ctx, GLenum face, GLenum pname, GLfloat* out) {
  if (face != GL_FRONT && face != GL_BACK) {
    record_error(ctx, GL_INVALID_ENUM);
    return 0;
  }
  const Material& m = ctx.lighting.material[face == GL_BACK ? 1 : 0];
  const auto put4 = [&](const glm::vec4& v) { out[0] = v.x, out[1] = v.y, out[2] = v.z, out[3] = v.w; };
  switch (pname) {
    case GL_AMBIENT: put4(m.ambient); return 4;
    case GL_DIFFUSE: put4(m.diffuse); return 4;
    case GL_SPECULAR: put4(m.specular); return 4;
    case GL_EMISSION: put4(m.emission); return 4;
    case GL_SHININESS: out[0] = m.shininess; return 1;
    case GL_COLOR_INDEXES: out[0] = m.color_indexes.x, out[1] = m.color_indexes.y, out[2] = m.color_indexes.z; return 3;
    default: record_error(ctx, GL_INVALID_ENUM); return 0;
  }
}

// Integer queries: colours map [-1, 1] onto the integer range (§ 6.1.2), other values round.
void to_ints(const GLfloat* f, int n, bool normalized, GLint* out) {
  StateValue v;
  v.kind = normalized ? StateValue::Kind::Normalized : StateValue::Kind::Float;
  for (int i = 0; i < n; ++i) v.push(f[i]);
  for (int i = 0; i < n; ++i) out[i] = v.as<GLint>(i);
}

}  // namespace

// glNormal3{b,s,i,f,d}[v]
#define MGL_NORMAL_VARIANTS(suffix, T)                                                      \
  MGLAPI void APIENTRY mglNormal3##suffix(T x, T y, T z) { normal3<T>(x, y, z); }           \
  MGLAPI void APIENTRY mglNormal3##suffix##v(const T* v) {                                  \
    if (v) normal3<T>(v[0], v[1], v[2]);                                                    \
  }
MGL_NORMAL_VARIANTS(b, GLbyte)
MGL_NORMAL_VARIANTS(s, GLshort)
MGL_NORMAL_VARIANTS(i, GLint)
MGL_NORMAL_VARIANTS(f, GLfloat)
MGL_NORMAL_VARIANTS(d, GLdouble)
#undef MGL_NORMAL_VARIANTS

// glSecondaryColor3{b,s,i,f,d,ub,us,ui}[v]
#define MGL_SECONDARY_COLOR_VARIANTS(suffix, T)                                                     \
  MGLAPI void APIENTRY mglSecondaryColor3##suffix(T r, T g, T b) { secondary_color3<T>(r, g, b); }  \
  MGLAPI void APIENTRY mglSecondaryColor3##suffix##v(const T* v) {                                  \
    if (v) secondary_color3<T>(v[0], v[1], v[2]);                                                   \
  }
MGL_SECONDARY_COLOR_VARIANTS(b, GLbyte)
MGL_SECONDARY_COLOR_VARIANTS(s, GLshort)
MGL_SECONDARY_COLOR_VARIANTS(i, GLint)
MGL_SECONDARY_COLOR_VARIANTS(f, GLfloat)
MGL_SECONDARY_COLOR_VARIANTS(d, GLdouble)
MGL_SECONDARY_COLOR_VARIANTS(ub, GLubyte)
MGL_SECONDARY_COLOR_VARIANTS(us, GLushort)
MGL_SECONDARY_COLOR_VARIANTS(ui, GLuint)
#undef MGL_SECONDARY_COLOR_VARIANTS

MGLAPI void APIENTRY mglLightf(GLenum l, GLenum pname, GLfloat param) {
  MGL_COMPILE(mglLightf, l, pname, param);
  // The scalar form takes single-valued parameters only.
  if (light_param_count(pname) > 1) {
    if (Context* ctx = api::context_changing(dirty::kLighting)) record_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  light(l, pname, &param);
}
MGLAPI void APIENTRY mglLighti(GLenum l, GLenum pname, GLint param) {
  mglLightf(l, pname, static_cast<GLfloat>(param));
}
MGLAPI void APIENTRY mglLightfv(GLenum l, GLenum pname, const GLfloat* params) {
  MGL_COMPILE(mglLightfv, l, pname, lists::copy(params, light_copy_count(pname)));
  light(l, pname, params);
}
MGLAPI void APIENTRY mglLightiv(GLenum l, GLenum pname, const GLint* params) {
  MGL_COMPILE(mglLightiv, l, pname, lists::copy(params, light_copy_count(pname)));
  light_int(l, pname, params);
}

MGLAPI void APIENTRY mglGetLightfv(GLenum l, GLenum pname, GLfloat* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  GLfloat v[4];
  const int n = get_light(*ctx, l, pname, v);
  if (params)
    for (int i = 0; i < n; ++i) params[i] = v[i];
}
MGLAPI void APIENTRY mglGetLightiv(GLenum l, GLenum pname, GLint* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  GLfloat v[4];
  const int n = get_light(*ctx, l, pname, v);
  if (params) to_ints(v, n, is_light_color(pname), params);
}

MGLAPI void APIENTRY mglLightModelf(GLenum pname, GLfloat param) {
  MGL_COMPILE(mglLightModelf, pname, param);
  if (pname == GL_LIGHT_MODEL_AMBIENT) {
    if (Context* ctx = api::context_changing(dirty::kLighting | dirty::kRaster)) record_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  light_model(pname, &param);
}
MGLAPI void APIENTRY mglLightModeli(GLenum pname, GLint param) {
  mglLightModelf(pname, static_cast<GLfloat>(param));
}
MGLAPI void APIENTRY mglLightModelfv(GLenum pname, const GLfloat* params) {
  MGL_COMPILE(mglLightModelfv, pname, lists::copy(params, light_model_copy_count(pname)));
  light_model(pname, params);
}
MGLAPI void APIENTRY mglLightModeliv(GLenum pname, const GLint* params) {
  MGL_COMPILE(mglLightModeliv, pname, lists::copy(params, light_model_copy_count(pname)));
  light_model_int(pname, params);
}

MGLAPI void APIENTRY mglMaterialf(GLenum face, GLenum pname, GLfloat param) {
  MGL_COMPILE(mglMaterialf, face, pname, param);
  if (pname != GL_SHININESS) {
    if (Context* ctx = api::context()) record_error(*ctx, GL_INVALID_ENUM);
    return;
  }
  material(face, pname, &param);
}
MGLAPI void APIENTRY mglMateriali(GLenum face, GLenum pname, GLint param) {
  mglMaterialf(face, pname, static_cast<GLfloat>(param));
}
MGLAPI void APIENTRY mglMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  MGL_COMPILE(mglMaterialfv, face, pname, lists::copy(params, material_copy_count(pname)));
  material(face, pname, params);
}
MGLAPI void APIENTRY mglMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  MGL_COMPILE(mglMaterialiv, face, pname, lists::copy(params, material_copy_count(pname)));
  material_int(face, pname, params);
}

MGLAPI void APIENTRY mglGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  GLfloat v[4];
  const int n = get_material(*ctx, face, pname, v);
  if (params)
    for (int i = 0; i < n; ++i) params[i] = v[i];
}
MGLAPI void APIENTRY mglGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  GLfloat v[4];
  const int n = get_material(*ctx, face, pname, v);
  if (params) to_ints(v, n, pname != GL_SHININESS && pname != GL_COLOR_INDEXES, params);
}

MGLAPI void APIENTRY mglColorMaterial(GLenum face, GLenum mode) {
  MGL_COMPILE(mglColorMaterial, face, mode);
  Context* ctx = api::context_changing(dirty::kLighting);
  if (!ctx) return;
  const unsigned faces = face_bits(face);
  const unsigned props = mode == GL_SHININESS || mode == GL_COLOR_INDEXES ? 0u : property_bits(mode);
  if (!faces || !props) return record_error(*ctx, GL_INVALID_ENUM);
  LightingState& ls = ctx->lighting;
  ls.color_material_face = face;
  ls.color_material_mode = mode;
  ls.color_material_mask = faces & props;
  if (ctx->enabled[GL_COLOR_MATERIAL]) track_color_material(ls, ctx->current.color);
}
