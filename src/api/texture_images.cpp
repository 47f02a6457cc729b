// Texture images (GL 1.5 § 3.8.1-3.8.3, § 6.1.4): glTexImage1D/2D/3D,
// glTexSubImage1D/2D/3D, glGetTexImage, glGetTexLevelParameter*, and the compressed
// commands (no compressed internal format is offered, so they reject every format).
//
// Errors in Mesa's order (teximage.c texture_error_check, texsubimage_error_check,
// texgetimage.c): the target (GL_INVALID_ENUM), the level, the border and negative
// sizes (GL_INVALID_VALUE), format and type (pixel/pixel_format.hpp), the internal
// format (GL_INVALID_VALUE), depth against colour (GL_INVALID_OPERATION), then the
// dimensions. GL 1.5 asks for power-of-two sizes (Mesa accepts any: it has
// ARB_texture_non_power_of_two). Images too large for a proxy leave it cleared; for a
// real target they are GL_INVALID_VALUE (beyond the maximum size) or GL_OUT_OF_MEMORY
// (beyond llvmpipe's 2 GiB per texture, or when the memory is not there).
//
// Pixels are converted as Mesa converts them (pixel/convert.hpp) into the texel format
// llvmpipe would store (texture/formats.hpp); a border is stripped as Mesa strips it.
#include "api/entry.hpp"
#include "pipeline/validate.hpp"
#include "api/unimplemented.hpp"
#include "lists/record.hpp"
#include "pixel/convert.hpp"
#include "pixel/depth.hpp"
#include "pixel/pixel_format.hpp"
#include "state/texture_state.hpp"
#include "texture/compressed.hpp"
#include "texture/formats.hpp"
#include "texture/image.hpp"
#include "texture/sample.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <emmintrin.h>
#include <new>

using namespace mgl;

namespace {

struct ImageTarget {
  TextureTarget target;
  int face = 0;
  bool proxy = false;
};

enum class Use { tex_image, sub_image, get_image, level_parameter };

std::optional<ImageTarget> image_target(GLenum target, int dims, Use use) {
  const bool proxies = use == Use::tex_image || use == Use::level_parameter;
  auto proxy = [&](TextureTarget t) -> std::optional<ImageTarget> {
    if (!proxies) return std::nullopt;
    return ImageTarget{t, 0, true};
  };
  if (dims == 1 || use == Use::get_image || use == Use::level_parameter) {
    if (target == GL_TEXTURE_1D && (dims == 1 || dims == 0)) return ImageTarget{TextureTarget::t1D};
    if (target == GL_PROXY_TEXTURE_1D && (dims == 1 || dims == 0)) return proxy(TextureTarget::t1D);
  }
  if (dims == 2 || dims == 0) {
    if (target == GL_TEXTURE_2D) return ImageTarget{TextureTarget::t2D};
    if (target == GL_PROXY_TEXTURE_2D) return proxy(TextureTarget::t2D);
    if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
      // enums: GL_TEXTURE_CUBE_MAP_POSITIVE_X .. GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
      return ImageTarget{TextureTarget::cube, int(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X)};
    if (target == GL_PROXY_TEXTURE_CUBE_MAP) return proxy(TextureTarget::cube);
  }
  if (dims == 3 || dims == 0) {
    if (target == GL_TEXTURE_3D) return ImageTarget{TextureTarget::t3D};
    if (target == GL_PROXY_TEXTURE_3D) return proxy(TextureTarget::t3D);
  }
  return std::nullopt;
}

int dims_of(TextureTarget t) { return t == TextureTarget::t1D ? 1 : t == TextureTarget::t3D ? 3 : 2; }
int max_levels(TextureTarget t) { return t == TextureTarget::t3D ? 12 : kMaxTextureLevels; }
int max_size(TextureTarget t) {
  return t == TextureTarget::t3D ? kMax3DTextureSize : t == TextureTarget::cube ? kMaxCubeMapTextureSize : kMaxTextureSize;
}
// llvmpipe's limit on one texture's storage (lp_limits.h LP_MAX_TEXTURE_SIZE).
constexpr std::uint64_t kMaxTextureBytes = 2ull * 1024 * 1024 * 1024;

TextureObject& object_for(Context& ctx, const ImageTarget& t) {
  return t.proxy ? *ctx.texture.proxies[std::size_t(t.target)] : ctx.texture.bound(t.target);
}

bool is_depth_format(GLenum f) { return f == GL_DEPTH_COMPONENT; }

// Mesa's texture_formats_agree: depth data for depth textures only; stencil data never.
bool formats_agree(GLenum base, GLenum format) {
  if (format == GL_STENCIL_INDEX) return false;
  return (base == GL_DEPTH_COMPONENT) == is_depth_format(format);
}

// GL 1.5: each size is 2^n + 2 * border (0 names the null image).
bool power_of_two_size(GLint size, GLint border) {
  const GLint s = size - 2 * border;
  if (size == 0) return true;
  return s > 0 && (s & (s - 1)) == 0;
}

// Depth images convert as Mesa's _mesa_unpack_depth_span and _mesa_pack_depth_span do
// (pixel/depth.hpp), not through _mesa_format_convert.
using pixel::depth_to_float;
using pixel::trunc_u64;

void unpack_depth_row(GLenum type, const std::uint8_t* src, TexelFormat f, std::uint8_t* dst, std::size_t n) {
  const int size = type == GL_UNSIGNED_BYTE || type == GL_BYTE ? 1 : type == GL_UNSIGNED_SHORT || type == GL_SHORT ? 2 : 4;
  // Data already in the stored format is copied (Mesa's _mesa_texstore_memcpy).
  if ((type == GL_UNSIGNED_INT && f == TexelFormat::z32) || (type == GL_UNSIGNED_SHORT && f == TexelFormat::z16)) {
    std::memcpy(dst, src, n * std::size_t(size));
    return;
  }
  for (std::size_t i = 0; i < n; ++i, src += size) {
    // The special cases Mesa takes before converting through float.
    if (type == GL_UNSIGNED_INT && f == TexelFormat::z16) {
      std::uint32_t v;
      std::memcpy(&v, src, 4);
      const auto z = std::uint16_t(v >> 16);
      std::memcpy(dst + 2 * i, &z, 2);
      continue;
    }
    if (type == GL_UNSIGNED_SHORT && f == TexelFormat::z32) {
      std::uint16_t v;
      std::memcpy(&v, src, 2);
      const std::uint32_t z = v | (std::uint32_t(v) << 16);
      std::memcpy(dst + 4 * i, &z, 4);
      continue;
    }
    bool clamp = false;
    float d = depth_to_float(type, src, clamp);
    if (clamp) d = d < 0.0f ? 0.0f : (d > 1.0f ? 1.0f : d);
    if (f == TexelFormat::z16) {
      const auto z = std::uint16_t(trunc_u64(d * 65535.0f));
      std::memcpy(dst + 2 * i, &z, 2);
    } else if (f == TexelFormat::z24x8) {
      const auto z = std::uint32_t(trunc_u64(d * float(0xffffff)));
      std::memcpy(dst + 4 * i, &z, 4);
    } else {
      const double z = double(d) * 4294967295.0;
      const std::uint32_t v = z >= 4294967295.0 ? 0xffffffffu : std::uint32_t(trunc_u64(z));
      std::memcpy(dst + 4 * i, &v, 4);
    }
  }
}

void pack_depth_row(TexelFormat f, const std::uint8_t* src, GLenum type, std::uint8_t* dst, std::size_t n) {
  // Read back in the stored format: copied (Mesa's get_tex_memcpy).
  if ((type == GL_UNSIGNED_INT && f == TexelFormat::z32) || (type == GL_UNSIGNED_SHORT && f == TexelFormat::z16)) {
    std::memcpy(dst, src, n * (f == TexelFormat::z16 ? 2 : 4));
    return;
  }
  std::vector<float> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t z = 0;
    std::memcpy(&z, src + (f == TexelFormat::z16 ? 2 : 4) * i, f == TexelFormat::z16 ? 2 : 4);
    d[i] = pixel::stored_depth_to_float(z, f == TexelFormat::z16 ? 16 : f == TexelFormat::z24x8 ? 24 : 32);
  }
  pixel::pack_depth_span(d.data(), n, type, dst);
}

