// GLU's image conversions (libGLU's mipmap.c): user images in any format and type,
// under the pixel-store modes, to and from GLU's working form (one unsigned short per
// component), and the box filter that resizes the working form. gluScaleImage and the
// mipmap builders are made of these, with libGLU's arithmetic, so that their bytes
// are libGLU's.
#pragma once

#include <GL/gl.h>

namespace mgl::glu::mipmap {

struct PixelStore {
  GLint unpack_alignment, unpack_row_length, unpack_skip_rows, unpack_skip_pixels, unpack_lsb_first,
      unpack_swap_bytes, unpack_skip_images, unpack_image_height;
  GLint pack_alignment, pack_row_length, pack_skip_rows, pack_skip_pixels, pack_lsb_first, pack_swap_bytes,
      pack_skip_images, pack_image_height;
};

// The current context's pixel-store modes (glGetIntegerv); with_3d adds the image modes.
PixelStore retrieve_store_modes(bool with_3d);

bool legal_format(GLenum format);
bool legal_type(GLenum type);
bool is_packed(GLenum type);
bool legal_format_for_packed(GLenum format, GLenum type);
bool is_index(GLenum format);
GLint elements_per_group(GLenum format, GLenum type);
GLfloat bytes_per_element(GLenum type);
// Bytes of a tightly packed width x height image (GLU's working images use
// GL_UNSIGNED_SHORT: 2 bytes per component).
GLint image_size(GLint width, GLint height, GLenum format, GLenum type);

// User image -> working form, under the unpack modes.
void fill_image(const PixelStore& ps, GLint width, GLint height, GLenum format, GLenum type, bool index_format,
                const void* user, GLushort* image);
// Working form -> user image, under the pack modes.
void empty_image(const PixelStore& ps, GLint width, GLint height, GLenum format, GLenum type, bool index_format,
                 const GLushort* image, void* user);
// Box-filters a working image to a new size (halving exactly when it can).
void scale_internal(GLint components, GLint width_in, GLint height_in, const GLushort* in, GLint width_out,
                    GLint height_out, GLushort* out);
// The same for volumes (libGLU's scaleInternal3D: always the box filter, no halving
// shortcut).
void scale_internal_3d(GLint components, GLint width_in, GLint height_in, GLint depth_in, const GLushort* in,
                       GLint width_out, GLint height_out, GLint depth_out, GLushort* out);

// A packed-pixel type's fields as libGLU's extract and shove functions see them: the
// number of components (0 for other types), each as a float in [0, 1], and a pixel
// made of them (rounded per field, stored in host order).
int packed_components(GLenum type);
void extract_packed_pixel(GLenum type, const GLubyte* pixel, float components[4]);
void shove_packed_pixel(GLenum type, const float components[4], GLubyte* pixel);

int compute_log(GLuint value);   // log2 of a power of two, else -1
int nearest_power(GLuint value);  // libGLU's rounding to a power of two

}  // namespace mgl::glu::mipmap
