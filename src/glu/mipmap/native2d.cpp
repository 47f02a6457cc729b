#include "native2d.hpp"

#include "pixels.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace mgl::glu::mipmap {
namespace {

// float -> GLubyte as the x86-64 code libGLU runs converts (truncation, low bits).
GLubyte to_ubyte(float f) {
  const double x = f;
  if (!(x > -2147483649.0 && x < 2147483648.0)) return 0;
  return static_cast<GLubyte>(static_cast<std::uint32_t>(static_cast<std::int32_t>(x)));
}

// The per-type arithmetic of libGLU's halving and filter. Pointers are to bytes: the
// images are addressed by byte strides.
template <class U>
U load(const GLubyte* p) {
  U v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// C's conversions of out-of-range floats are undefined; these are x86-64's (a 32-bit
// truncation for types up to int, 64-bit for unsigned int), as libGLU's code runs.
template <class T>
T from_real(double x) {
  if constexpr (sizeof(T) == 4 && !std::is_signed_v<T>) {
    if (!(x > -9223372036854775808.0 && x < 9223372036854775808.0)) return 0;
    return static_cast<T>(static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
  } else {
    if (!(x > -2147483649.0 && x < 2147483648.0)) return static_cast<T>(static_cast<std::uint32_t>(INT32_MIN));
    return static_cast<T>(static_cast<std::uint32_t>(static_cast<std::int32_t>(x)));
  }
}

// The integer types whose halving is (a + b + c + d + 2) / 4 in int and whose filter
// result converts straight to the type.
template <class U, bool SeparateSwapColumns>
struct SmallIntOps {
  using T = U;
  static constexpr bool separate_swap_columns = SeparateSwapColumns;
  static float value(const GLubyte* p) { return static_cast<float>(load<U>(p)); }
  static T halve4(const GLubyte* a, const GLubyte* b, const GLubyte* c, const GLubyte* d) {
    return static_cast<T>((load<U>(a) + load<U>(b) + load<U>(c) + load<U>(d) + 2) / 4);
  }
  static T halve2(const GLubyte* a, const GLubyte* b, bool) { return static_cast<T>((load<U>(a) + load<U>(b)) / 2); }
  static T store(float v) { return from_real<T>(v); }
};
using ByteOps = SmallIntOps<GLbyte, false>;
using UshortOps = SmallIntOps<GLushort, false>;
using ShortOps = SmallIntOps<GLshort, true>;

struct UintOps {
  using T = GLuint;
  static constexpr bool separate_swap_columns = false;
  static float value(const GLubyte* p) { return static_cast<float>(load<GLuint>(p)); }
  static T halve4(const GLubyte* a, const GLubyte* b, const GLubyte* c, const GLubyte* d) {
    return from_real<T>((static_cast<double>(load<GLuint>(a)) + static_cast<double>(load<GLuint>(b)) +
                         static_cast<double>(load<GLuint>(c)) + static_cast<double>(load<GLuint>(d))) /
                            4 +
                        0.5);
  }
  static T halve2(const GLubyte* a, const GLubyte* b, bool) {
    return from_real<T>((static_cast<double>(load<GLuint>(a)) + static_cast<double>(load<GLuint>(b))) / 2.0);
  }
  // Clamped at UINT_MAX, as libGLU's filter does.
  static T store(float v) { return v >= static_cast<float>(UINT32_MAX) ? UINT32_MAX : from_real<T>(v); }
};

struct IntOps {
  using T = GLint;
  static constexpr bool separate_swap_columns = true;
  static float value(const GLubyte* p) { return static_cast<float>(load<GLint>(p)); }
  static T halve4(const GLubyte* a, const GLubyte* b, const GLubyte* c, const GLubyte* d) {
    const float sum = static_cast<float>(load<GLint>(a)) + static_cast<float>(load<GLint>(b)) +
                      static_cast<float>(load<GLint>(c)) + static_cast<float>(load<GLint>(d));
    return from_real<T>(sum / 4 + 0.5);
  }
  // libGLU's one-row and one-column halving reads the ints as unsigned.
  static T halve2(const GLubyte* a, const GLubyte* b, bool) {
    return from_real<T>((static_cast<float>(load<GLuint>(a)) + static_cast<float>(load<GLuint>(b))) / 2.0);
  }
  static T store(float v) { return from_real<T>(v); }
};

struct UbyteOps {
  using T = GLubyte;
  static constexpr bool separate_swap_columns = false;
  static GLubyte at(const GLubyte* p) { return *p; }
  static float value(const GLubyte* p) { return static_cast<float>(*p); }
  static T halve4(const GLubyte* a, const GLubyte* b, const GLubyte* c, const GLubyte* d) {
    return static_cast<T>((*a + *b + *c + *d + 2) / 4);
  }
  static T halve2(const GLubyte* a, const GLubyte* b, bool) { return static_cast<T>((*a + *b) / 2); }
  static T store(float v) { return to_ubyte(v); }
};

struct FloatOps {
  using T = GLfloat;
  static constexpr bool separate_swap_columns = true;
  static float at(const GLubyte* p) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  static float value(const GLubyte* p) { return at(p); }
  static T halve4(const GLubyte* a, const GLubyte* b, const GLubyte* c, const GLubyte* d) {
    return (at(a) + at(b) + at(c) + at(d)) / 4;
  }
  // With swap_bytes libGLU converts the assembled 32-bit integer to float by value (its
  // "swap" is no swap on a little-endian host): kept.
  static T halve2(const GLubyte* a, const GLubyte* b, bool swap) {
    float x, y;
    if (swap) {
      std::uint32_t u, v;
      std::memcpy(&u, a, 4);
      std::memcpy(&v, b, 4);
      x = static_cast<float>(u), y = static_cast<float>(v);
    } else {
      x = at(a), y = at(b);
    }
    return static_cast<float>((x + y) / 2.0);
  }
  static T store(float v) { return v; }
};

template <class Ops>
void halve_1d(GLint components, GLuint width, GLuint height, const GLubyte* in, typename Ops::T* out,
              GLint element_size, GLint ysize, GLint group_size, bool swap) {
  const GLint half_width = static_cast<GLint>(width / 2), half_height = static_cast<GLint>(height / 2);
  const GLubyte* src = in;
  typename Ops::T* dest = out;
  if (height == 1) {
    for (GLint j = 0; j < half_width; ++j) {
      for (GLint k = 0; k < components; ++k, src += element_size, ++dest)
        *dest = Ops::halve2(src, src + group_size, swap);
      src += group_size;
    }
  } else if (width == 1) {
    const GLint pad = ysize - static_cast<GLint>(width) * group_size;
    for (GLint j = 0; j < half_height; ++j) {
      for (GLint k = 0; k < components; ++k, src += element_size, ++dest)
        *dest = Ops::halve2(src, src + ysize, swap);
      src += pad;
      src += ysize;
    }
  }
}

template <class Ops>
void halve_image(GLint components, GLuint width, GLuint height, const GLubyte* in, typename Ops::T* out,
                 GLint element_size, GLint ysize, GLint group_size, bool swap) {
  if (width == 1 || height == 1)
    return halve_1d<Ops>(components, width, height, in, out, element_size, ysize, group_size, swap);
  const int new_width = static_cast<int>(width / 2), new_height = static_cast<int>(height / 2);
  const int pad = ysize - static_cast<int>(width) * group_size;
  typename Ops::T* s = out;
  const GLubyte* t = in;
  for (int i = 0; i < new_height; ++i) {
    for (int j = 0; j < new_width; ++j) {
      for (int k = 0; k < components; ++k, ++s, t += element_size)
        s[0] = Ops::halve4(t, t + group_size, t + ysize, t + ysize + group_size);
      t += group_size;
    }
    t += pad;
    t += ysize;
  }
}

template <class Ops>
void scale_internal(GLint components, GLint width_in, GLint height_in, const GLubyte* in, GLint width_out,
                    GLint height_out, typename Ops::T* out, GLint element_size, GLint ysize, GLint group_size,
                    bool swap) {
  if (width_in == width_out * 2 && height_in == height_out * 2)
    return halve_image<Ops>(components, static_cast<GLuint>(width_in), static_cast<GLuint>(height_in), in, out,
                            element_size, ysize, group_size, swap);
  const float convy = static_cast<float>(height_in) / static_cast<float>(height_out);
  const float convx = static_cast<float>(width_in) / static_cast<float>(width_out);
  const int convy_int = static_cast<int>(std::floor(convy));
  const float convy_float = convy - static_cast<float>(convy_int);
  const int convx_int = static_cast<int>(std::floor(convx));
  const float convx_float = convx - static_cast<float>(convx_int);
  const float area = convx * convy;
  // libGLU clamps the last row but not the last column: where the width needs no
  // scaling its right-hand column is the pixel after each row, weighted zero, which in
  // the last row lies past the image; and the edge columns' drift (below) walks past
  // it, at full weight, when the height shrinks more than twofold. Such a term is left
  // out, as scale_packed leaves it out; every read inside the image, the next row's
  // pixels included, is libGLU's.
  const GLubyte* const end = in + static_cast<long>(ysize) * (height_in - 1) + static_cast<long>(width_in) * group_size;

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
        if (p + group_size > end) return;
        const GLubyte* q = p;
        for (int k = 0; k < components; ++k, q += element_size) totals[k] += Ops::value(q) * weight;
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
          {
            if (right + element_size > end) {
              if (left + element_size <= end) totals[k] += Ops::value(left) * (1 - lowx_float);
              continue;
            }
            // libGLU's swapped-bytes paths for short, int and float add the two terms
            // one at a time.
            if (Ops::separate_swap_columns && swap) {
              totals[k] += Ops::value(left) * (1 - lowx_float);
              totals[k] += Ops::value(right) * highx_float;
            } else {
              totals[k] += Ops::value(left) * (1 - lowx_float) + Ops::value(right) * highx_float;
            }
          }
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
          for (int k = 0; k < components; ++k, q += element_size) totals[k] += Ops::value(q);
          temp += group_size;
        }
        temp0 += ysize;
      }
      const int outindex = (j + i * width_out) * components;
      for (int k = 0; k < components; ++k) out[outindex + k] = Ops::store(totals[k] / area);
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

// libGLU's packed-pixel halving (halveImagePackedPixel, halve1DimagePackedPixel): each
// pixel's fields extracted to floats, averaged in float, shoved back into a pixel.
// Rows are row_size bytes apart on input, unpadded on output.
void halve_packed(GLenum type, GLint width, GLint height, const GLubyte* in, GLubyte* out, GLint pixel_size,
                  GLint row_size) {
  const int n = packed_components(type);
  GLubyte* dest = out;
  auto average = [&](const GLubyte* const* pixels, int count) {
    float e[4][4], totals[4];
    for (int p = 0; p < count; ++p) extract_packed_pixel(type, pixels[p], e[p]);
    for (int c = 0; c < n; ++c) {
      totals[c] = 0;
      for (int p = 0; p < count; ++p) totals[c] += e[p][c];
      totals[c] /= static_cast<float>(count);
    }
    shove_packed_pixel(type, totals, dest);
    dest += pixel_size;
  };
  const GLubyte* src = in;
  if (width == 1 || height == 1) {
    const GLint step = height == 1 ? pixel_size : row_size;
    const GLint half = (height == 1 ? width : height) / 2;
    for (GLint j = 0; j < half; ++j, src += step + step) {
      const GLubyte* p[2] = {src, src + step};
      average(p, 2);
    }
    return;
  }
  const GLint pad = row_size - width * pixel_size;
  for (GLint i = 0; i < height / 2; ++i) {
    for (GLint j = 0; j < width / 2; ++j, src += pixel_size + pixel_size) {
      const GLubyte* p[4] = {src, src + pixel_size, src + row_size, src + row_size + pixel_size};
      average(p, 4);
    }
    src += pad;
    src += row_size;
  }
}

// libGLU's box filter for packed pixels (scaleInternalPackedPixel): the same walk as
// scale_internal below, a whole pixel at a time, without the native filters' clamp of
// the last row. Where that walk reaches past the image (the row or pixel after the
// last, with a weight of zero when the sizes divide evenly) libGLU reads memory
// beyond the image; here such a term is left out.
void scale_packed(GLenum type, GLint width_in, GLint height_in, const GLubyte* in, GLint width_out, GLint height_out,
                  GLubyte* out, GLint pixel_size, GLint row_size) {
  if (width_in == width_out * 2 && height_in == height_out * 2)
    return halve_packed(type, width_in, height_in, in, out, pixel_size, row_size);
  const int n = packed_components(type);
  const long end = static_cast<long>(row_size) * (height_in - 1) + static_cast<long>(width_in) * pixel_size;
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
    int lowx_int = 0, highx_int = convx_int;
    float lowx_float = 0, highx_float = convx_float;
    for (int j = 0; j < width_out; ++j) {
      float totals[4] = {0, 0, 0, 0};
      float e[4], f[4];
      auto read = [&](long offset, float c[4]) {
        if (offset + pixel_size > end) return false;
        extract_packed_pixel(type, in + offset, c);
        return true;
      };
      auto add = [&](long offset, float weight) {
        if (read(offset, e))
          for (int k = 0; k < n; ++k) totals[k] += e[k] * weight;
      };
      const long xindex = static_cast<long>(lowx_int) * pixel_size;
      if (highy_int > lowy_int && highx_int > lowx_int) {
        float y_percent = 1 - lowy_float;
        long temp = xindex + static_cast<long>(lowy_int) * row_size;
        add(temp, y_percent * (1 - lowx_float));
        long left = temp;
        for (int l = lowx_int + 1; l < highx_int; ++l) add(temp += pixel_size, y_percent);
        temp += pixel_size;
        long right = temp;
        add(temp, y_percent * highx_float);
        y_percent = highy_float;
        temp = xindex + static_cast<long>(highy_int) * row_size;
        add(temp, y_percent * (1 - lowx_float));
        for (int l = lowx_int + 1; l < highx_int; ++l) add(temp += pixel_size, y_percent);
        temp += pixel_size;
        add(temp, y_percent * highx_float);
        for (int m = lowy_int + 1; m < highy_int; ++m) {
          left += row_size;
          right += row_size;
          const bool have_left = read(left, e), have_right = read(right, f);
          for (int k = 0; k < n; ++k)
            totals[k] += (have_left ? e[k] : 0.0f) * (1 - lowx_float) + (have_right ? f[k] : 0.0f) * highx_float;
        }
      } else if (highy_int > lowy_int) {
        const float x_percent = highx_float - lowx_float;
        long temp = xindex + static_cast<long>(lowy_int) * row_size;
        add(temp, (1 - lowy_float) * x_percent);
        for (int m = lowy_int + 1; m < highy_int; ++m) add(temp += row_size, x_percent);
        temp += row_size;
        add(temp, x_percent * highy_float);
      } else if (highx_int > lowx_int) {
        const float y_percent = highy_float - lowy_float;
        long temp = xindex + static_cast<long>(lowy_int) * row_size;
        add(temp, (1 - lowx_float) * y_percent);
        for (int l = lowx_int + 1; l < highx_int; ++l) add(temp += pixel_size, y_percent);
        temp += pixel_size;
        add(temp, y_percent * highx_float);
      } else {
        add(xindex + static_cast<long>(lowy_int) * row_size,
            (highy_float - lowy_float) * (highx_float - lowx_float));
      }
      long temp0 = xindex + pixel_size + static_cast<long>(lowy_int + 1) * row_size;
      for (int m = lowy_int + 1; m < highy_int; ++m, temp0 += row_size) {
        long temp = temp0;
        for (int l = lowx_int + 1; l < highx_int; ++l, temp += pixel_size)
          if (read(temp, e))
            for (int k = 0; k < n; ++k) totals[k] += e[k];
      }
      float shove[4];
      for (int k = 0; k < n; ++k) shove[k] = totals[k] / area;
      shove_packed_pixel(type, shove, out + static_cast<long>(j + i * width_out) * pixel_size);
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

}  // namespace

void halve_native_image(GLenum type, GLint components, GLuint width, GLuint height, const GLubyte* in, void* out,
                        GLint element_size, GLint ysize, GLint group_size, bool swap) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return halve_image<UbyteOps>(components, width, height, in, static_cast<GLubyte*>(out), element_size, ysize,
                                   group_size, swap);
    case GL_BYTE:
      return halve_image<ByteOps>(components, width, height, in, static_cast<GLbyte*>(out), element_size, ysize,
                                  group_size, swap);
    case GL_UNSIGNED_SHORT:
      return halve_image<UshortOps>(components, width, height, in, static_cast<GLushort*>(out), element_size, ysize,
                                    group_size, swap);
    case GL_SHORT:
      return halve_image<ShortOps>(components, width, height, in, static_cast<GLshort*>(out), element_size, ysize,
                                   group_size, swap);
    case GL_UNSIGNED_INT:
      return halve_image<UintOps>(components, width, height, in, static_cast<GLuint*>(out), element_size, ysize,
                                  group_size, swap);
    case GL_INT:
      return halve_image<IntOps>(components, width, height, in, static_cast<GLint*>(out), element_size, ysize,
                                 group_size, swap);
    case GL_FLOAT:
      return halve_image<FloatOps>(components, width, height, in, static_cast<GLfloat*>(out), element_size, ysize,
                                   group_size, swap);
    default:
      // libGLU's packed "swapped" reads are no swap on a little-endian host.
      if (packed_components(type))
        halve_packed(type, static_cast<GLint>(width), static_cast<GLint>(height), in, static_cast<GLubyte*>(out),
                     group_size, ysize);
      return;
  }
}

void scale_native_image(GLenum type, GLint components, GLint width_in, GLint height_in, const GLubyte* in,
                        GLint width_out, GLint height_out, void* out, GLint element_size, GLint ysize,
                        GLint group_size, bool swap) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return scale_internal<UbyteOps>(components, width_in, height_in, in, width_out, height_out,
                                      static_cast<GLubyte*>(out), element_size, ysize, group_size, swap);
    case GL_BYTE:
      return scale_internal<ByteOps>(components, width_in, height_in, in, width_out, height_out,
                                     static_cast<GLbyte*>(out), element_size, ysize, group_size, swap);
    case GL_UNSIGNED_SHORT:
      return scale_internal<UshortOps>(components, width_in, height_in, in, width_out, height_out,
                                       static_cast<GLushort*>(out), element_size, ysize, group_size, swap);
    case GL_SHORT:
      return scale_internal<ShortOps>(components, width_in, height_in, in, width_out, height_out,
                                      static_cast<GLshort*>(out), element_size, ysize, group_size, swap);
    case GL_UNSIGNED_INT:
      return scale_internal<UintOps>(components, width_in, height_in, in, width_out, height_out,
                                     static_cast<GLuint*>(out), element_size, ysize, group_size, swap);
    case GL_INT:
      return scale_internal<IntOps>(components, width_in, height_in, in, width_out, height_out,
                                    static_cast<GLint*>(out), element_size, ysize, group_size, swap);
    case GL_FLOAT:
      return scale_internal<FloatOps>(components, width_in, height_in, in, width_out, height_out,
                                      static_cast<GLfloat*>(out), element_size, ysize, group_size, swap);
    default:
      if (packed_components(type))
        scale_packed(type, width_in, height_in, in, width_out, height_out, static_cast<GLubyte*>(out), group_size,
                     ysize);
      return;
  }
}

}  // namespace mgl::glu::mipmap
