// gluScaleImage and the mipmap builders (GLU 1.3 §§ 3.1, 3.2), with libGLU's
// arithmetic (pixels.hpp), so that the images they hand to glTexImage are libGLU's
// byte for byte.
#include <GL/gl.h>
#include <GL/glu.h>

#include "pixels.hpp"
#include "native2d.hpp"
#include "native3d.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

namespace mm = mgl::glu::mipmap;

namespace {

GLint check_mipmap_args(GLenum format, GLenum type) {
  if (!mm::legal_format(format) || !mm::legal_type(type)) return GLU_INVALID_ENUM;
  if (format == GL_STENCIL_INDEX) return GLU_INVALID_ENUM;
  if (!mm::legal_format_for_packed(format, type)) return GLU_INVALID_OPERATION;
  return 0;
}

bool legal_levels(GLint user_level, GLint base_level, GLint max_level, GLint total_levels) {
  return !(base_level < 0 || base_level < user_level || max_level < base_level || total_levels < max_level);
}

// The largest power-of-two size not above the given one (libGLU's rounding) whose
// level 1 and below fit, asked of GL through the proxy texture; without one, the
// rounded size clamped to GL_MAX_TEXTURE_SIZE.
void closest_fit(GLenum target, GLint width, GLint height, GLint internal_format, GLenum format, GLenum type,
                 GLint* new_width, GLint* new_height) {
  const GLubyte* version = glGetString(GL_VERSION);
  if (version && std::strtod(reinterpret_cast<const char*>(version), nullptr) >= 1.1) {
    GLint w = mm::nearest_power(static_cast<GLuint>(width));
    GLint h = mm::nearest_power(static_cast<GLuint>(height));
    GLint proxy_width;
    bool fits = true;
    do {
      const GLint w1 = w > 1 ? w >> 1 : w;
      const GLint h1 = h > 1 ? h >> 1 : h;
      GLenum proxy;
      if (target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D) {
        proxy = GL_PROXY_TEXTURE_2D;
        glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format, type, nullptr);
      } else if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
        proxy = GL_PROXY_TEXTURE_CUBE_MAP;
        glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format, type, nullptr);
      } else {
        proxy = GL_PROXY_TEXTURE_1D;
        glTexImage1D(proxy, 1, internal_format, w1, 0, format, type, nullptr);
      }
      proxy_width = 0;
      glGetTexLevelParameteriv(proxy, 1, GL_TEXTURE_WIDTH, &proxy_width);
      if (proxy_width == 0) {
        if (w == 1 && h == 1) {
          fits = false;  // not even 1x1: ask for the maximum size instead
          break;
        }
        w = w1;
        h = h1;
      }
    } while (proxy_width == 0);
    if (fits) {
      *new_width = w;
      *new_height = h;
      return;
    }
  }
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  // The query fails between glBegin and glEnd (libGLU then reads an uninitialized size):
  // 1x1 still scales, where 0 would divide by zero.
  if (max_size < 1) max_size = 1;
  *new_width = mm::nearest_power(static_cast<GLuint>(width));
  if (*new_width > max_size) *new_width = max_size;
  *new_height = mm::nearest_power(static_cast<GLuint>(height));
  if (*new_height > max_size) *new_height = max_size;
}

// Unsigned shorts in a working image, computed without overflow; sizes whose bytes
// would not fit an int (libGLU's image_size) throw bad_alloc, reported as
// GLU_OUT_OF_MEMORY instead of wrapping to a small buffer.
std::size_t working_elements(GLint width, GLint height, GLenum format) {
  const unsigned long long n = static_cast<unsigned long long>(width < 1 ? 1 : width) *
                               static_cast<unsigned long long>(height < 1 ? 1 : height) *
                               static_cast<unsigned long long>(mm::elements_per_group(format, 0));
  if (n * 2 > 0x7fffffffULL) throw std::bad_alloc();
  return static_cast<std::size_t>(n) + 1;
}

void restore_unpack(const mm::PixelStore& ps) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, ps.unpack_alignment);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, ps.unpack_skip_rows);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, ps.unpack_skip_pixels);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, ps.unpack_row_length);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, ps.unpack_swap_bytes);
}

