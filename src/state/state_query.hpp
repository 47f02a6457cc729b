// The glGet machinery (GL 1.5 § 6.1.1-6.1.2): query_state fills a StateValue with a
// state variable's values and their kind; StateValue::as converts them to the type of
// the glGet*v that asked, by the specification's conversion rules.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace mgl {

struct Context;

// GL_EXTENSIONS: generated with the stubs (tools/gen/gen_gl.py), since it lists the
// extensions whose commands are implemented.
extern const char* const kExtensionString;

struct StateValue {
  enum class Kind {
    Boolean,
    Integer,     // integers and enums
    Float,       // floats converted to integers by rounding
    Normalized,  // colours, normals, depth values: [-1, 1] maps onto the integer range
  };
  Kind kind = Kind::Integer;
  int count = 0;
  double v[16] = {};

  void push(double x) {
    if (count < 16) v[count++] = x;
  }

  template <typename T>
  T as(int i) const {
    const double x = v[i];
    if constexpr (std::is_same_v<T, GLboolean>) {
      return x != 0.0 ? GL_TRUE : GL_FALSE;
    } else if constexpr (std::is_same_v<T, GLint>) {
      if (kind == Kind::Normalized) {
        // (2^32 - 1) c - 1) / 2, as § 6.1.2 gives for normalized values.
        const double r = (4294967295.0 * x - 1.0) / 2.0;
        if (!(r == r)) return 0;  // a NaN colour (a NaN material, say) converts to 0, not UB
        return static_cast<GLint>(std::clamp(r, -2147483648.0, 2147483647.0));
      }
      if (kind == Kind::Float) {
        const double r = std::round(x);  // halves away from zero, as Mesa's IROUND
        if (!(r == r)) return 0;
        return static_cast<GLint>(std::clamp(r, -2147483648.0, 2147483647.0));
      }
      if (!(x == x)) return 0;
      return static_cast<GLint>(static_cast<long long>(std::clamp(x, -9.2e18, 9.2e18)));
    } else {
      return static_cast<T>(x);
    }
  }
};

// Fills `out` for `pname`; false when pname names no state variable (GL_INVALID_ENUM).
bool query_state(Context& ctx, GLenum pname, StateValue& out);

// The texture part of it (state/texture_state.cpp): the active unit's enables and
// bindings, the texture limits.
bool query_texture_state(const Context& ctx, GLenum pname, StateValue& out);

}  // namespace mgl
