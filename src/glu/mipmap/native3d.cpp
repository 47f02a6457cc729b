#include "native3d.hpp"

#include "native2d.hpp"
#include "pixels.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace mgl::glu::mipmap {
namespace {

template <class U>
U load(const GLubyte* p) {
  U v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// libGLU's extract<Type> and shove<Type>: an element as a double, and a double
// truncated back to the type. Its "swapped" reads are no swap on a little-endian host,
// except that the float one converts the assembled 32-bit integer to float by value.
template <class T>
struct Element {
  static double extract(const GLubyte* p, bool) { return static_cast<double>(load<T>(p)); }
  static T shove(double v) { return static_cast<T>(v); }
};
template <>
struct Element<GLfloat> {
  static double extract(const GLubyte* p, bool swap) {
    return swap ? static_cast<double>(static_cast<float>(load<std::uint32_t>(p))) : load<float>(p);
  }
  static GLfloat shove(double v) { return static_cast<GLfloat>(v); }
};

// Where libGLU's walk from one pair of images to the next goes past two images (rows
// with padding make it skip the padding twice), it reads beyond the image; the walk
// here then goes to the next pair itself. Everywhere else the two agree.
long next_pair(long libglu, long pair, long image_size) { return std::min(libglu, pair + 2 * image_size); }

// halveImage3D and halveImageSlice.
template <class T>
void halve_3d(GLint components, GLint width, GLint height, GLint depth, const GLubyte* in, T* out, GLint es,
              GLint gs, GLint rs, GLint is, bool swap) {
  using E = Element<T>;
  const GLint half_width = width / 2, half_height = height / 2, half_depth = depth / 2;
  const long row_pad = rs - static_cast<long>(width) * gs;
  const long image_pad = is - static_cast<long>(width) * height * gs;
  auto average = [&](long src, const long* offsets, int count) {
    double totals = 0.0;
    for (int k = 0; k < count; ++k) totals += E::extract(in + src + offsets[k], swap);
    totals /= static_cast<double>(count);
    *out++ = E::shove(totals);
  };
  long src = 0;
  if (width == 1 && height == 1) {  // a column of pixels
    const long offsets[2] = {0, is};
    for (GLint i = 0; i < half_depth; ++i) {
      for (GLint c = 0; c < components; ++c, src += es) average(src, offsets, 2);
      src += rs;
    }
  } else if (height == 1) {  // a horizontal slice
    const long offsets[4] = {0, gs, is, is + gs};
    for (GLint i = 0; i < half_depth; ++i) {
      for (GLint j = 0; j < half_width; ++j) {
        for (GLint c = 0; c < components; ++c, src += es) average(src, offsets, 4);
        src += gs;
      }
      src += row_pad;
      src += rs;
    }
  } else if (width == 1) {  // a vertical slice
    const long offsets[4] = {0, rs, is, is + rs};
    long pair = 0;
    for (GLint i = 0; i < half_depth; ++i) {
      src = pair;
      for (GLint j = 0; j < half_height; ++j) {
        for (GLint c = 0; c < components; ++c, src += es) average(src, offsets, 4);
        src += row_pad;
        src += rs;
      }
      pair = next_pair(src + image_pad + is, pair, is);
    }
  } else {
    const long offsets[8] = {0, gs, rs, rs + gs, is, gs + is, rs + is, rs + gs + is};
    long pair = 0;
    for (GLint d = 0; d < half_depth; ++d) {
      src = pair;
      for (GLint i = 0; i < half_height; ++i) {
        for (GLint j = 0; j < half_width; ++j) {
          for (GLint c = 0; c < components; ++c, src += es) average(src, offsets, 8);
          src += gs;
        }
        src += row_pad;
        src += rs;
      }
      pair = next_pair(src + image_pad + is, pair, is);
    }
  }
}

// halveImagePackedPixel3D and halveImagePackedPixelSlice: the fields of each pixel
// averaged in float. libGLU's one-row and one-column slices step two images per
// output pixel without moving along the row or column, so beyond the first output
// pixel of each pair of images they read other images (past the volume once there is
// more than one pixel per pair): here they walk the row or column, which is libGLU's
// walk wherever that stays within the volume's first pixel pairs (width or height 2).
void halve_packed_3d(GLenum type, GLint width, GLint height, GLint depth, const GLubyte* in, GLubyte* out, GLint ps,
                     GLint rs, GLint is) {
  const int n = packed_components(type);
  GLubyte* dest = out;
  auto average = [&](long src, const long* offsets, int count) {
    float e[8][4], totals[4];
    for (int p = 0; p < count; ++p) extract_packed_pixel(type, in + src + offsets[p], e[p]);
    for (int c = 0; c < n; ++c) {
      totals[c] = 0;
      for (int p = 0; p < count; ++p) totals[c] += e[p][c];
      totals[c] /= static_cast<float>(count);
    }
    shove_packed_pixel(type, totals, dest);
    dest += ps;
  };
  const GLint half_width = width / 2, half_height = height / 2, half_depth = depth / 2;
  if (width == 1 && height == 1) {
    const long offsets[2] = {0, is};
    for (GLint i = 0; i < half_depth; ++i) average(2L * i * is, offsets, 2);
  } else if (height == 1) {
    const long offsets[4] = {0, ps, is, is + ps};
    for (GLint i = 0; i < half_depth; ++i)
      for (GLint j = 0; j < half_width; ++j) average(2L * i * is + 2L * j * ps, offsets, 4);
  } else if (width == 1) {
    const long offsets[4] = {0, rs, is, is + rs};
    for (GLint i = 0; i < half_depth; ++i)
      for (GLint j = 0; j < half_height; ++j) average(2L * i * is + 2L * j * rs, offsets, 4);
  } else {
    const long offsets[8] = {0, ps, rs, rs + ps, is, ps + is, rs + is, rs + ps + is};
    const long pad = rs - static_cast<long>(width) * ps;
    long pair = 0;
    for (GLint d = 0; d < half_depth; ++d) {
      long src = pair;
      for (GLint i = 0; i < half_height; ++i) {
        for (GLint j = 0; j < half_width; ++j, src += 2L * ps) average(src, offsets, 8);
        src += pad;
        src += rs;
      }
      pair = next_pair(src + is, pair, is);
    }
  }
}

}  // namespace

void halve_image_3d(GLenum type, GLint components, GLint width, GLint height, GLint depth, const GLubyte* in,
                    void* out, GLint element_size, GLint group_size, GLint row_size, GLint image_size, bool swap) {
  if (depth == 1)
    return halve_native_image(type, components, static_cast<GLuint>(width), static_cast<GLuint>(height), in, out,
                              element_size, row_size, group_size, swap);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return halve_3d(components, width, height, depth, in, static_cast<GLubyte*>(out), element_size, group_size,
                      row_size, image_size, swap);
    case GL_BYTE:
      return halve_3d(components, width, height, depth, in, static_cast<GLbyte*>(out), element_size, group_size,
                      row_size, image_size, swap);
    case GL_UNSIGNED_SHORT:
      return halve_3d(components, width, height, depth, in, static_cast<GLushort*>(out), element_size, group_size,
                      row_size, image_size, swap);
    case GL_SHORT:
      return halve_3d(components, width, height, depth, in, static_cast<GLshort*>(out), element_size, group_size,
                      row_size, image_size, swap);
    case GL_UNSIGNED_INT:
      return halve_3d(components, width, height, depth, in, static_cast<GLuint*>(out), element_size, group_size,
                      row_size, image_size, swap);
    case GL_INT:
      return halve_3d(components, width, height, depth, in, static_cast<GLint*>(out), element_size, group_size,
                      row_size, image_size, swap);
    case GL_FLOAT:
      return halve_3d(components, width, height, depth, in, static_cast<GLfloat*>(out), element_size, group_size,
                      row_size, image_size, swap);
    default:
      if (packed_components(type))
        halve_packed_3d(type, width, height, depth, in, static_cast<GLubyte*>(out), group_size, row_size,
                        image_size);
      return;
  }
}

}  // namespace mgl::glu::mipmap