// The working-form path (unsigned shorts, GL_UNSIGNED_SHORT to GL): libGLU builds 1D
// mipmaps and bitmaps this way. Levels user_level.. are made, those in
// [base_level, max_level] are handed to GL.
GLint build_levels_ushort(bool two_d, GLenum target, GLint internal_format, GLint width, GLint height,
                          GLint width_pow2, GLint height_pow2, GLenum format, GLenum type, GLint user_level,
                          GLint base_level, GLint max_level, const void* data) {
  GLint new_width = width_pow2, new_height = height_pow2;
  GLint levels = mm::compute_log(static_cast<GLuint>(new_width));
  if (two_d) {
    const GLint l = mm::compute_log(static_cast<GLuint>(new_height));
    if (l > levels) levels = l;
  }
  levels += user_level;
  const mm::PixelStore ps = mm::retrieve_store_modes(false);
  std::vector<GLushort> image, other;
  try {
    image.resize(working_elements(width, height, format));
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  GLint image_width = width, image_height = height;
  mm::fill_image(ps, width, height, format, type, mm::is_index(format), data, image.data());
  // libGLU scales packed types here as if they had one component (elements_per_group
  // of the packed type), leaving the rest of each level uninitialized; the working
  // form holds the format's components, and all of them are scaled.
  const GLint components = mm::elements_per_group(format, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);  // fill_image has swapped already
  auto tex_image = [&](GLint level) {
    if (two_d)
      glTexImage2D(target, level, internal_format, image_width, image_height, 0, format, GL_UNSIGNED_SHORT,
                   image.data());
    else
      glTexImage1D(target, level, internal_format, image_width, 0, format, GL_UNSIGNED_SHORT, image.data());
  };
  for (GLint level = user_level; level <= levels; ++level) {
    const bool in_range = base_level <= level && level <= max_level;
    if (image_width != new_width || image_height != new_height) {
      try {
        if (other.empty())
          other.resize(working_elements(new_width, new_height, format));
      } catch (const std::bad_alloc&) {
        restore_unpack(ps);
        return GLU_OUT_OF_MEMORY;
      }
      mm::scale_internal(components, image_width, image_height, image.data(), new_width, new_height, other.data());
      image.swap(other);
      image_width = new_width;
      image_height = new_height;
    }
    if (in_range) tex_image(level);
    if (new_width > 1) new_width /= 2;
    if (two_d && new_height > 1) new_height /= 2;
  }
  restore_unpack(ps);
  return 0;
}

// gluBuild2DMipmapLevels for the seven basic types and the packed ones, libGLU's way: the user's image itself
// at the first level if it is already of the power-of-two size (else scaled to it
// by the box filter, in bytes), then each level halved from the one before, rows
// re-padded to the unpack alignment where halving unaligned them.
GLint build_2d_native(GLenum target, GLint internal_format, GLint width, GLint height, GLint width_pow2,
                      GLint height_pow2, GLenum format, GLenum type, GLint user_level, GLint base_level,
                      GLint max_level, const void* data) {
  GLint new_width = width_pow2, new_height = height_pow2;
  GLint levels = mm::compute_log(static_cast<GLuint>(new_width));
  if (const GLint l = mm::compute_log(static_cast<GLuint>(new_height)); l > levels) levels = l;
  levels += user_level;
  const mm::PixelStore ps = mm::retrieve_store_modes(false);
  const GLint components = mm::elements_per_group(format, type);
  const GLint groups_per_line = ps.unpack_row_length > 0 ? ps.unpack_row_length : width;
  const GLint element_size = static_cast<GLint>(mm::bytes_per_element(type));
  const GLint group_size = element_size * components;
  bool swap = element_size != 1 && ps.unpack_swap_bytes;
  GLint rowsize = groups_per_line * group_size;
  if (const GLint padding = rowsize % ps.unpack_alignment) rowsize += ps.unpack_alignment - padding;
  const GLubyte* users_image =
      static_cast<const GLubyte*>(data) + ps.unpack_skip_rows * rowsize + ps.unpack_skip_pixels * group_size;
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  auto in_range = [&](GLint level) { return base_level <= level && level <= max_level; };
  // Storage for a w x h image of the type (working_elements counts its components),
  // and a double more a row: libGLU hands its first level to GL unpadded, and GL reads
  // its rows at the unpack alignment, up to 7 bytes a row past the image.
  auto bytes_for = [&](GLint w, GLint h) {
    return working_elements(w, h, format) * static_cast<std::size_t>(element_size) / sizeof(double) + 1 +
           static_cast<std::size_t>(h < 1 ? 1 : h);
  };
  // Images of the user's type, in 8-byte-aligned storage.
  using Buffer = std::vector<double>;
  auto bytes_of = [](const Buffer& v) { return reinterpret_cast<const GLubyte*>(v.data()); };
  Buffer src, dst;
  GLint level = user_level;
  try {
    if (width == new_width && height == new_height) {
      if (in_range(level)) {
        glPixelStorei(GL_UNPACK_ROW_LENGTH, ps.unpack_row_length);
        glTexImage2D(target, level, internal_format, width, height, 0, format, type, users_image);
      }
      glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
      if (levels == 0) {
        restore_unpack(ps);
        return 0;
      }
      src.resize(bytes_for(new_width / 2, new_height / 2));
      mm::halve_native_image(type, components, static_cast<GLuint>(width), static_cast<GLuint>(height), users_image,
                             src.data(), element_size, rowsize, group_size, swap);
      new_width = width / 2 < 1 ? 1 : width / 2;
      new_height = height / 2 < 1 ? 1 : height / 2;
      rowsize = new_width * group_size;
      dst.resize(bytes_for(new_width / 2, new_height / 2));
      level = user_level + 1;
      swap = false;
    } else {
      src.resize(bytes_for(new_width, new_height));
      mm::scale_native_image(type, components, width, height, users_image, new_width, new_height, src.data(),
                             element_size, rowsize, group_size, swap);
      rowsize = new_width * group_size;
      if (levels != 0) dst.resize(bytes_for(new_width / 2, new_height / 2));
      swap = false;
    }
  } catch (const std::bad_alloc&) {
    restore_unpack(ps);
    return GLU_OUT_OF_MEMORY;
  }
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  // As libGLU: this level goes to GL at the user's unpack alignment, unpadded.
  if (in_range(level)) glTexImage2D(target, level, internal_format, new_width, new_height, 0, format, type, src.data());
  for (++level; level <= levels; ++level) {
    mm::halve_native_image(type, components, static_cast<GLuint>(new_width), static_cast<GLuint>(new_height),
                           bytes_of(src), dst.data(), element_size, rowsize, group_size, false);
    src.swap(dst);
    // libGLU halves the row size with the width, which is the level's own only while the
    // width is even: after an odd width above 1 (gluBuild2DMipmapLevels takes any size)
    // it reads the next level's rows at a stride that is not theirs, into the middle of
    // pixels and past the level's end (memory it never wrote). Here the stride is the
    // level's own, as the 3D builder's image stride is; every even width agrees.
    if (new_width > 1) new_width /= 2;
    rowsize = new_width * group_size;
    if (new_height > 1) new_height /= 2;
    const int row_pad = rowsize % ps.unpack_alignment;
    if (row_pad == 0) {
      if (in_range(level)) glTexImage2D(target, level, internal_format, new_width, new_height, 0, format, type, src.data());
    } else {
      const int padded = rowsize + ps.unpack_alignment - row_pad;
      std::vector<GLubyte> copy;
      try {
        copy.assign(static_cast<std::size_t>(padded) * static_cast<std::size_t>(new_height), 0);
      } catch (const std::bad_alloc&) {
        restore_unpack(ps);
        return GLU_OUT_OF_MEMORY;
      }
      for (int r = 0; r < new_height; ++r)
        std::memcpy(copy.data() + r * padded, bytes_of(src) + r * rowsize, static_cast<std::size_t>(rowsize));
      if (in_range(level)) glTexImage2D(target, level, internal_format, new_width, new_height, 0, format, type, copy.data());
    }
  }
  restore_unpack(ps);
  return 0;
}

// gluBuild2DMipmapLevels' core: the seven basic types and the packed-pixel types in
// their own type, as libGLU (native2d.cpp); bitmaps through the working form, as
// libGLU (which then ignores the level arguments).
GLint build_2d_core(GLenum target, GLint internal_format, GLint width, GLint height, GLint width_pow2,
                    GLint height_pow2, GLenum format, GLenum type, GLint user_level, GLint base_level, GLint max_level,
                    const void* data) {
  if (type == GL_BITMAP) {
    GLint w, h;
    closest_fit(target, width, height, internal_format, format, type, &w, &h);
    GLint levels = mm::compute_log(static_cast<GLuint>(w));
    if (const GLint l = mm::compute_log(static_cast<GLuint>(h)); l > levels) levels = l;
    return build_levels_ushort(true, target, internal_format, width, height, w, h, format, type, 0, 0, levels, data);
  }
  return build_2d_native(target, internal_format, width, height, width_pow2, height_pow2, format, type, user_level,
                         base_level, max_level, data);
}

}  // namespace