// A client rectangle into `img` at (x0, y0, z0), under `store` (§ 3.6.4).
void unpack_into(const PixelStoreState& store, TextureImage& img, int dims, int x0, int y0, int z0, int w, int h, int d,
                 GLenum format, GLenum type, const void* pixels) {
  if (!pixels || w <= 0 || h <= 0 || d <= 0) return;
  const TexelFormatInfo& info = texel_format_info(img.format);
  std::optional<pixel::PixelDesc> src = pixel::client_desc(format, type);
  std::vector<std::uint8_t> zeros;
  if (!src) {
    // GL_COLOR_INDEX: through the default (one-entry, zero) index-to-RGBA maps, every
    // index is (0, 0, 0, 0).
    src = pixel::client_desc(GL_RGBA, GL_UNSIGNED_BYTE);
    zeros.assign(std::size_t(w) * 4, 0);
  }
  const pixel::ImageLayout layout = pixel::image_layout(store, *src, w, h, dims);
  const auto* base = static_cast<const std::uint8_t*>(pixels);
  std::vector<std::uint8_t> swapped;
  const std::size_t texel = img.texel_bytes();
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* row = zeros.empty() ? base + layout.offset + std::size_t(z) * layout.image_stride +
                                                    std::size_t(y) * layout.row_stride
                                              : zeros.data();
      if (store.swap_bytes && zeros.empty()) {
        swapped.assign(row, row + std::size_t(w) * layout.pixel_bytes);
        pixel::swap_bytes(swapped.data(), *src, std::size_t(w));
        row = swapped.data();
      }
      std::uint8_t* out = img.row(y0 + y, z0 + z) + std::size_t(x0) * texel;
      if (img.base == GL_DEPTH_COMPONENT)
        unpack_depth_row(type, row, img.format, out, std::size_t(w));
      else
        pixel::convert_row(*src, row, info.desc, out, std::size_t(w));
    }
}

void generate_mipmaps(TextureObject& object, const ImageTarget& t, GLint level);

// The compressed format an image of `internal_format` is stored in (Mesa: a specific
// compressed format as itself; the generic formats by st_format.c's table, except in
// 1D textures, which Mesa never compresses), or null.
const CompressedFormat* storage_format(GLint internal_format, TextureTarget target) {
  if (const CompressedFormat* c = compressed_format(internal_format)) return c;
  return target == TextureTarget::t1D ? nullptr : generic_storage(internal_format);
}

// The blocks a new compressed image starts from: llvmpipe keeps a texture's storage
// when a level is specified again at its size and format, and Mesa's compressor leaves
// a byte of it alone here and there (texture/s3tc.cpp), so the old blocks; else zeros.
std::vector<std::uint8_t> reused_storage(const TextureImage* old, const TextureImage& img) {
  if (old && old->compressed == img.compressed && old->width == img.width && old->height == img.height &&
      old->depth == img.depth && !old->blocks.empty())
    return old->blocks;
  return std::vector<std::uint8_t>(std::size_t(img.compressed->image_bytes(img.width, img.height, img.depth)), 0);
}

// Mesa's error_check_subtexture_dimensions for block formats: offsets on block
// boundaries, sizes whole blocks unless they reach the image's edge.
bool block_aligned(const CompressedFormat& f, const TextureImage& img, GLint x, GLint y, GLsizei w, GLsizei h) {
  if (x % f.block_width != 0 || y % f.block_height != 0) return false;
  if (w % f.block_width != 0 && x + w != img.width) return false;
  if (h % f.block_height != 0 && y + h != img.height) return false;
  return true;
}

