// Conversion of integer vertex attributes to float (GL 1.5 § 2.13 and table 2.9), shared
// by glColor, glSecondaryColor, glNormal, the integer forms of glLight, glLightModel and
// glMaterial, and the vertex-array fetch, so that arrays and commands give the same bits.
#pragma once

#include <GL/gl.h>

#include <limits>
#include <type_traits>

namespace mgl {

// Table 2.9 (colours and normals): unsigned c / (2^n - 1), signed (2c + 1) / (2^n - 1).
// Computed in double, then rounded once to float.
template <typename T>
GLfloat color_component(T c) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<GLfloat>(c);
  } else {
    constexpr double max = static_cast<double>(std::numeric_limits<std::make_unsigned_t<T>>::max());
    if constexpr (std::is_signed_v<T>)
      return static_cast<GLfloat>((2.0 * static_cast<double>(c) + 1.0) / max);
    else
      return static_cast<GLfloat>(static_cast<double>(c) / max);
  }
}

}  // namespace mgl