extern "C" {

GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                        GLenum format, GLenum type, GLint level, GLint base, GLint max,
                                        const void* data) {
  if (const GLint rc = check_mipmap_args(format, type)) return rc;
  if (width < 1 || height < 1) return GLU_INVALID_VALUE;
  GLint levels = mm::compute_log(static_cast<GLuint>(width));
  if (const GLint l = mm::compute_log(static_cast<GLuint>(height)); l > levels) levels = l;
  levels += level;
  if (!legal_levels(level, base, max, levels)) return GLU_INVALID_VALUE;
  if (!data) return GLU_INVALID_VALUE;
  return build_2d_core(target, internalFormat, width, height, width, height, format, type, level, base, max, data);
}

GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                   GLenum format, GLenum type, const void* data) {
  if (const GLint rc = check_mipmap_args(format, type)) return rc;
  if (width < 1 || height < 1) return GLU_INVALID_VALUE;
  if (!data) return GLU_INVALID_VALUE;
  GLint w, h;
  closest_fit(target, width, height, internalFormat, format, type, &w, &h);
  GLint levels = mm::compute_log(static_cast<GLuint>(w));
  if (const GLint l = mm::compute_log(static_cast<GLuint>(h)); l > levels) levels = l;
  return build_2d_core(target, internalFormat, width, height, w, h, format, type, 0, 0, levels, data);
}

GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void* dataIn,
                               GLsizei wOut, GLsizei hOut, GLenum typeOut, GLvoid* dataOut) {
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (!mm::legal_format(format) || !mm::legal_type(typeIn) || !mm::legal_type(typeOut)) return GLU_INVALID_ENUM;
  if (!mm::legal_format_for_packed(format, typeIn) || !mm::legal_format_for_packed(format, typeOut))
    return GLU_INVALID_OPERATION;
  if (!dataIn || !dataOut) return GLU_INVALID_VALUE;
  std::vector<GLushort> before, after;
  try {
    before.resize(working_elements(wIn, hIn, format));
    after.resize(working_elements(wOut, hOut, format));
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  const mm::PixelStore ps = mm::retrieve_store_modes(false);
  mm::fill_image(ps, wIn, hIn, format, typeIn, mm::is_index(format), dataIn, before.data());
  mm::scale_internal(mm::elements_per_group(format, 0), wIn, hIn, before.data(), wOut, hOut, after.data());
  mm::empty_image(ps, wOut, hOut, format, typeOut, mm::is_index(format), after.data(), dataOut);
  return 0;
}

GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format,
                                        GLenum type, GLint level, GLint base, GLint max, const void* data) {
  if (const GLint rc = check_mipmap_args(format, type)) return rc;
  if (width < 1) return GLU_INVALID_VALUE;
  const GLint levels = mm::compute_log(static_cast<GLuint>(width)) + level;
  if (!legal_levels(level, base, max, levels)) return GLU_INVALID_VALUE;
  if (!data) return GLU_INVALID_VALUE;
  return build_levels_ushort(false, target, internalFormat, width, 1, width, 1, format, type, level, base, max, data);
}

GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                                   const void* data) {
  if (const GLint rc = check_mipmap_args(format, type)) return rc;
  if (width < 1) return GLU_INVALID_VALUE;
  if (!data) return GLU_INVALID_VALUE;
  GLint w, unused;
  closest_fit(target, width, 1, internalFormat, format, type, &w, &unused);
  const GLint levels = mm::compute_log(static_cast<GLuint>(w));
  return build_levels_ushort(false, target, internalFormat, width, 1, w, 1, format, type, 0, 0, levels, data);
}

}  // extern "C"

// gluBuild3DMipmaps and gluBuild3DMipmapLevels, libGLU's way (gluBuild3DMipmapLevelsCore):
// the user's image itself at the first level if it is already of the size asked for,
// else scaled to it through the working form; then each level halved from the one
// before in the user's type (native3d.cpp).
namespace {

GLint check_3d(GLenum format, GLenum type, GLsizei width, GLsizei height, GLsizei depth) {
  if (const GLint rc = check_mipmap_args(format, type)) return rc;
  if (width < 1 || height < 1 || depth < 1) return GLU_INVALID_VALUE;
  if (type == GL_BITMAP) return GLU_INVALID_ENUM;
  return 0;
}

GLint levels_3d(GLint width, GLint height, GLint depth) {
  GLint levels = mm::compute_log(static_cast<GLuint>(width));
  if (const GLint l = mm::compute_log(static_cast<GLuint>(height)); l > levels) levels = l;
  if (const GLint l = mm::compute_log(static_cast<GLuint>(depth)); l > levels) levels = l;
  return levels;
}

// The largest power-of-two volume not above libGLU's rounding of the size whose level 1
// and below fit, asked of GL through the 3D proxy (libGLU asks whatever the GL
// version); 1x1x1 if nothing fits.
void closest_fit_3d(GLint width, GLint height, GLint depth, GLint internal_format, GLenum format, GLenum type,
                    GLint* new_width, GLint* new_height, GLint* new_depth) {
  GLint w = mm::nearest_power(static_cast<GLuint>(width));
  GLint h = mm::nearest_power(static_cast<GLuint>(height));
  GLint d = mm::nearest_power(static_cast<GLuint>(depth));
  GLint proxy_width;
  do {
    const GLint w1 = w > 1 ? w >> 1 : w, h1 = h > 1 ? h >> 1 : h, d1 = d > 1 ? d >> 1 : d;
    glTexImage3D(GL_PROXY_TEXTURE_3D, 1, internal_format, w1, h1, d1, 0, format, type, nullptr);
    proxy_width = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 1, GL_TEXTURE_WIDTH, &proxy_width);
    if (proxy_width == 0) {
      if (w == 1 && h == 1 && d == 1) {
        *new_width = *new_height = *new_depth = 1;
        return;
      }
      w = w1, h = h1, d = d1;
    }
  } while (proxy_width == 0);
  *new_width = w, *new_height = h, *new_depth = d;
}

void restore_unpack_3d(const mm::PixelStore& ps) {
  restore_unpack(ps);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, ps.unpack_skip_images);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, ps.unpack_image_height);
}

// Byte counts refused above libGLU's int arithmetic (GLU_OUT_OF_MEMORY).
long long checked(long long n) {
  if (n < 0 || n > 0x7fffffffLL) throw std::bad_alloc();
  return n;
}

long long padded_row(long long groups, long long group_size, long long alignment) {
  long long row = groups * group_size;
  if (const long long padding = row % alignment) row += alignment - padding;
  return row;
}

// Images of the user's type in 8-byte-aligned storage. Each holds at least a tightly
// packed w x h x d volume, plus a margin: libGLU hands its levels to GL unpadded at
// the user's unpack alignment, so GL may read up to 7 bytes past each row.
using Buffer = std::vector<double>;
void resize_volume(Buffer& b, long long w, long long h, long long d, long long group_size, long long at_least = 0) {
  const long long bytes = std::max(checked(w * h * d * group_size), at_least) + checked(h * d * 8 + 8);
  b.assign(static_cast<std::size_t>(checked(bytes) / 8 + 1), 0.0);
}

