#include "ubyte2d.hpp"

#include <cmath>
#include <cstdint>

namespace mgl::glu::mipmap {
namespace {

GLubyte at(const GLubyte* p) { return *p; }

// float -> GLubyte as the x86-64 code libGLU runs converts (truncation, low bits).
GLubyte to_ubyte(float f) {
  const double x = f;
  if (!(x > -2147483649.0 && x < 2147483648.0)) return 0;
  return static_cast<GLubyte>(static_cast<std::uint32_t>(static_cast<std::int32_t>(x)));
}

void halve_1d(GLint components, GLuint width, GLuint height, const GLubyte* in, GLubyte* out, GLint element_size,
              GLint ysize, GLint group_size) {
  const GLint half_width = static_cast<GLint>(width / 2), half_height = static_cast<GLint>(height / 2);
  const GLubyte* src = in;
  GLubyte* dest = out;
  if (height == 1) {
    for (GLint j = 0; j < half_width; ++j) {
      for (GLint k = 0; k < components; ++k, src += element_size, ++dest)
        *dest = static_cast<GLubyte>((at(src) + at(src + group_size)) / 2);
      src += group_size;
    }
  } else if (width == 1) {
    const GLint pad = ysize - static_cast<GLint>(width) * group_size;
    for (GLint j = 0; j < half_height; ++j) {
      for (GLint k = 0; k < components; ++k, src += element_size, ++dest)
        *dest = static_cast<GLubyte>((at(src) + at(src + ysize)) / 2);
      src += pad;
      src += ysize;
    }
  }
}

}  // namespace

void halve_image_ubyte(GLint components, GLuint width, GLuint height, const GLubyte* in, GLubyte* out,
                       GLint element_size, GLint ysize, GLint group_size) {
  if (width == 1 || height == 1) return halve_1d(components, width, height, in, out, element_size, ysize, group_size);
  const int new_width = static_cast<int>(width / 2), new_height = static_cast<int>(height / 2);
  const int pad = ysize - static_cast<int>(width) * group_size;
  GLubyte* s = out;
  const GLubyte* t = in;
  for (int i = 0; i < new_height; ++i) {
    for (int j = 0; j < new_width; ++j) {
      for (int k = 0; k < components; ++k, ++s, t += element_size)
        s[0] = static_cast<GLubyte>((at(t) + at(t + group_size) + at(t + ysize) + at(t + ysize + group_size) + 2) / 4);
      t += group_size;
    }
    t += pad;
    t += ysize;
  }
}

void scale_internal_ubyte(GLint components, GLint width_in, GLint height_in, const GLubyte* in, GLint width_out,
                          GLint height_out, GLubyte* out, GLint element_size, GLint ysize, GLint group_size) {
  if (width_in == width_out * 2 && height_in == height_out * 2)
    return halve_image_ubyte(components, static_cast<GLuint>(width_in), static_cast<GLuint>(height_in), in, out,
                             element_size, ysize, group_size);
  const float convy = static_cast<float>(height_in) / static_cast<float>(height_out);
  const float convx = static_cast<float>(width_in) / static_cast<float>(width_out);
  const int convy_int = static_cast<int>(std::floor(convy));
  const float convy_float = convy - static_cast<float>(convy_int);
  const int convx_int = static_cast<int>(std::floor(convx));
  const float convx_float = convx - static_cast<float>(convx_int);
  const float area = convx * convy;

  int lowy_int = 0, highy_int = convy_int;
  float lowy_float = 0, highy_float = convy_float;
  for (int i = 0; i < height_out; ++i) {
    if (highy_int >= height_in) highy_int = height_in - 1;  // never read past the input
    int lowx_int = 0, highx_int = convx_int;
    float lowx_float = 0, highx_float = convx_float;
    for (int j = 0; j < width_out; ++j) {
      float totals[4] = {0, 0, 0, 0};
      const int xindex = lowx_int * group_size;
      auto add = [&](const GLubyte* p, float weight) {
        const GLubyte* q = p;
        for (int k = 0; k < components; ++k, q += element_size) totals[k] += static_cast<float>(at(q)) * weight;
      };
      if (highy_int > lowy_int && highx_int > lowx_int) {
        // First row.
        float y_percent = 1 - lowy_float;
        const GLubyte* temp = in + xindex + lowy_int * ysize;
        add(temp, y_percent * (1 - lowx_float));
        const GLubyte* left = temp;
        for (int l = lowx_int + 1; l < highx_int; ++l) {
          temp += group_size;
          add(temp, y_percent);
        }
        temp += group_size;
        const GLubyte* right = temp;
        add(temp, y_percent * highx_float);
        // Last row.
        y_percent = highy_float;
        temp = in + xindex + highy_int * ysize;
        add(temp, y_percent * (1 - lowx_float));
        for (int l = lowx_int + 1; l < highx_int; ++l) {
          temp += group_size;
          add(temp, y_percent);
        }
        temp += group_size;
        add(temp, y_percent * highx_float);
        // First and last columns. libGLU advances left and right by a component
        // per component and by a row per row, so they drift right by a group each
        // row: kept, the bytes must be libGLU's.
        for (int m = lowy_int + 1; m < highy_int; ++m) {
          left += ysize;
          right += ysize;
          for (int k = 0; k < components; ++k, left += element_size, right += element_size)
            totals[k] += static_cast<float>(at(left)) * (1 - lowx_float) + static_cast<float>(at(right)) * highx_float;
        }
      } else if (highy_int > lowy_int) {
        const float x_percent = highx_float - lowx_float;
        const GLubyte* temp = in + xindex + lowy_int * ysize;
        add(temp, (1 - lowy_float) * x_percent);
        for (int m = lowy_int + 1; m < highy_int; ++m) {
          temp += ysize;
          add(temp, x_percent);
        }
        temp += ysize;
        add(temp, x_percent * highy_float);
      } else if (highx_int > lowx_int) {
        const float y_percent = highy_float - lowy_float;
        const GLubyte* temp = in + xindex + lowy_int * ysize;
        add(temp, (1 - lowx_float) * y_percent);
        for (int l = lowx_int + 1; l < highx_int; ++l) {
          temp += group_size;
          add(temp, y_percent);
        }
        temp += group_size;
        add(temp, y_percent * highx_float);
      } else {
        add(in + xindex + lowy_int * ysize, (highy_float - lowy_float) * (highx_float - lowx_float));
      }
      // The body.
      const GLubyte* temp0 = in + xindex + group_size + (lowy_int + 1) * ysize;
      for (int m = lowy_int + 1; m < highy_int; ++m) {
        const GLubyte* temp = temp0;
        for (int l = lowx_int + 1; l < highx_int; ++l) {
          const GLubyte* q = temp;
          for (int k = 0; k < components; ++k, q += element_size) totals[k] += static_cast<float>(at(q));
          temp += group_size;
        }
        temp0 += ysize;
      }
      const int outindex = (j + i * width_out) * components;
      for (int k = 0; k < components; ++k) out[outindex + k] = to_ubyte(totals[k] / area);
      lowx_int = highx_int;
      lowx_float = highx_float;
      highx_int += convx_int;
      highx_float += convx_float;
      if (highx_float > 1) {
        highx_float -= 1.0f;
        ++highx_int;
      }
    }
    lowy_int = highy_int;
    lowy_float = highy_float;
    highy_int += convy_int;
    highy_float += convy_float;
    if (highy_float > 1) {
      highy_float -= 1.0f;
      ++highy_int;
    }
  }
}

}  // namespace mgl::glu::mipmap