void tex_image(const PixelStoreState& store, int dims, GLenum target, GLint level, GLint internal_format, GLsizei width,
               GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = image_target(target, dims, Use::tex_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (border < 0 || border > 1) return record_error(*ctx, GL_INVALID_VALUE);
  if (width < 0 || height < 0 || depth < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (const GLenum e = pixel::check_format_and_type(format, type); e != GL_NO_ERROR) return record_error(*ctx, e);
  const auto base = base_internal_format(internal_format);
  if (!base) return record_error(*ctx, GL_INVALID_VALUE);
  if (!formats_agree(*base, format)) return record_error(*ctx, GL_INVALID_OPERATION);
  // Depth textures are 1D and 2D only (ARB_depth_texture; Mesa also takes cube maps).
  if (*base == GL_DEPTH_COMPONENT && t->target != TextureTarget::t1D && t->target != TextureTarget::t2D)
    return record_error(*ctx, GL_INVALID_OPERATION);
  // A specific compressed format (Mesa's texture_error_check): 2D and cube maps only,
  // compressed online, without a border.
  if (const CompressedFormat* c = compressed_format(internal_format)) {
    if (t->target != TextureTarget::t2D && t->target != TextureTarget::cube) return record_error(*ctx, GL_INVALID_ENUM);
    if (!c->encode) return record_error(*ctx, GL_INVALID_OPERATION);
    if (border != 0) return record_error(*ctx, GL_INVALID_OPERATION);
  }
  if (!power_of_two_size(width, border) || (dims > 1 && !power_of_two_size(height, border)) ||
      (dims > 2 && !power_of_two_size(depth, border)))
    return record_error(*ctx, GL_INVALID_VALUE);
  if (dims < 2) height = 1;
  if (dims < 3) depth = 1;
  // The dimensions Mesa accepts (_mesa_legal_texture_dimensions) and the storage it can
  // make (llvmpipe's 2 GiB).
  const GLint limit = max_size(t->target) >> level;
  bool fits = width - 2 * border <= limit && (dims < 2 || height - 2 * border <= limit) &&
              (dims < 3 || depth - 2 * border <= limit);
  if (t->target == TextureTarget::cube && width != height) fits = false;
  const CompressedFormat* packed = storage_format(internal_format, t->target);
  const TexelFormat tf = packed ? packed->decoded : choose_texel_format(internal_format, format, type);
  const std::uint64_t bytes = std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(depth) *
                              std::uint64_t(texel_format_info(tf).desc.bytes());
  const bool memory_ok = bytes < kMaxTextureBytes;  // llvmpipe's layout pads: 2 GiB exactly fails
  TextureObject& object = object_for(*ctx, *t);
  auto& slot = object.images[std::size_t(t->face)][std::size_t(level)];
  if (t->proxy) {
    if (!fits || !memory_ok) {
      // § 3.8.1: every image state value of a failed proxy is 0.
      auto failed = std::make_shared<TextureImage>();
      failed->internal_format = 0;
      failed->base = 0;
      slot = std::move(failed);
      return;
    }
    auto img = std::make_shared<TextureImage>();
    img->width = width;
    img->height = height;
    img->depth = depth;
    img->border = border;
    img->internal_format = internal_format;
    img->base = *base;
    img->format = tf;
    img->compressed = packed;
    slot = std::move(img);
    return;
  }
  if (!fits) return record_error(*ctx, GL_INVALID_VALUE);
  if (!memory_ok) return record_error(*ctx, GL_OUT_OF_MEMORY);
  // The border is stripped, as Mesa strips it: the inside is read from one pixel in.
  PixelStoreState unpack = store;
  if (border) {
    if (width > 0) unpack.skip_pixels += 1;
    width -= 2;
    if (dims > 1) {
      if (height > 0) unpack.skip_rows += 1;
      height -= 2;
    }
    if (dims > 2) {
      if (depth > 0) unpack.skip_images += 1;
      depth -= 2;
    }
    if (unpack.row_length == 0) unpack.row_length = width + 2;
    if (dims > 2 && unpack.image_height == 0) unpack.image_height = height + 2;
  }
  auto img = std::make_shared<TextureImage>();
  img->width = std::max(width, 0);
  img->height = std::max(height, 0);
  img->depth = std::max(depth, 0);
  img->internal_format = internal_format;
  img->base = *base;
  img->format = tf;
  img->compressed = packed;
  try {
    img->texels.assign(std::size_t(img->width) * std::size_t(img->height) * std::size_t(img->depth) * img->texel_bytes(), 0);
    if (packed) img->blocks = reused_storage(slot.get(), *img);
  } catch (const std::bad_alloc&) {
    return record_error(*ctx, GL_OUT_OF_MEMORY);
  }
  unpack_into(unpack, *img, dims, 0, 0, 0, img->width, img->height, img->depth, format, type, pixels);
  if (packed)
    for (int z = 0; z < img->depth; ++z) {
      // Without pixels the storage stays zero, which decodes as zero blocks do.
      if (pixels) encode_blocks(*img, 0, 0, z, img->width, img->height);
      else decode_blocks(*img, 0, 0, z, img->width, img->height);
    }
  slot = std::move(img);
  generate_mipmaps(object, *t, level);
}

void tex_sub_image(const PixelStoreState& store, int dims, GLenum target, GLint level, GLint x, GLint y, GLint z,
                   GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const void* pixels) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = image_target(target, dims, Use::sub_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (width < 0 || (dims > 1 && height < 0) || (dims > 2 && depth < 0)) return record_error(*ctx, GL_INVALID_VALUE);
  if (dims < 2) y = 0, height = 1;
  if (dims < 3) z = 0, depth = 1;
  auto& slot = object_for(*ctx, *t).images[std::size_t(t->face)][std::size_t(level)];
  if (!slot) return record_error(*ctx, GL_INVALID_OPERATION);
  if (const GLenum e = pixel::check_format_and_type(format, type); e != GL_NO_ERROR) return record_error(*ctx, e);
  if (!formats_agree(slot->base, format)) return record_error(*ctx, GL_INVALID_OPERATION);
  const auto outside = [](GLint offset, GLsizei size, GLint extent) {
    return offset < 0 || std::int64_t(offset) + size > extent;
  };
  if (outside(x, width, slot->width) || outside(y, height, slot->height) || outside(z, depth, slot->depth))
    return record_error(*ctx, GL_INVALID_VALUE);
  if (slot->compressed && !block_aligned(*slot->compressed, *slot, x, y, width, height))
    return record_error(*ctx, GL_INVALID_OPERATION);
  // Mesa compresses no uncompressed data into ETC2 (_mesa_format_no_online_compression).
  if (slot->compressed && !slot->compressed->encode) return record_error(*ctx, GL_INVALID_OPERATION);
  if (width == 0 || height == 0 || depth == 0 || !pixels) return;
  // A draw may still hold this image (texture/image.hpp): write a copy unless the
  // object is its only holder.
  release_images(*ctx);
  if (slot.use_count() > 1) slot = std::make_shared<TextureImage>(*slot);
  auto& img = const_cast<TextureImage&>(*slot);
  unpack_into(store, img, dims, x, y, z, width, height, depth, format, type, pixels);
  if (img.compressed)
    for (int k = 0; k < depth; ++k) encode_blocks(img, x, y, z + k, width, height);
  generate_mipmaps(object_for(*ctx, *t), *t, level);
}

// The rebase of glGetTexImage (Mesa's teximage_needs_rebase): luminance and intensity
// read back in red, with green and blue 0.
const std::array<std::uint8_t, 4>* readback_rebase(GLenum base) {
  static const std::array<std::uint8_t, 4> kL{0, pixel::kZero, pixel::kZero, pixel::kOne};
  static const std::array<std::uint8_t, 4> kLA{0, pixel::kZero, pixel::kZero, 3};
  if (base == GL_LUMINANCE || base == GL_INTENSITY) return &kL;
  if (base == GL_LUMINANCE_ALPHA) return &kLA;
  return nullptr;
}

bool is_color_format(GLenum f) {
  switch (f) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:
    case GL_RGB:
    case GL_BGR:
    case GL_RGBA:
    case GL_BGRA: return true;
    default: return false;
  }
}

const TextureImage* level_image(Context& ctx, const ImageTarget& t, GLint level) {
  return object_for(ctx, t).images[std::size_t(t.face)][std::size_t(level)].get();
}

namespace {

// GL 1.3's generic compressed formats (GL_COMPRESSED_ALPHA ... GL_COMPRESSED_RGBA) are
// accepted and stored uncompressed, which section 3.8.1 permits (texture/formats.cpp).
// llvmpipe stores COMPRESSED_ALPHA and COMPRESSED_INTENSITY uncompressed too (A8, I8:
// st_format.c format_map), but LUMINANCE, LUMINANCE_ALPHA, RGB and RGBA as LATC1, LATC2,
// DXT1 and DXT5 (tests/render/expected-differences.txt, generic-compressed-formats).
// GL_TEXTURE_INTERNAL_FORMAT of an image stored uncompressed: a generic compressed
// format reads as its base format (section 3.8.1; Mesa's
// get_tex_level_parameter_image), any other format as the application named it.
GLint reported_internal_format(GLint internal_format) {
  switch (internal_format) {
    case GL_COMPRESSED_ALPHA:
    case GL_COMPRESSED_LUMINANCE:
    case GL_COMPRESSED_LUMINANCE_ALPHA:
    case GL_COMPRESSED_INTENSITY:
    case GL_COMPRESSED_RGB:
    case GL_COMPRESSED_RGBA: return static_cast<GLint>(*base_internal_format(internal_format));
    default: return internal_format;
  }
}

}  // namespace

template <typename T>
void get_level_parameter(GLenum target, GLint level, GLenum pname, T* out) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = image_target(target, 0, Use::level_parameter);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  const TextureImage* img = level_image(*ctx, *t, level);
  GLint v = 0;
  const auto has = [&](GLenum channel) {
    if (!img) return false;
    switch (channel) {
      case GL_TEXTURE_RED_SIZE:
      case GL_TEXTURE_GREEN_SIZE:
      case GL_TEXTURE_BLUE_SIZE: return img->base == GL_RGB || img->base == GL_RGBA;
      case GL_TEXTURE_ALPHA_SIZE: return img->base == GL_ALPHA || img->base == GL_LUMINANCE_ALPHA || img->base == GL_RGBA;
      case GL_TEXTURE_LUMINANCE_SIZE: return img->base == GL_LUMINANCE || img->base == GL_LUMINANCE_ALPHA;
      case GL_TEXTURE_INTENSITY_SIZE: return img->base == GL_INTENSITY;
      case GL_TEXTURE_DEPTH_SIZE: return img->base == GL_DEPTH_COMPONENT;
      default: return false;
    }
  };
  // A compressed image reports its format's nominal bits (texture/compressed.hpp).
  TexelFormatInfo bits = img ? texel_format_info(img->format) : TexelFormatInfo{};
  if (img && img->compressed) {
    const CompressedFormat& c = *img->compressed;
    bits.red = c.red, bits.green = c.green, bits.blue = c.blue, bits.alpha = c.alpha;
    bits.luminance = c.luminance, bits.intensity = c.intensity;
  }
  const TexelFormatInfo* info = img ? &bits : nullptr;
  switch (pname) {
    case GL_TEXTURE_WIDTH: v = img ? img->width : 0; break;
    case GL_TEXTURE_HEIGHT: v = img ? img->height : 0; break;
    case GL_TEXTURE_DEPTH: v = img ? img->depth : 0; break;
    case GL_TEXTURE_BORDER: v = img ? img->border : 0; break;
    case GL_TEXTURE_INTERNAL_FORMAT:
      v = !img ? 1 : img->compressed ? GLint(img->compressed->internal_format) : reported_internal_format(img->internal_format);
      break;
    case GL_TEXTURE_RED_SIZE: v = has(pname) ? info->red : 0; break;
    case GL_TEXTURE_GREEN_SIZE: v = has(pname) ? info->green : 0; break;
    case GL_TEXTURE_BLUE_SIZE: v = has(pname) ? info->blue : 0; break;
    case GL_TEXTURE_ALPHA_SIZE: v = has(pname) ? info->alpha : 0; break;
    case GL_TEXTURE_LUMINANCE_SIZE: v = has(pname) ? info->luminance : 0; break;
    case GL_TEXTURE_INTENSITY_SIZE: v = has(pname) ? info->intensity : 0; break;
    case GL_TEXTURE_DEPTH_SIZE: v = has(pname) ? info->depth : 0; break;
    case GL_TEXTURE_COMPRESSED: v = img && img->compressed; break;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
      // Only compressed images have one, and proxies none (Mesa).
      if (img && (!img->compressed || t->proxy)) return record_error(*ctx, GL_INVALID_OPERATION);
      if (img) v = GLint(img->compressed->image_bytes(img->width, img->height, img->depth));
      break;
    default: return record_error(*ctx, GL_INVALID_ENUM);
  }
  if (out) out[0] = static_cast<T>(v);
}

// § 5.4: a glTexImage or glTexSubImage compiled into a display list keeps its pixels as
// the unpack state in force now selects them: copied tightly (alignment 1, bytes
// swapped), replayed with the default unpack state. Null when there is nothing to copy
// (no pixels, or arguments whose execution fails before reading them).
std::shared_ptr<const std::vector<std::uint8_t>> copy_client_pixels(const PixelStoreState& store, int dims, GLsizei w,
                                                                    GLsizei h, GLsizei d, GLenum format, GLenum type,
                                                                    const void* pixels) {
  if (!pixels || w < 0 || h < 0 || d < 0 || pixel::check_format_and_type(format, type) != GL_NO_ERROR) return nullptr;
  const auto desc = pixel::client_desc(format, type);
  if (!desc) return nullptr;
  const std::uint64_t bytes = std::uint64_t(w) * std::uint64_t(h) * std::uint64_t(d) * std::uint64_t(desc->bytes());
  if (bytes > kMaxTextureBytes) return nullptr;
  auto out = std::make_shared<std::vector<std::uint8_t>>(std::size_t(bytes));
  if (bytes == 0) return out;  // an empty image: nothing to copy (and no memcpy into null)
  const pixel::ImageLayout layout = pixel::image_layout(store, *desc, w, h, dims);
  const std::size_t row = std::size_t(w) * layout.pixel_bytes;
  const auto* base = static_cast<const std::uint8_t*>(pixels);
  for (GLsizei z = 0; z < d; ++z)
    for (GLsizei y = 0; y < h; ++y) {
      std::uint8_t* dst = out->data() + (std::size_t(z) * std::size_t(h) + std::size_t(y)) * row;
      std::memcpy(dst, base + layout.offset + std::size_t(z) * layout.image_stride + std::size_t(y) * layout.row_stride, row);
      if (store.swap_bytes) pixel::swap_bytes(dst, *desc, std::size_t(w));
    }
  return out;
}

PixelStoreState tight_store() {
  PixelStoreState s;
  s.alignment = 1;
  return s;
}

// The pixels a compiled glTexImage or glTexSubImage keeps. Compiled inside glBegin/glEnd
// it fails when the list runs (INVALID_OPERATION, before reading them), so nothing is
// read now: the unpack state in force may not be the one the caller prepared for (GLU
// sets it with glPixelStorei, which fails inside glBegin/glEnd; the fuzzers found GLU's
// mipmap buffer read past its end that way).
std::shared_ptr<const std::vector<std::uint8_t>> pixels_to_compile(const Context& ctx, int dims, GLsizei w, GLsizei h,
                                                                   GLsizei d, GLenum format, GLenum type,
                                                                   const void* pixels) {
  if (lists::inside_begin_end_while_compiling(ctx)) return nullptr;
  return copy_client_pixels(ctx.unpack, dims, w, h, d, format, type, pixels);
}