// libGLU's gluScaleImage3D from the user's type to the same type, through the working
// form: unpacked under the unpack modes, box-filtered, packed under the pack modes.
// libGLU calls it after setting the unpack skips, row length and image height to 0,
// and asks GL for the modes again, so those apply as 0 to an image whose start
// already has the user's skips applied; and it writes the result under the user's
// pack modes into a buffer it then reads as tightly packed. Both kept: the bytes are
// libGLU's (the buffer here is large enough for what the pack modes write).
void scale_image_3d(GLenum format, GLint width, GLint height, GLint depth, GLenum type, const void* in,
                    GLint width_out, GLint height_out, GLint depth_out, Buffer& out) {
  const mm::PixelStore ps = mm::retrieve_store_modes(true);
  const GLint working = mm::elements_per_group(format, 0);
  std::vector<GLushort> before(static_cast<std::size_t>(checked(1LL * width * height * depth * working)) + 1);
  std::vector<GLushort> after(static_cast<std::size_t>(checked(1LL * width_out * height_out * depth_out * working)) +
                              1);
  const GLint components = mm::elements_per_group(format, type);
  const long long group_size = static_cast<long long>(mm::bytes_per_element(type)) * components;
  const bool index = mm::is_index(format);
  // One image at a time: fill_image and empty_image apply the row modes, the image
  // modes are applied here.
  mm::PixelStore image_ps = ps;
  image_ps.unpack_skip_images = image_ps.pack_skip_images = 0;
  const long long unpack_row =
      padded_row(ps.unpack_row_length > 0 ? ps.unpack_row_length : width, group_size, ps.unpack_alignment);
  const long long unpack_image = checked((ps.unpack_image_height > 0 ? ps.unpack_image_height : height) * unpack_row);
  for (GLint d = 0; d < depth; ++d)
    mm::fill_image(image_ps, width, height, format, type, index,
                   static_cast<const GLubyte*>(in) + (ps.unpack_skip_images + d) * unpack_image,
                   before.data() + static_cast<std::size_t>(d) * width * height * working);
  mm::scale_internal_3d(working, width, height, depth, before.data(), width_out, height_out, depth_out, after.data());
  const long long pack_row = padded_row(ps.pack_row_length > 0 ? ps.pack_row_length : width_out, group_size,
                                        ps.pack_alignment);
  const long long pack_image =
      checked((ps.pack_image_height > 0 ? ps.pack_image_height : height_out) * pack_row);
  const long long extent = checked((ps.pack_skip_images + depth_out) * pack_image +
                                   (ps.pack_skip_rows + height_out) * pack_row +
                                   (ps.pack_skip_pixels + width_out) * group_size);
  resize_volume(out, width_out, height_out, depth_out, group_size, extent);
  auto* bytes = reinterpret_cast<GLubyte*>(out.data());
  for (GLint d = 0; d < depth_out; ++d)
    mm::empty_image(image_ps, width_out, height_out, format, type, index,
                    after.data() + static_cast<std::size_t>(d) * width_out * height_out * working,
                    bytes + (ps.pack_skip_images + d) * pack_image);
}

