// Texture objects and units (GL 1.5 § 3.8.12, § 2.7): glGenTextures, glBindTexture,
// glDeleteTextures, glIsTexture, glPrioritizeTextures, glAreTexturesResident and
// glActiveTexture. Errors and name allocation as Mesa's texobj.c: names come after the
// highest ever used; an object exists from glGenTextures on, but is a texture for
// glIsTexture only once bound, when its target is fixed.
#include "api/entry.hpp"
#include "pipeline/validate.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "state/texture_state.hpp"
#include "util/clamp.hpp"
#include "util/names.hpp"

#include <algorithm>

using namespace mgl;

namespace {

std::size_t count_of(GLsizei n) { return n > 0 ? std::size_t(n) : 0; }

}  // namespace

MGLAPI void APIENTRY mglGenTextures(GLsizei n, GLuint* textures) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!textures) return;
  release_images(*ctx);
  TextureState& s = ctx->texture;
  if (n == 0) return;
  const GLuint first = free_name_block(s.max_name, GLuint(n), [&](GLuint k) { return s.objects.count(k) != 0; });
  // No run of n unused names: GL_OUT_OF_MEMORY, none generated.
  if (first == 0) return record_error(*ctx, GL_OUT_OF_MEMORY);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = first + GLuint(i);
    s.objects[name] = std::make_shared<TextureObject>(name);
    textures[i] = name;
  }
  s.max_name = std::max(s.max_name, first + GLuint(n - 1));
}

MGLAPI void APIENTRY mglBindTexture(GLenum target, GLuint texture) {
  MGL_COMPILE(mglBindTexture, target, texture);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = texture_target(target);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  TextureState& s = ctx->texture;
  std::shared_ptr<TextureObject> object;
  if (texture == 0) {
    object = s.defaults[std::size_t(*t)];
  } else {
    std::shared_ptr<TextureObject>& slot = s.objects[texture];
    if (!slot) {
      // An unused name: glBindTexture creates the object (§ 3.8.12).
      slot = std::make_shared<TextureObject>(texture);
      s.max_name = std::max(s.max_name, texture);
    }
    if (slot->target && *slot->target != *t) return record_error(*ctx, GL_INVALID_OPERATION);
    if (!slot->target) {
      slot->target = *t;
      // § 3.8.12: a cube map's initial wrap and filters are those of any other target.
    }
    object = slot;
  }
  s.unit().bound[std::size_t(*t)] = std::move(object);
}

MGLAPI void APIENTRY mglDeleteTextures(GLsizei n, const GLuint* textures) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!textures) return;
  TextureState& s = ctx->texture;
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = textures[i];
    if (name == 0) continue;
    const auto it = s.objects.find(name);
    if (it == s.objects.end()) continue;
    // Units that have it bound revert to the default object of its target (§ 3.8.12).
    // Attribute frames and draws in flight keep their own references.
    for (TextureUnit& u : s.units)
      for (int t = 0; t < kTextureTargets; ++t)
        if (u.bound[std::size_t(t)] == it->second) u.bound[std::size_t(t)] = s.defaults[std::size_t(t)];
    s.objects.erase(it);
  }
}

MGLAPI GLboolean APIENTRY mglIsTexture(GLuint texture) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || texture == 0) return GL_FALSE;
  const auto it = ctx->texture.objects.find(texture);
  return it != ctx->texture.objects.end() && it->second && it->second->target ? GL_TRUE : GL_FALSE;
}

MGLAPI void APIENTRY mglPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  MGL_COMPILE(mglPrioritizeTextures, n, lists::copy(textures, count_of(n)), lists::copy(priorities, count_of(n)));
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!textures || !priorities) return;
  for (GLsizei i = 0; i < n; ++i) {
    if (textures[i] == 0) continue;
    const auto it = ctx->texture.objects.find(textures[i]);
    if (it != ctx->texture.objects.end()) it->second->params.priority = clamp_unit(priorities[i]);
  }
}

// Every texture is resident: true, `residences` untouched (§ 3.8.13 fills it only when
// some texture is not). Names that are 0 or unused are GL_INVALID_VALUE, as Mesa's.
MGLAPI GLboolean APIENTRY mglAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return GL_FALSE;
  if (n < 0) {
    record_error(*ctx, GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (!textures || !residences) return GL_FALSE;
  for (GLsizei i = 0; i < n; ++i) {
    if (textures[i] == 0 || !ctx->texture.objects.contains(textures[i])) {
      record_error(*ctx, GL_INVALID_VALUE);
      return GL_FALSE;
    }
  }
  return GL_TRUE;
}

MGLAPI void APIENTRY mglActiveTexture(GLenum texture) {
  MGL_COMPILE(mglActiveTexture, texture);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  // GL 1.5 § 2.7: TEXTUREi for i below MAX_TEXTURE_UNITS. (Mesa accepts up to its 192
  // combined image units, which have no fixed-function state.)
  const GLuint unit = texture - GL_TEXTURE0;
  if (unit >= GLuint(kMaxTextureUnits)) return record_error(*ctx, GL_INVALID_ENUM);
  ctx->texture.active = unit;
}
