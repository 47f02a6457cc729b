// Colour component conversion of GL 1.5 table 2.9, shared by glColor,
// glSecondaryColor and the integer forms of glLight, glLightModel and glMaterial.
#pragma once

#include <GL/gl.h>

#include <limits>
#include <type_traits>

namespace mgl::api {

// Unsigned c / (2^n - 1), signed (2c + 1) / (2^n - 1); floating-point values as given.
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

}  // namespace mgl::api