GLint build_3d_core(GLenum target, GLint internal_format, GLint width, GLint height, GLint depth, GLint width_pow2,
                    GLint height_pow2, GLint depth_pow2, GLenum format, GLenum type, GLint user_level,
                    GLint base_level, GLint max_level, const void* data) {
  GLint new_width = width_pow2, new_height = height_pow2, new_depth = depth_pow2;
  const GLint levels = levels_3d(new_width, new_height, new_depth) + user_level;
  const mm::PixelStore ps = mm::retrieve_store_modes(true);
  const GLint components = mm::elements_per_group(format, type);
  const GLint element_size = static_cast<GLint>(mm::bytes_per_element(type));
  const GLint group_size = element_size * components;
  bool swap = element_size != 1 && ps.unpack_swap_bytes;
  long long row_size, image_size;
  const GLubyte* users_image;
  try {
    row_size = checked(padded_row(ps.unpack_row_length > 0 ? ps.unpack_row_length : width, group_size,
                                  ps.unpack_alignment));
    image_size = checked((ps.unpack_image_height > 0 ? ps.unpack_image_height : height) * row_size);
    users_image = static_cast<const GLubyte*>(data) + checked(ps.unpack_skip_rows * row_size) +
                  checked(1LL * ps.unpack_skip_pixels * group_size) + checked(ps.unpack_skip_images * image_size);
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  auto in_range = [&](GLint level) { return base_level <= level && level <= max_level; };
  auto bytes_of = [](const Buffer& v) { return reinterpret_cast<const GLubyte*>(v.data()); };
  Buffer src, dst;
  GLint level = user_level;
  try {
    if (width == new_width && height == new_height && depth == new_depth) {
      // libGLU hands GL the user's image with the row length and image height at 0.
      if (in_range(level))
        glTexImage3D(target, level, internal_format, width, height, depth, 0, format, type, users_image);
      if (levels == 0) {
        restore_unpack_3d(ps);
        return 0;
      }
      resize_volume(src, std::max(1, width / 2), std::max(1, height / 2), std::max(1, depth / 2), group_size);
      mm::halve_image_3d(type, components, width, height, depth, users_image, src.data(), element_size, group_size,
                         static_cast<GLint>(row_size), static_cast<GLint>(image_size), swap);
      new_width = std::max(1, width / 2);
      new_height = std::max(1, height / 2);
      new_depth = std::max(1, depth / 2);
      level = user_level + 1;
    } else {
      scale_image_3d(format, width, height, depth, type, users_image, new_width, new_height, new_depth, src);
      level = user_level;
    }
    if (level < levels)
      resize_volume(dst, std::max(1, new_width / 2), std::max(1, new_height / 2), std::max(1, new_depth / 2),
                    group_size);
  } catch (const std::bad_alloc&) {
    restore_unpack_3d(ps);
    return GLU_OUT_OF_MEMORY;
  }
  swap = false;
  row_size = 1LL * new_width * group_size;
  image_size = row_size * new_height;
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  // As libGLU: every further level goes to GL unpadded at the user's unpack alignment.
  if (in_range(level))
    glTexImage3D(target, level, internal_format, new_width, new_height, new_depth, 0, format, type, src.data());
  for (++level; level <= levels; ++level) {
    mm::halve_image_3d(type, components, new_width, new_height, new_depth, bytes_of(src), dst.data(), element_size,
                       group_size, static_cast<GLint>(row_size), static_cast<GLint>(image_size), swap);
    src.swap(dst);
    if (new_width > 1) new_width /= 2, row_size /= 2;
    // libGLU updates the image stride only when the height halves, so once the height
    // is 1 a narrower level keeps the wider one's stride and its next halving reads an
    // image past the level's end (memory libGLU never wrote): here the stride is the
    // level's own.
    if (new_height > 1) new_height /= 2;
    image_size = row_size * new_height;
    if (new_depth > 1) new_depth /= 2;
    if (in_range(level))
      glTexImage3D(target, level, internal_format, new_width, new_height, new_depth, 0, format, type, src.data());
  }
  restore_unpack_3d(ps);
  return 0;
}

}  // namespace

extern "C" {

GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                        GLsizei depth, GLenum format, GLenum type, GLint level, GLint base, GLint max,
                                        const void* data) {
  if (const GLint rc = check_3d(format, type, width, height, depth)) return rc;
  if (!legal_levels(level, base, max, levels_3d(width, height, depth) + level)) return GLU_INVALID_VALUE;
  if (!data) return GLU_INVALID_VALUE;
  return build_3d_core(target, internalFormat, width, height, depth, width, height, depth, format, type, level, base,
                       max, data);
}

GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                   GLsizei depth, GLenum format, GLenum type, const void* data) {
  if (const GLint rc = check_3d(format, type, width, height, depth)) return rc;
  if (!data) return GLU_INVALID_VALUE;
  GLint w, h, d;
  closest_fit_3d(width, height, depth, internalFormat, format, type, &w, &h, &d);
  return build_3d_core(target, internalFormat, width, height, depth, w, h, d, format, type, 0, 0, levels_3d(w, h, d),
                       data);
}

}  // extern "C"