// Compiles glTexImage: true when recorded. The proxy of the command's own dimensions
// executes at once (§ 5.4); any other target is recorded and raises its error when the
// list runs, as Mesa's dlist.c does (glTexImage1D(GL_PROXY_TEXTURE_2D) in a list: no
// error at compile time).
bool compile_tex_image(int dims, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLsizei d,
                       GLint border, GLenum format, GLenum type, const void* pixels) {
  Context* ctx = current_context();
  const GLenum own_proxy = dims == 1 ? GL_PROXY_TEXTURE_1D : dims == 2 ? GL_PROXY_TEXTURE_2D : GL_PROXY_TEXTURE_3D;
  if (!ctx || !ctx->lists.recording() || target == own_proxy) return false;
  auto data = pixels_to_compile(*ctx, dims, w, h, d, format, type, pixels);
  lists::store(*ctx,
               [=] {
                 tex_image(tight_store(), dims, target, level, internal_format, w, h, d, border, format, type,
                           data ? data->data() : nullptr);
               },
               lists::Role::command);
  return true;
}

bool compile_tex_sub_image(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                           GLsizei d, GLenum format, GLenum type, const void* pixels) {
  Context* ctx = current_context();
  if (!ctx || !ctx->lists.recording()) return false;
  auto data = pixels_to_compile(*ctx, dims, w, h, d, format, type, pixels);
  lists::store(*ctx,
               [=] {
                 tex_sub_image(tight_store(), dims, target, level, x, y, z, w, h, d, format, type,
                               data ? data->data() : nullptr);
               },
               lists::Role::command);
  return true;
}

void tex_image_now(int dims, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLsizei d,
                   GLint border, GLenum format, GLenum type, const void* pixels) {
  if (compile_tex_image(dims, target, level, internal_format, w, h, d, border, format, type, pixels)) return;
  if (Context* ctx = current_context())
    tex_image(ctx->unpack, dims, target, level, internal_format, w, h, d, border, format, type, pixels);
}

void tex_sub_image_now(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h, GLsizei d,
                       GLenum format, GLenum type, const void* pixels) {
  if (compile_tex_sub_image(dims, target, level, x, y, z, w, h, d, format, type, pixels)) return;
  if (Context* ctx = current_context()) tex_sub_image(ctx->unpack, dims, target, level, x, y, z, w, h, d, format, type, pixels);
}

}  // namespace

MGLAPI void APIENTRY mglTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                                   GLenum format, GLenum type, const void* pixels) {
  tex_image_now(1, target, level, internalformat, width, 1, 1, border, format, type, pixels);
}
MGLAPI void APIENTRY mglTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                                   GLint border, GLenum format, GLenum type, const void* pixels) {
  tex_image_now(2, target, level, internalformat, width, height, 1, border, format, type, pixels);
}
MGLAPI void APIENTRY mglTexImage3D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                                   GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels) {
  tex_image_now(3, target, level, internalformat, width, height, depth, border, format, type, pixels);
}
MGLAPI void APIENTRY mglTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                      GLenum type, const void* pixels) {
  tex_sub_image_now(1, target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels);
}
MGLAPI void APIENTRY mglTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type, const void* pixels) {
  tex_sub_image_now(2, target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels);
}
MGLAPI void APIENTRY mglTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                      GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                      const void* pixels) {
  tex_sub_image_now(3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels);
}

MGLAPI void APIENTRY mglGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const auto t = image_target(target, 0, Use::get_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (const GLenum e = pixel::check_format_and_type(format, type); e != GL_NO_ERROR) return record_error(*ctx, e);
  const TextureImage* img = level_image(*ctx, *t, level);
  if (!img || img->width == 0 || img->height == 0 || img->depth == 0) return;
  const std::shared_ptr<TextureImage> read_back = read_back_image(*img);
  if (read_back) img = read_back.get();
  if (is_color_format(format) && img->base == GL_DEPTH_COMPONENT) return record_error(*ctx, GL_INVALID_OPERATION);
  if (is_depth_format(format) && img->base != GL_DEPTH_COMPONENT) return record_error(*ctx, GL_INVALID_OPERATION);
  if (format == GL_STENCIL_INDEX) return record_error(*ctx, GL_INVALID_OPERATION);
  const auto dst = pixel::client_desc(format, type);
  if (!dst || !pixels) return;  // GL_COLOR_INDEX: nothing to read in RGBA mode
  const pixel::ImageLayout layout = pixel::image_layout(ctx->pack, *dst, img->width, img->height, dims_of(t->target));
  const pixel::PixelDesc& src = texel_format_info(img->format).desc;
  const auto* rebase = readback_rebase(img->base);
  // Luminance into a type without negative values goes through clamped RGBA floats
  // (Mesa's IMAGE_CLAMP_BIT transfer operation in get_tex_rgba), which rounds otherwise.
  const bool via_float = (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) && type != GL_BYTE &&
                         type != GL_SHORT && type != GL_INT && type != GL_FLOAT;
  const pixel::PixelDesc rgba_float = *pixel::client_desc(GL_RGBA, GL_FLOAT);
  std::vector<float> floats(via_float || read_back ? std::size_t(img->width) * 4 : 0);
  auto* base = static_cast<std::uint8_t*>(pixels);
  for (int z = 0; z < img->depth; ++z)
    for (int y = 0; y < img->height; ++y) {
      std::uint8_t* row = base + layout.offset + std::size_t(z) * layout.image_stride + std::size_t(y) * layout.row_stride;
      if (img->base == GL_DEPTH_COMPONENT) {
        pack_depth_row(img->format, img->row(y, z), type, row, std::size_t(img->width));
      } else if (read_back) {
        // Mesa decompresses such an image on the CPU into float RGBA (texgetimage.c
        // get_tex_rgba_compressed: its fetch functions' UBYTE_TO_FLOAT, k / 255 rounded to
        // nearest) and converts from there.
        const std::vector<std::uint8_t> rgba = rgba_texels(*img, 0, y, z, img->width, 1);
        for (std::size_t i = 0; i < rgba.size(); ++i) floats[i] = float(rgba[i]) / 255.0f;
        pixel::convert_row(rgba_float, reinterpret_cast<const std::uint8_t*>(floats.data()), *dst, row,
                           std::size_t(img->width), rebase);
      } else if (via_float) {
        auto* f = reinterpret_cast<std::uint8_t*>(floats.data());
        pixel::convert_row(src, img->row(y, z), rgba_float, f, std::size_t(img->width), rebase);
        for (float& x : floats) x = x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
        pixel::convert_row(rgba_float, f, *dst, row, std::size_t(img->width));
      } else {
        pixel::convert_row(src, img->row(y, z), *dst, row, std::size_t(img->width), rebase);
      }
      if (ctx->pack.swap_bytes) pixel::swap_bytes(row, *dst, std::size_t(img->width));
    }
}

MGLAPI void APIENTRY mglGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  get_level_parameter(target, level, pname, params);
}
MGLAPI void APIENTRY mglGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  get_level_parameter(target, level, pname, params);
}

// --- GL_GENERATE_MIPMAP (§ 3.8.8) ---

