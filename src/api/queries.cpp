// Occlusion queries (GL 1.5 § 4.1.7, § 6.1.12): glGenQueries, glDeleteQueries,
// glIsQuery, glBeginQuery/glEndQuery with GL_SAMPLES_PASSED, glGetQueryiv and
// glGetQueryObject{i,ui}v, with Mesa's errors (main/queryobj.c, compatibility profile):
// glBeginQuery creates a name glGenQueries never returned; a name is a query for
// glIsQuery only once it has been begun; results beyond the type's range are clamped.
//
// Counting is the back end's (state/query_state.hpp). A result is final once the draws
// made while the query was active have run: glGetQueryObject flushes the bins then (the
// only wait miniGL has; llvmpipe's is its fence), so GL_QUERY_RESULT_AVAILABLE answers
// GL_TRUE and glGetQueryObject never sees a partial count.
#include "api/entry.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "util/names.hpp"

#include <algorithm>
#include <limits>

using namespace mgl;

namespace {

// Names of later GL versions Mesa answers for any query object.
constexpr GLenum kQueryTarget = 0x82EA;         // GL_QUERY_TARGET (GL 4.5)
constexpr GLenum kQueryResultNoWait = 0x9194;   // GL_QUERY_RESULT_NO_WAIT (GL 4.4)

QueryObject* lookup(Context& ctx, GLuint name) {
  const auto it = ctx.queries.objects.find(name);
  return it == ctx.queries.objects.end() ? nullptr : &it->second;
}

// The draws that may still add to `q`'s counter run before it is reset or freed.
void settle(Context& ctx, QueryObject& q) {
  if (q.pending && ctx.bins.pending()) api::flush(ctx);
  q.pending = false;
}

void end(Context& ctx, QueryObject& q) {
  q.active = false;
  q.pending = true;
  ctx.queries.samples_passed = 0;
  ctx.queries.counter = nullptr;
}

template <typename T>
void get_query_object(GLuint id, GLenum pname, T* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  QueryObject* q = id ? lookup(*ctx, id) : nullptr;
  if (!q || q->active || !q->ever_bound) return record_error(*ctx, GL_INVALID_OPERATION);
  std::uint64_t value = 0;
  switch (pname) {
    case GL_QUERY_RESULT:
    case kQueryResultNoWait:
      settle(*ctx, *q);
      value = q->samples->load(std::memory_order_relaxed);
      break;
    case GL_QUERY_RESULT_AVAILABLE:
      settle(*ctx, *q);
      value = GL_TRUE;
      break;
    case kQueryTarget: value = GL_SAMPLES_PASSED; break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  if (params) *params = static_cast<T>(std::min<std::uint64_t>(value, std::numeric_limits<T>::max()));
}

}  // namespace

MGLAPI void APIENTRY mglGenQueries(GLsizei n, GLuint* ids) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  QueryState& qs = ctx->queries;
  if (n == 0) return;
  const GLuint first = free_name_block(qs.max_name, GLuint(n), [&](GLuint k) { return qs.objects.count(k) != 0; });
  if (first == 0) return record_error(*ctx, GL_OUT_OF_MEMORY);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = first + GLuint(i);
    qs.objects.try_emplace(name);
    if (ids) ids[i] = name;
  }
  qs.max_name = std::max(qs.max_name, first + GLuint(n - 1));
}

MGLAPI void APIENTRY mglDeleteQueries(GLsizei n, const GLuint* ids) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (n < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (!ids) return;
  for (GLsizei i = 0; i < n; ++i) {
    const auto it = ids[i] ? ctx->queries.objects.find(ids[i]) : ctx->queries.objects.end();
    if (it == ctx->queries.objects.end()) continue;
    // An active query ends as it is deleted (Mesa).
    if (it->second.active) end(*ctx, it->second);
    settle(*ctx, it->second);
    ctx->queries.objects.erase(it);
  }
}

MGLAPI GLboolean APIENTRY mglIsQuery(GLuint id) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx || id == 0) return GL_FALSE;
  const QueryObject* q = lookup(*ctx, id);
  return q && q->ever_bound ? GL_TRUE : GL_FALSE;
}

MGLAPI void APIENTRY mglBeginQuery(GLenum target, GLuint id) {
  MGL_COMPILE(mglBeginQuery, target, id);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (target != GL_SAMPLES_PASSED) return record_error(*ctx, GL_INVALID_ENUM);
  QueryState& qs = ctx->queries;
  if (qs.samples_passed != 0 || id == 0) return record_error(*ctx, GL_INVALID_OPERATION);
  auto [it, created] = qs.objects.try_emplace(id);
  if (created) qs.max_name = std::max(qs.max_name, id);
  QueryObject& q = it->second;
  if (q.active) return record_error(*ctx, GL_INVALID_OPERATION);
  settle(*ctx, q);  // draws of the object's last query still add to its counter
  q.samples->store(0, std::memory_order_relaxed);
  q.active = true;
  q.ever_bound = true;
  qs.samples_passed = id;
  qs.counter = q.samples.get();
}

MGLAPI void APIENTRY mglEndQuery(GLenum target) {
  MGL_COMPILE(mglEndQuery, target);
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  if (target != GL_SAMPLES_PASSED) return record_error(*ctx, GL_INVALID_ENUM);
  QueryObject* q = ctx->queries.samples_passed ? lookup(*ctx, ctx->queries.samples_passed) : nullptr;
  if (!q || !q->active) return record_error(*ctx, GL_INVALID_OPERATION);
  end(*ctx, *q);
}

MGLAPI void APIENTRY mglGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  if (target != GL_SAMPLES_PASSED) return record_error(*ctx, GL_INVALID_ENUM);
  GLint value = 0;
  switch (pname) {
    case GL_QUERY_COUNTER_BITS: value = 64; break;  // Mesa's figure for llvmpipe's 64-bit counters
    case GL_CURRENT_QUERY: value = static_cast<GLint>(ctx->queries.samples_passed); break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  if (params) *params = value;
}

MGLAPI void APIENTRY mglGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  get_query_object(id, pname, params);
}

MGLAPI void APIENTRY mglGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  get_query_object(id, pname, params);
}
