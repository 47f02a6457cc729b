// The invalid-call sweep (tests/reliability): shared by the generated cases
// (gen_error_calls.py) and the hand-written ones (error_sweep.cpp), both compiled twice,
// against miniGL's headers and Mesa's (mgl_add_scenes). Include after <GL/gl.h>.
//
// A case is one call made from a known state. Sweep::run logs, in order, the error the
// call leaves and whether the whole queryable state (snapshot()) is what it was before;
// the driver compares both logs entry by entry. A rejected call must change nothing
// (GL 1.5 § 2.5), so Mesa and miniGL must agree on both.
#pragma once

#include "../api/api_log.hpp"

#include <cstdint>
#include <string>
#include <vector>

#ifdef MGL_SCENE_SIDE
namespace mgl::reltest::MGL_SCENE_SIDE {

using apitest::Log;

struct NamedEnum {
  const char* name;
  GLenum value;
};

// Zeroed client memory every pointer argument points into: 1 MiB, so the sizes the
// cases pass never reach its end, and static, so pointers the GL keeps stay valid.
void* scratch();
// An array of pointers into scratch(), for the void** arguments.
void* scratch_pointers();

// An extension command of this side, by OSMesaGetProcAddress (libOSMesa exports only
// the core ones).
void* proc_address(const char* gl_name);
template <typename Fn>
Fn proc(const char* gl_name) {
  return reinterpret_cast<Fn>(proc_address(gl_name));
}

class Sweep {
 public:
  explicit Sweep(Log& log) : log_(log) {}
  // Runs `call` (between glBegin(GL_POINTS) and glEnd when `begin_end`), logs its error
  // and whether the state is unchanged, then returns the context to the sweep's base.
  void run(const char* label, bool begin_end, void (*call)());
  int cases() const { return cases_; }
  // While set, run() leaves the context as the case left it (a stack kept full, a
  // buffer kept mapped) instead of returning to the base.
  bool keep_state = false;
  Log& log() { return log_; }

 private:
  Log& log_;
  int cases_ = 0;
  std::vector<double> before_, after_;
};

// The whole queryable state as numbers (generated name tables, error_sweep.cpp).
void snapshot(std::vector<double>& out);
// The same, logged entry by entry (for the final comparison between the sides).
void log_snapshot(Log& log, const std::string& prefix);

// The tables gen_error_calls.py writes from gl.xml.
extern const NamedEnum kGetPNames[], kEnableCaps[], kLightParams[], kMaterialParams[];
void generated_cases(Sweep& s);
// Whether miniGL implements the command (the build's stubs.cpp); the hand-written cases
// of a stubbed command are skipped on both sides alike.
bool implemented(const char* gl_name);
int generated_case_count();

// The hand-written cases: stacks, object names, mapped buffers, lists.
void stack_cases(Sweep& s);
void object_cases(Sweep& s);

// Entry point of each side: a 32x32 RGBA context with depth and stencil, every case, the
// final state; false if no context could be made.
bool run_sweep(Log& log);

}  // namespace mgl::reltest::MGL_SCENE_SIDE
#endif  // MGL_SCENE_SIDE

#define MGL_RELTEST_DECLARE_SIDE(side) \
  namespace mgl::reltest::side {       \
  bool run_sweep(apitest::Log& log);   \
  }