namespace {

// Mesa generates levels as llvmpipe's bilinear blit of the level above at its texel
// centres (st_gen_mipmap.c, util_gen_mipmap): every format llvmpipe renders to or
// writes as depth, which is every stored format here. Each destination texel samples
// the 2x2 texels under it at weights 1/2 (a dimension of 1 stays one texel), through
// the sampler llvmpipe uses for the format (texture/sample.hpp).
//
// The 8-bit sampler (unorm formats of at most 8 bits): avg(avg(a, b), avg(c, d)),
// avg(p, q) = p + ((128 (q - p) + 128) >> 8), pairs in x first.
bool eight_bit_generation(TexelFormat f) {
  switch (f) {
    case TexelFormat::rgba8:
    case TexelFormat::rgbx8:
    case TexelFormat::a8:
    case TexelFormat::l8:
    case TexelFormat::i8:
    case TexelFormat::l8a8: return true;
    default: return false;
  }
}

// The float sampler and the store (16-bit channels, 16- and 24-bit depth): each
// channel c * f32(1 / (2^n - 1)), lerped a + (b - a) / 2 in x, then in y (halving is
// exact, so fused or not alike), and written back by lp_build_clamped_float_to_
// unsigned_norm. Measured against Mesa: every texel of RGBA16, RGB16, L16, A16, I16,
// L16A16, DEPTH_COMPONENT16 and DEPTH_COMPONENT24 equal (tests/texture, "texture:
// GL_GENERATE_MIPMAP").
bool float_generation(TexelFormat f) {
  switch (f) {
    case TexelFormat::rgba16:
    case TexelFormat::rgbx16:
    case TexelFormat::a16:
    case TexelFormat::l16:
    case TexelFormat::i16:
    case TexelFormat::l16a16:
    case TexelFormat::z16:
    case TexelFormat::z24x8: return true;
    default: return false;
  }
}

// The packed colour formats: llvmpipe renders the blit to them through its
// "arithmetic" formats' store (lp_state_fs.c convert_from_blend_type): the colour as
// unorm8 (fields of at most 8 bits) or unorm16 (10-bit fields), then each field scaled
// down by scale_bits. Fields of at most 8 bits are sampled by the 8-bit sampler (each
// widened to 8 bits by replication, the 8-bit filter above); RGB10_A2 by the float
// sampler, stored to 16 bits as the 16-bit formats are.
bool packed8_generation(TexelFormat f) {
  switch (f) {
    case TexelFormat::l4a4:
    case TexelFormat::b5g6r5:
    case TexelFormat::b5g5r5x1:
    case TexelFormat::b5g5r5a1:
    case TexelFormat::b4g4r4x4:
    case TexelFormat::b4g4r4a4:
    case TexelFormat::b2g3r3: return true;
    default: return false;
  }
}
bool packed10_generation(TexelFormat f) { return f == TexelFormat::r10g10b10x2 || f == TexelFormat::r10g10b10a2; }

bool generates_mipmaps(TexelFormat f) {
  return eight_bit_generation(f) || float_generation(f) || packed8_generation(f) || packed10_generation(f) ||
         f == TexelFormat::z32;
}

// lp_state_fs.c scale_bits from src to dst < src bits: a shift where it drops no more
// bits than it keeps (4 bits through floats), else the rescale with a rounding term.
std::uint32_t float_to_unorm_lp(float v, int n);
std::uint32_t scale_bits_down(std::uint32_t v, int src, int dst) {
  if (dst >= src) return v;
  const int delta = src - dst;
  if (delta <= dst) {
    if (dst == 4) return float_to_unorm_lp(static_cast<float>(v) * (1.0f / static_cast<float>((1u << src) - 1u)), 4);
    return v >> delta;
  }
  return ((v >> dst) * ((1u << dst) - 1u) + (1u << (delta - 1))) >> delta;
}

// 32-bit depth: the float sampler reads the top 23 bits (lp_build_unsigned_norm_to_
// float beyond the mantissa: (v >> 9 | 1.0f) - 1, times f32(2^23 / (2^23 - 1))), and
// the depth write is lp_build_clamped_float_to_unsigned_norm at 32 bits: u = fptoui
// (z 2^31), then (u << 1) - (u >> 31).
float z32_to_float(std::uint32_t v) {
  const float scale = static_cast<float>(8388608.0 / 8388607.0);
  return (std::bit_cast<float>((v >> 9) | 0x3F800000u) - 1.0f) * scale;
}
std::uint32_t float_to_z32(float z) {
  z = std::clamp(z, 0.0f, 1.0f);
  const auto u = static_cast<std::uint32_t>(z * 2147483648.0f);
  return (u << 1) - (u >> 31);
}

int lerp_half(int p, int q) { return p + ((128 * (q - p) + 128) >> 8); }

// lp_build_clamped_float_to_unsigned_norm for n <= 24 bits: below 24, the magic
// addition that rounds v (2^n - 1) / 2^n into the mantissa's low n bits; at 24, the
// product rounded to nearest even.
std::uint32_t float_to_unorm_lp(float v, int n) {
  if (n < 24) {
    const float scale = static_cast<float>(static_cast<double>((1u << n) - 1u) / static_cast<double>(1u << n));
    const float bias = static_cast<float>(1u << (23 - n));
    const float m = v * scale + bias;
    std::uint32_t bits;
    std::memcpy(&bits, &m, 4);
    return bits & ((1u << n) - 1u);
  }
  return static_cast<std::uint32_t>(_mm_cvtss_si32(_mm_set_ss(v * 16777215.0f)));
}

// The channels of one texel: element i of an array format, field i of a packed one.
struct Channels {
  const pixel::PixelDesc& d;
  int bits(int i) const { return d.packed ? d.bits[std::size_t(i)] : pixel::elem_bytes(d.elem) * 8; }
  std::uint32_t get(const std::uint8_t* p, int i) const {
    if (d.packed) {
      std::uint32_t w = 0;
      std::memcpy(&w, p, std::size_t(pixel::elem_bytes(d.elem)));
      return (w >> d.shift[std::size_t(i)]) & ((1u << d.bits[std::size_t(i)]) - 1u);
    }
    std::uint32_t v = 0;
    const int b = pixel::elem_bytes(d.elem);
    std::memcpy(&v, p + i * b, std::size_t(b));
    return v;
  }
  void put(std::uint8_t* p, int i, std::uint32_t v) const {
    if (d.packed) {
      std::uint32_t w = 0;
      std::memcpy(&w, p, std::size_t(pixel::elem_bytes(d.elem)));
      const std::uint32_t mask = ((1u << d.bits[std::size_t(i)]) - 1u) << d.shift[std::size_t(i)];
      w = (w & ~mask) | ((v << d.shift[std::size_t(i)]) & mask);
      std::memcpy(p, &w, std::size_t(pixel::elem_bytes(d.elem)));
      return;
    }
    const int b = pixel::elem_bytes(d.elem);
    std::memcpy(p + i * b, &v, std::size_t(b));
  }
};

// The float filter on 16-bit words (the `sixteen` case of half_image) for four words of
// the new row at once, SSE2: `from` points at the eight words of row y0 and of row y1
// under them. The words are a texel's n channels (n = 1, 2 or 4), so the words a new
// word filters are the pattern's even and odd words (n = 1), pairs (2) or halves (4).
// The operations are the scalar ones, each as a single rounding, in the same order.
inline void half_words4(const std::uint16_t* r0, const std::uint16_t* r1, std::uint16_t* out, int n) {
  const __m128i zero = _mm_setzero_si128();
  const auto split = [&](__m128i v, __m128i& a, __m128i& b) {
    if (n == 1) {
      a = _mm_and_si128(v, _mm_set1_epi32(0xFFFF));
      b = _mm_srli_epi32(v, 16);
    } else if (n == 2) {
      a = _mm_unpacklo_epi16(_mm_shuffle_epi32(v, _MM_SHUFFLE(3, 1, 2, 0)), zero);
      b = _mm_unpackhi_epi16(_mm_shuffle_epi32(v, _MM_SHUFFLE(3, 1, 2, 0)), zero);
    } else {
      a = _mm_unpacklo_epi16(v, zero);
      b = _mm_unpackhi_epi16(v, zero);
    }
  };
  const __m128 k = _mm_set1_ps(1.0f / 65535.0f), half = _mm_set1_ps(0.5f);
  const auto lerp_half = [&](__m128 p, __m128 q) { return _mm_add_ps(p, _mm_mul_ps(half, _mm_sub_ps(q, p))); };
  __m128i a0, b0, a1, b1;
  split(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r0)), a0, b0);
  split(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r1)), a1, b1);
  const auto f = [&](__m128i v) { return _mm_mul_ps(_mm_cvtepi32_ps(v), k); };
  const __m128 top = lerp_half(f(a0), f(b0)), bottom = lerp_half(f(a1), f(b1));
  // float_to_unorm_lp(v, 16): v (2^16 - 1) / 2^16 + 2^7, the mantissa's low 16 bits.
  const float scale = static_cast<float>(65535.0 / 65536.0);
  const __m128 m = _mm_add_ps(_mm_mul_ps(lerp_half(top, bottom), _mm_set1_ps(scale)), _mm_set1_ps(128.0f));
  __m128i w = _mm_and_si128(_mm_castps_si128(m), _mm_set1_epi32(0xFFFF));
  w = _mm_shufflehi_epi16(_mm_shufflelo_epi16(w, _MM_SHUFFLE(3, 3, 2, 0)), _MM_SHUFFLE(3, 3, 2, 0));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_shuffle_epi32(w, _MM_SHUFFLE(3, 3, 2, 0)));
}

std::shared_ptr<TextureImage> half_image(const TextureImage& src) {
  auto dst = std::make_shared<TextureImage>();
  dst->border = src.border;
  dst->internal_format = src.internal_format;
  dst->base = src.base;
  dst->format = src.format;
  dst->width = std::max(src.width / 2, 1);
  dst->height = std::max(src.height / 2, 1);
  dst->depth = 1;
  dst->texels.assign(std::size_t(dst->width) * std::size_t(dst->height) * dst->texel_bytes(), 0);
  const std::size_t bytes = src.texel_bytes();
  const int sx = src.width > 1 ? 2 : 1, sy = src.height > 1 ? 2 : 1;
  const bool eight = eight_bit_generation(src.format);
  const bool packed8 = packed8_generation(src.format), packed10 = packed10_generation(src.format);
  const Channels ch{texel_format_info(src.format).desc};
  const auto half = [](float p, float q) { return p + 0.5f * (q - p); };
  // Channels of 16-bit words (RGBA16, L16, ...; not the packed depth formats).
  const bool sixteen = !eight && !ch.d.packed && ch.d.elem == pixel::Elem::u16 && ch.d.count <= 4 &&
                       bytes == 2 * std::size_t(ch.d.count);
  const float k16 = 1.0f / 65535.0f;
  const int n16 = sixteen ? ch.d.count : 0;
  for (int y = 0; y < dst->height; ++y) {
    const std::uint8_t* r0 = src.row(y * sy, 0);
    const std::uint8_t* r1 = src.row(y * sy + (sy - 1), 0);
    std::uint8_t* out = dst->row(y, 0);
    int x = 0;
    if (sx == 2 && (n16 == 1 || n16 == 2 || n16 == 4)) {
      // Four words of the new row at a time (the texture_generate_mipmap16 bench: 178
      // instructions a texel of RGBA16 before).
      const int words = dst->width * n16;
      for (int j = 0; j + 4 <= words; j += 4)
        half_words4(reinterpret_cast<const std::uint16_t*>(r0) + 2 * j, reinterpret_cast<const std::uint16_t*>(r1) + 2 * j,
                    reinterpret_cast<std::uint16_t*>(out) + j, n16);
      x = (words & ~3) / n16;
    }
    for (; x < dst->width; ++x) {
      if (eight) {
        for (std::size_t c = 0; c < bytes; ++c) {
          const std::size_t a = std::size_t(x * sx) * bytes + c, b = std::size_t(x * sx + (sx - 1)) * bytes + c;
          const int top = sx > 1 ? lerp_half(r0[a], r0[b]) : r0[a];
          const int bottom = sx > 1 ? lerp_half(r1[a], r1[b]) : r1[a];
          out[std::size_t(x) * bytes + c] = std::uint8_t(sy > 1 ? lerp_half(top, bottom) : top);
        }
        continue;
      }
      if (sixteen) {
        // The same operations on the channels as 16-bit words, without a per-channel
        // decode (the texture_generate_mipmap16 bench: 160 instructions a channel before).
        const int n = ch.d.count;
        const std::size_t a = std::size_t(x * sx) * std::size_t(n), b = std::size_t(x * sx + (sx - 1)) * std::size_t(n);
        std::uint16_t t0[4], t1[4], b0[4], b1[4], o[4];
        std::memcpy(t0, r0 + 2 * a, 2 * std::size_t(n));
        std::memcpy(t1, r0 + 2 * b, 2 * std::size_t(n));
        std::memcpy(b0, r1 + 2 * a, 2 * std::size_t(n));
        std::memcpy(b1, r1 + 2 * b, 2 * std::size_t(n));
        for (int c = 0; c < n; ++c) {
          const float top = half(float(t0[c]) * k16, float(t1[c]) * k16);
          const float bottom = half(float(b0[c]) * k16, float(b1[c]) * k16);
          o[c] = static_cast<std::uint16_t>(float_to_unorm_lp(half(top, bottom), 16));
        }
        std::memcpy(out + std::size_t(x) * bytes, o, 2 * std::size_t(n));
        continue;
      }
      const std::size_t a = std::size_t(x * sx) * bytes, b = std::size_t(x * sx + (sx - 1)) * bytes;
      if (packed8) {
        for (int c = 0; c < ch.d.count; ++c) {
          const int n = ch.bits(c);
          const auto texel = [&](const std::uint8_t* p) { return texture::widen8(ch.get(p, c), n); };
          const int top = sx > 1 ? lerp_half(texel(r0 + a), texel(r0 + b)) : texel(r0 + a);
          const int bottom = sx > 1 ? lerp_half(texel(r1 + a), texel(r1 + b)) : texel(r1 + a);
          const int v = sy > 1 ? lerp_half(top, bottom) : top;
          ch.put(out + std::size_t(x) * bytes, c, scale_bits_down(std::uint32_t(v), 8, n));
        }
        continue;
      }
      if (src.format == TexelFormat::z32) {
        const auto texel = [&](const std::uint8_t* p) { return z32_to_float(ch.get(p, 0)); };
        const float top = half(texel(r0 + a), texel(r0 + b)), bottom = half(texel(r1 + a), texel(r1 + b));
        ch.put(out + std::size_t(x) * bytes, 0, float_to_z32(half(top, bottom)));
        continue;
      }
      for (int c = 0; c < ch.d.count; ++c) {
        const int n = ch.bits(c);
        const float k = 1.0f / static_cast<float>((1u << n) - 1u);
        const auto texel = [&](const std::uint8_t* p) { return static_cast<float>(ch.get(p, c)) * k; };
        const float top = half(texel(r0 + a), texel(r0 + b));
        const float bottom = half(texel(r1 + a), texel(r1 + b));
        const float v = half(top, bottom);
        ch.put(out + std::size_t(x) * bytes, c, packed10 ? scale_bits_down(float_to_unorm_lp(v, 16), 16, n) : float_to_unorm_lp(v, n));
      }
    }
  }
  return dst;
}

// GL_GENERATE_MIPMAP of a compressed image as Mesa does it (mipmap.c
// generate_mipmap_compressed; llvmpipe cannot render into a compressed format): the
// base level decoded to 8-bit texels, each level the box filter of the one above in
// those texels (do_row: the sum of four truncated by 4, an edge of 1 counting twice),
// compressed as an upload of it.
template <typename Levels>
void generate_compressed_mipmaps(Levels& levels, GLint level, GLint max_level) {
  const TextureImage& base = *levels[std::size_t(level)];
  int w = base.width, h = base.height;
  // The base level as glGetTexImage reads it (Mesa reads it so).
  const std::shared_ptr<TextureImage> read_back = read_back_image(base);
  std::vector<std::uint8_t> rgba = rgba_texels(read_back ? *read_back : base, 0, 0, 0, w, h);
  for (GLint l = level + 1; l < kMaxTextureLevels && l <= max_level && (w > 1 || h > 1); ++l) {
    const int dw = std::max(1, w / 2), dh = std::max(1, h / 2);
    std::vector<std::uint8_t> next(std::size_t(dw) * std::size_t(dh) * 4);
    for (int j = 0; j < dh; ++j)
      for (int i = 0; i < dw; ++i) {
        const std::size_t x0 = std::size_t(2 * i < w ? 2 * i : 0), x1 = std::size_t(w > 1 ? 2 * i + 1 : 0);
        const std::size_t y0 = std::size_t(2 * j < h ? 2 * j : 0), y1 = std::size_t(h > 1 ? 2 * j + 1 : 0);
        const auto at = [&](std::size_t x, std::size_t y) { return rgba.data() + (y * std::size_t(w) + x) * 4; };
        for (int c = 0; c < 4; ++c)
          next[(std::size_t(j) * std::size_t(dw) + std::size_t(i)) * 4 + std::size_t(c)] =
              std::uint8_t((at(x0, y0)[c] + at(x1, y0)[c] + at(x0, y1)[c] + at(x1, y1)[c]) / 4);
      }
    auto img = std::make_shared<TextureImage>();
    img->width = dw, img->height = dh, img->depth = 1;
    img->internal_format = base.internal_format;
    img->base = base.base;
    img->format = base.format;
    img->compressed = base.compressed;
    img->texels.assign(std::size_t(dw) * std::size_t(dh) * img->texel_bytes(), 0);
    img->blocks = reused_storage(levels[std::size_t(l)].get(), *img);
    store_rgba_texels(*img, next.data(), 0, 0, 0, dw, dh);
    encode_blocks(*img, 0, 0, 0, dw, dh);
    levels[std::size_t(l)] = std::move(img);
    rgba = std::move(next);
    w = dw, h = dh;
  }
}

// After `level` of a 1D, 2D or cube-face image changed: the levels below it, when the
// object generates them (Mesa's check_gen_mipmap: at the base level, below MAX_LEVEL).
void generate_mipmaps(TextureObject& object, const ImageTarget& t, GLint level) {
  const TextureParams& p = object.params;
  if (!p.generate_mipmap || level != p.base_level || level >= p.max_level || t.target == TextureTarget::t3D) return;
  auto& levels = object.images[std::size_t(t.face)];
  const TextureImage* base = levels[std::size_t(level)].get();
  // Mesa cannot decompress ETC2 for it (mipmap.c generate_mipmap_compressed:
  // _mesa_decompress_image has no ETC2 case) and raises GL_OUT_OF_MEMORY; miniGL raises
  // it too and generates nothing (expected-differences.txt, etc2-generate-mipmap).
  if (base && base->compressed && !base->compressed->encode) {
    if (Context* ctx = current_context(); ctx && (base->width > 1 || base->height > 1))
      record_error(*ctx, GL_OUT_OF_MEMORY);
    return;
  }
  if (base && base->compressed && base->width > 0 && base->height > 0)
    return generate_compressed_mipmaps(levels, level, p.max_level);
  if (!base || !generates_mipmaps(base->format) || base->width == 0 || base->height == 0) return;
  for (GLint l = level + 1; l < kMaxTextureLevels && l <= p.max_level; ++l) {
    const TextureImage& above = *levels[std::size_t(l - 1)];
    if (above.width == 1 && above.height == 1) break;
    levels[std::size_t(l)] = half_image(above);
  }
}

}  // namespace

// --- Copies from the framebuffer (§ 3.8.2) ---

namespace {

// The colour (or depth) buffer's pixels (x, y) .. (x + w - 1, y + h - 1) into `img` at
// (x0, y0, z0), clipped to the framebuffer as Mesa clips them (texels whose source is
// outside keep their contents). Colour goes through RGBA/UNSIGNED_BYTE, the buffer's
// own format (R3_G3_B2 rounds otherwise in Mesa, by a rule not found yet: its
// thresholds are uneven, 24/255 to 1 but 43/255 to 0 in blue). Depth goes through
// normalized floats.
void copy_from_framebuffer(Context& ctx, TextureImage& img, int x0, int y0, int z0, std::int64_t x, std::int64_t y,
                           GLsizei w, GLsizei h) {
  api::flush(ctx);
  const Framebuffer& fb = ctx.framebuffer;
  if (!fb.attached()) return;
  const TexelFormatInfo& info = texel_format_info(img.format);
  const bool depth = img.base == GL_DEPTH_COMPONENT;
  const pixel::PixelDesc src = *pixel::client_desc(depth ? GL_DEPTH_COMPONENT : GL_RGBA, depth ? GL_FLOAT : GL_UNSIGNED_BYTE);
  const std::int64_t sx0 = std::max<std::int64_t>(x, 0), sx1 = std::min<std::int64_t>(x + w, fb.width());
  if (sx1 <= sx0) return;
  std::vector<float> depths(std::size_t(sx1 - sx0));
  for (GLsizei j = 0; j < h; ++j) {
    const std::int64_t fy = y + j;
    if (fy < 0 || fy >= fb.height()) continue;
    std::uint8_t* dst = img.row(y0 + j, z0) + std::size_t(x0 + (sx0 - x)) * img.texel_bytes();
    const std::uint8_t* row;
    if (depth) {
      const std::uint32_t* d = fb.depth_row(int(fy)) + sx0;
      for (std::size_t i = 0; i < depths.size(); ++i) depths[i] = float(double(d[i]) / fb.depth_max());
      row = reinterpret_cast<const std::uint8_t*>(depths.data());
    } else {
      row = reinterpret_cast<const std::uint8_t*>(fb.read_row(int(fy)) + sx0);
    }
    pixel::convert_row(src, row, info.desc, dst, std::size_t(sx1 - sx0));
  }
}

void copy_tex_image(int dims, GLenum target, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei width,
                    GLsizei height, GLint border) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = image_target(target, dims, Use::sub_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (border < 0 || border > 1) return record_error(*ctx, GL_INVALID_VALUE);
  // § 3.8.2: not 1, 2, 3 or 4; Mesa's errors are GL_INVALID_ENUM.
  const auto base = internal_format >= 1 && internal_format <= 4 ? std::nullopt : base_internal_format(GLint(internal_format));
  if (!base) return record_error(*ctx, GL_INVALID_ENUM);
  // Mesa's _mesa_source_buffer_exists: the depth buffer, or a colour read buffer (not GL_NONE).
  if (*base == GL_DEPTH_COMPONENT ? !ctx->framebuffer.has_depth() : ctx->read_buffer == GL_NONE)
    return record_error(*ctx, GL_INVALID_OPERATION);
  if (*base == GL_DEPTH_COMPONENT && t->target != TextureTarget::t1D && t->target != TextureTarget::t2D)
    return record_error(*ctx, GL_INVALID_OPERATION);
  const GLenum format = *base == GL_DEPTH_COMPONENT ? GL_DEPTH_COMPONENT : GL_RGBA;
  auto& slot = object_for(*ctx, *t).images[std::size_t(t->face)][std::size_t(level)];
  const auto before = slot;
  tex_image(tight_store(), dims, target, level, GLint(internal_format), width, dims > 1 ? height : 1, 1, border, format,
            GL_UNSIGNED_BYTE, nullptr);
  if (slot == before || !slot) return;  // an error was recorded
  // No client data to match: Mesa's table choice (format and type GL_NONE).
  auto img = std::make_shared<TextureImage>(*slot);
  if (!img->compressed) img->format = choose_texel_format(GLint(internal_format), GL_NONE, GL_NONE);
  img->texels.assign(std::size_t(img->width) * std::size_t(img->height) * img->texel_bytes(), 0);
  // The border is stripped as glTexImage strips it: the inside is read.
  copy_from_framebuffer(*ctx, *img, 0, 0, 0, std::int64_t(x) + border, std::int64_t(y) + (dims > 1 ? border : 0),
                        img->width, dims > 1 ? img->height : 1);
  if (img->compressed) encode_blocks(*img, 0, 0, 0, img->width, img->height);
  slot = std::move(img);
  generate_mipmaps(object_for(*ctx, *t), *t, level);
}

void copy_tex_sub_image(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x,
                        GLint y, GLsizei width, GLsizei height) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = image_target(target, dims, Use::sub_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (width < 0 || height < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (dims < 2) yoffset = 0, height = 1;
  if (dims < 3) zoffset = 0;
  auto& slot = object_for(*ctx, *t).images[std::size_t(t->face)][std::size_t(level)];
  if (!slot) return record_error(*ctx, GL_INVALID_OPERATION);
  const auto outside = [](GLint offset, GLsizei size, GLint extent) {
    return offset < 0 || std::int64_t(offset) + size > extent;
  };
  if (outside(xoffset, width, slot->width) || outside(yoffset, height, slot->height) || outside(zoffset, 1, slot->depth))
    return record_error(*ctx, GL_INVALID_VALUE);
  if (slot->compressed && !block_aligned(*slot->compressed, *slot, xoffset, yoffset, width, height))
    return record_error(*ctx, GL_INVALID_OPERATION);
  if (slot->compressed && !slot->compressed->encode) return record_error(*ctx, GL_INVALID_OPERATION);
  if (slot->base == GL_DEPTH_COMPONENT ? !ctx->framebuffer.has_depth() : ctx->read_buffer == GL_NONE)
    return record_error(*ctx, GL_INVALID_OPERATION);
  if (width == 0 || height == 0) return;
  release_images(*ctx);
  if (slot.use_count() > 1) slot = std::make_shared<TextureImage>(*slot);
  auto& img = const_cast<TextureImage&>(*slot);
  copy_from_framebuffer(*ctx, img, xoffset, yoffset, zoffset, x, y, width, height);
  if (img.compressed) encode_blocks(img, xoffset, yoffset, zoffset, width, height);
  generate_mipmaps(object_for(*ctx, *t), *t, level);
}

}  // namespace

MGLAPI void APIENTRY mglCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                       GLsizei width, GLint border) {
  MGL_COMPILE(mglCopyTexImage1D, target, level, internalformat, x, y, width, border);
  copy_tex_image(1, target, level, internalformat, x, y, width, 1, border);
}
MGLAPI void APIENTRY mglCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                       GLsizei width, GLsizei height, GLint border) {
  MGL_COMPILE(mglCopyTexImage2D, target, level, internalformat, x, y, width, height, border);
  copy_tex_image(2, target, level, internalformat, x, y, width, height, border);
}
MGLAPI void APIENTRY mglCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
  MGL_COMPILE(mglCopyTexSubImage1D, target, level, xoffset, x, y, width);
  copy_tex_sub_image(1, target, level, xoffset, 0, 0, x, y, width, 1);
}
MGLAPI void APIENTRY mglCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                          GLsizei width, GLsizei height) {
  MGL_COMPILE(mglCopyTexSubImage2D, target, level, xoffset, yoffset, x, y, width, height);
  copy_tex_sub_image(2, target, level, xoffset, yoffset, 0, x, y, width, height);
}
MGLAPI void APIENTRY mglCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                          GLint x, GLint y, GLsizei width, GLsizei height) {
  MGL_COMPILE(mglCopyTexSubImage3D, target, level, xoffset, yoffset, zoffset, x, y, width, height);
  copy_tex_sub_image(3, target, level, xoffset, yoffset, zoffset, x, y, width, height);
}

// --- Compressed images (§ 3.8.3; the formats of texture/compressed.hpp) ---

namespace {

// Mesa's compressed_tex_size: _mesa_format_image_size in 32-bit unsigned arithmetic, so
// that a negative size gives what Mesa compares imageSize with.
GLsizei mesa_image_size(const CompressedFormat& f, GLsizei w, GLsizei h, GLsizei d) {
  const std::uint32_t bw = f.block_width, bh = f.block_height;
  const std::uint32_t wb = (std::uint32_t(w) + bw - 1) / bw, hb = (std::uint32_t(h) + bh - 1) / bh;
  return GLsizei(wb * hb * std::uint32_t(d) * f.block_bytes);
}

// Mesa's order (teximage.c compressed_texture_error_check, then teximage): the target,
// whether it may be compressed (2D and cube maps: no 1D or 3D texture of these
// formats), the format, the level, the border (GL_INVALID_OPERATION), imageSize, then
// the dimensions as glTexImage checks them.
void compressed_image(int dims, GLenum target, GLint level, GLenum internal_format, GLsizei width, GLsizei height,
                      GLsizei depth, GLint border, GLsizei size, const void* data) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const auto t = image_target(target, dims, Use::tex_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (t->target != TextureTarget::t2D && t->target != TextureTarget::cube) return record_error(*ctx, GL_INVALID_ENUM);
  const CompressedFormat* f = compressed_format(GLint(internal_format));
  if (!f) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (border != 0) return record_error(*ctx, GL_INVALID_OPERATION);
  if (dims < 3) depth = 1;
  if (mesa_image_size(*f, width, height, depth) != size) return record_error(*ctx, GL_INVALID_VALUE);
  const GLint limit = max_size(t->target) >> level;
  bool fits = width >= 0 && height >= 0 && width <= limit && height <= limit && power_of_two_size(width, 0) &&
              power_of_two_size(height, 0);
  if (t->target == TextureTarget::cube && width != height) fits = false;
  TextureObject& object = object_for(*ctx, *t);
  auto& slot = object.images[std::size_t(t->face)][std::size_t(level)];
  auto img = std::make_shared<TextureImage>();
  if (t->proxy && !fits) {
    img->internal_format = 0;
    img->base = 0;
    slot = std::move(img);
    return;
  }
  if (!fits) return record_error(*ctx, GL_INVALID_VALUE);
  img->width = width;
  img->height = height;
  img->depth = 1;
  img->internal_format = GLint(internal_format);
  img->base = f->base;
  img->format = f->decoded;
  img->compressed = f;
  if (t->proxy) {
    slot = std::move(img);
    return;
  }
  try {
    // Every texel is decoded below, so they need no zeroing: the image this one replaces
    // gives its storage when nothing else holds it and it is the same size (a level
    // re-specified each frame pays neither an allocation nor a memset).
    if (data && size > 0)
      img->blocks.assign(static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
    else
      img->blocks.assign(std::size_t(size), 0);
    const std::size_t texel_bytes = std::size_t(width) * std::size_t(height) * img->texel_bytes();
    if (slot && slot.use_count() == 1 && slot->texels.size() == texel_bytes) {
      img->texels = std::move(const_cast<TextureImage&>(*slot).texels);
    } else {
      img->texels.assign(texel_bytes, 0);
    }
  } catch (const std::bad_alloc&) {
    return record_error(*ctx, GL_OUT_OF_MEMORY);
  }
  decode_blocks(*img, 0, 0, 0, width, height);
  slot = std::move(img);
  generate_mipmaps(object, *t, level);
}

// Mesa's order (compressed_subtexture_target_check, compressed_subtexture_error_check):
// the target (no 1D compressed texture; 3D: GL_INVALID_OPERATION for these formats),
// the format (GL_INVALID_ENUM for a generic compressed one, GL 2.1 and later say so,
// else GL_INVALID_OPERATION), the level, imageSize, the image and its format, negative
// sizes, the region (inside the image, on block boundaries).
void compressed_sub_image(int dims, GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height,
                          GLsizei depth, GLenum format, GLsizei size, const void* data) {
  Context* ctx = api::context_changing(dirty::kRaster);
  if (!ctx) return;
  const bool face = target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
  if (dims == 3 && target == GL_TEXTURE_3D) return record_error(*ctx, GL_INVALID_OPERATION);
  if (dims != 2 || (target != GL_TEXTURE_2D && !face)) return record_error(*ctx, GL_INVALID_ENUM);
  const CompressedFormat* f = compressed_format(GLint(format));
  if (!f) {
    const bool generic = format == GL_COMPRESSED_ALPHA || format == GL_COMPRESSED_LUMINANCE ||
                         format == GL_COMPRESSED_LUMINANCE_ALPHA || format == GL_COMPRESSED_INTENSITY ||
                         format == GL_COMPRESSED_RGB || format == GL_COMPRESSED_RGBA;
    return record_error(*ctx, generic ? GL_INVALID_ENUM : GL_INVALID_OPERATION);
  }
  const auto t = image_target(target, dims, Use::sub_image);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  if (mesa_image_size(*f, width, height, 1) != size) return record_error(*ctx, GL_INVALID_VALUE);
  auto& slot = object_for(*ctx, *t).images[std::size_t(t->face)][std::size_t(level)];
  if (!slot) return record_error(*ctx, GL_INVALID_OPERATION);
  if (slot->internal_format != GLint(format)) return record_error(*ctx, GL_INVALID_OPERATION);
  if (width < 0 || height < 0 || depth < 0) return record_error(*ctx, GL_INVALID_VALUE);
  if (x < 0 || std::int64_t(x) + width > slot->width || y < 0 || std::int64_t(y) + height > slot->height)
    return record_error(*ctx, GL_INVALID_VALUE);
  if (!block_aligned(*f, *slot, x, y, width, height)) return record_error(*ctx, GL_INVALID_OPERATION);
  if (!data || width == 0 || height == 0) return;
  release_images(*ctx);
  if (slot.use_count() > 1) slot = std::make_shared<TextureImage>(*slot);
  auto& img = const_cast<TextureImage&>(*slot);
  // The given blocks, row by row, into the image's.
  const std::size_t across = std::size_t((img.width + f->block_width - 1) / f->block_width);
  const std::size_t row = std::size_t((width + f->block_width - 1) / f->block_width) * f->block_bytes;
  const auto* src = static_cast<const std::uint8_t*>(data);
  for (int by = 0; by * f->block_height < height; ++by)
    std::memcpy(img.blocks.data() + ((std::size_t(y / f->block_height + by)) * across + std::size_t(x / f->block_width)) *
                                        f->block_bytes,
                src + std::size_t(by) * row, row);
  decode_blocks(img, x, y, 0, width, height);
  generate_mipmaps(object_for(*ctx, *t), *t, level);
}

// The bytes a compiled glCompressedTexImage copies (§ 5.4: the image is taken at
// compile time, as Mesa's list compiler takes imageSize bytes); a negative size copies
// nothing and fails at execution with GL_INVALID_VALUE, as it would outside a list.
std::size_t compiled_size(GLsizei size) { return size > 0 ? std::size_t(size) : 0; }

}  // namespace

MGLAPI void APIENTRY mglCompressedTexImage1D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                             GLint border, GLsizei size, const void* data) {
  MGL_COMPILE(mglCompressedTexImage1D, target, level, internalformat, width, border, size,
              lists::copy_bytes(data, compiled_size(size)));
  compressed_image(1, target, level, internalformat, width, 1, 1, border, size, data);
}
MGLAPI void APIENTRY mglCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                             GLsizei height, GLint border, GLsizei size, const void* data) {
  MGL_COMPILE(mglCompressedTexImage2D, target, level, internalformat, width, height, border, size,
              lists::copy_bytes(data, compiled_size(size)));
  compressed_image(2, target, level, internalformat, width, height, 1, border, size, data);
}
MGLAPI void APIENTRY mglCompressedTexImage3D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                                             GLsizei height, GLsizei depth, GLint border, GLsizei size,
                                             const void* data) {
  MGL_COMPILE(mglCompressedTexImage3D, target, level, internalformat, width, height, depth, border, size,
              lists::copy_bytes(data, compiled_size(size)));
  compressed_image(3, target, level, internalformat, width, height, depth, border, size, data);
}
MGLAPI void APIENTRY mglCompressedTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                                GLenum format, GLsizei size, const void* data) {
  MGL_COMPILE(mglCompressedTexSubImage1D, target, level, xoffset, width, format, size,
              lists::copy_bytes(data, compiled_size(size)));
  compressed_sub_image(1, target, level, xoffset, 0, width, 1, 1, format, size, data);
}
MGLAPI void APIENTRY mglCompressedTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                                GLsizei width, GLsizei height, GLenum format, GLsizei size,
                                                const void* data) {
  MGL_COMPILE(mglCompressedTexSubImage2D, target, level, xoffset, yoffset, width, height, format, size,
              lists::copy_bytes(data, compiled_size(size)));
  compressed_sub_image(2, target, level, xoffset, yoffset, width, height, 1, format, size, data);
}
MGLAPI void APIENTRY mglCompressedTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                                GLint zoffset, GLsizei width, GLsizei height, GLsizei depth,
                                                GLenum format, GLsizei size, const void* data) {
  MGL_COMPILE(mglCompressedTexSubImage3D, target, level, xoffset, yoffset, zoffset, width, height, depth, format,
              size, lists::copy_bytes(data, compiled_size(size)));
  (void)zoffset;
  compressed_sub_image(3, target, level, xoffset, yoffset, width, height, depth, format, size, data);
}
MGLAPI void APIENTRY mglGetCompressedTexImage(GLenum target, GLint level, void* img) {
  Context* ctx = api::context_outside_begin_end();
  if (!ctx) return;
  const auto t = image_target(target, 0, Use::get_image);
  if (!t) return record_error(*ctx, GL_INVALID_ENUM);
  if (level < 0 || level >= max_levels(t->target)) return record_error(*ctx, GL_INVALID_VALUE);
  // An image stored uncompressed has no compressed form, an absent one neither (§ 6.1.4;
  // Mesa answers an absent 1D or 2D level GL_INVALID_VALUE and an absent cube face or 3D
  // level nothing, from glGetTextureSubImage's dimension checks). The blocks are
  // written tightly: GL 1.5 has no pack state for compressed images.
  const TextureImage* image = level_image(*ctx, *t, level);
  if (!image || !image->compressed) return record_error(*ctx, GL_INVALID_OPERATION);
  if (img && !image->blocks.empty()) std::memcpy(img, image->blocks.data(), image->blocks.size());
}
