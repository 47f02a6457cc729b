#include "texture/compressed.hpp"

#include "texture/codecs.hpp"
#include "texture/etc2.hpp"
#include "texture/fxt1.hpp"
#include "texture/image.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace mgl {

namespace {

// Mesa's order of GL_COMPRESSED_TEXTURE_FORMATS (texcompress.c
// _mesa_get_compressed_formats): FXT1, then S3TC DXT1 RGB, DXT3, DXT5, then the ETC2
// and EAC formats; DXT1 RGBA is accepted but not listed ("all transparent pixels become
// black"), and so are the formats Mesa has for generic storage only here (LATC).
constexpr CompressedFormat kFormats[] = {
    // format, base, block w h bytes, listed, fits_8unorm, decoded, bits R G B A L I, codecs
    // FXT1: llvmpipe samples it through util_format's float fetch (not 8-bit).
    {GL_COMPRESSED_RGB_FXT1_3DFX, GL_RGB, 8, 4, 16, true, false, TexelFormat::rgbx8, 4, 4, 4, 0, 0, 0,
     fxt1::decode_block_rgb, fxt1::encode_rgb},
    {GL_COMPRESSED_RGBA_FXT1_3DFX, GL_RGBA, 8, 4, 16, true, false, TexelFormat::rgba8, 4, 4, 4, 1, 0, 0,
     fxt1::decode_block_rgba, fxt1::encode_rgba},
    {GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_RGB, 4, 4, 8, true, true, TexelFormat::rgbx8, 4, 4, 4, 0, 0, 0,
     codec::decode_dxt1_rgb, codec::encode_dxt1_rgb},
    {GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_RGBA, 4, 4, 16, true, true, TexelFormat::rgba8, 4, 4, 4, 4, 0, 0,
     codec::decode_dxt3, codec::encode_dxt3},
    {GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_RGBA, 4, 4, 16, true, true, TexelFormat::rgba8, 4, 4, 4, 4, 0, 0,
     codec::decode_dxt5, codec::encode_dxt5},
    // ETC2 and EAC (texture/etc2.hpp): stored decoded as RGBA8 (sampled by the 8-bit
    // path) or R16 / R16G16 (the float path); no online compression. Their bases RED
    // and RG act as RGB in the texture environments (texstate.c), as `decoded` reads.
    {GL_COMPRESSED_RGB8_ETC2, GL_RGB, 4, 4, 8, true, true, TexelFormat::rgbx8, 8, 8, 8, 0, 0, 0,
     etc2::decode_block_rgb8, nullptr},
    {GL_COMPRESSED_RGBA8_ETC2_EAC, GL_RGBA, 4, 4, 16, true, true, TexelFormat::rgba8, 8, 8, 8, 8, 0, 0,
     etc2::decode_block_rgba8_eac, nullptr},
    {GL_COMPRESSED_R11_EAC, GL_RGB, 4, 4, 8, true, false, TexelFormat::r16, 11, 0, 0, 0, 0, 0, nullptr, nullptr,
     nullptr, etc2::decode_block_r11},
    {GL_COMPRESSED_RG11_EAC, GL_RGB, 4, 4, 16, true, false, TexelFormat::rg16, 11, 11, 0, 0, 0, 0, nullptr, nullptr,
     nullptr, etc2::decode_block_rg11},
    {GL_COMPRESSED_SIGNED_R11_EAC, GL_RGB, 4, 4, 8, true, false, TexelFormat::r16_snorm, 11, 0, 0, 0, 0, 0, nullptr,
     nullptr, nullptr, etc2::decode_block_signed_r11},
    {GL_COMPRESSED_SIGNED_RG11_EAC, GL_RGB, 4, 4, 16, true, false, TexelFormat::rg16_snorm, 11, 11, 0, 0, 0, 0,
     nullptr, nullptr, nullptr, etc2::decode_block_signed_rg11},
    {GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2, GL_RGBA, 4, 4, 8, true, true, TexelFormat::rgba8, 8, 8, 8, 1, 0, 0,
     etc2::decode_block_rgb8_punchthrough_a1, nullptr},
    {GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_RGBA, 4, 4, 8, false, true, TexelFormat::rgba8, 4, 4, 4, 4, 0, 0,
     codec::decode_dxt1_rgba, codec::encode_dxt1_rgba},
    {GL_COMPRESSED_LUMINANCE_LATC1_EXT, GL_LUMINANCE, 4, 4, 8, false, true, TexelFormat::l8, 0, 0, 0, 0, 8, 0,
     codec::decode_latc1, codec::encode_latc1},
    {GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT, GL_LUMINANCE_ALPHA, 4, 4, 16, false, true, TexelFormat::l8a8, 0, 0, 0, 8,
     8, 0, codec::decode_latc2, codec::encode_latc2, codec::read_latc2},
};

}  // namespace

std::span<const CompressedFormat> compressed_formats() { return kFormats; }

const CompressedFormat* compressed_format(GLint internal_format) {
  for (const CompressedFormat& f : kFormats)
    if (GLint(f.internal_format) == internal_format) return &f;
  return nullptr;
}

const CompressedFormat* generic_storage(GLint internal_format) {
  switch (internal_format) {
    case GL_COMPRESSED_RGB: return compressed_format(GL_COMPRESSED_RGB_S3TC_DXT1_EXT);
    case GL_COMPRESSED_RGBA: return compressed_format(GL_COMPRESSED_RGBA_S3TC_DXT5_EXT);
    case GL_COMPRESSED_LUMINANCE: return compressed_format(GL_COMPRESSED_LUMINANCE_LATC1_EXT);
    case GL_COMPRESSED_LUMINANCE_ALPHA: return compressed_format(GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT);
    default: return nullptr;
  }
}

namespace {

std::size_t block_offset(const TextureImage& img, int bx, int by, int z) {
  const CompressedFormat& f = *img.compressed;
  const std::size_t across = std::size_t((img.width + f.block_width - 1) / f.block_width);
  const std::size_t down = std::size_t((img.height + f.block_height - 1) / f.block_height);
  return ((std::size_t(z) * down + std::size_t(by)) * across + std::size_t(bx)) * f.block_bytes;
}

}  // namespace

std::vector<std::uint8_t> rgba_texels(const TextureImage& img, int x, int y, int z, int w, int h) {
  const std::size_t texel = img.texel_bytes();
  std::vector<std::uint8_t> rgba(std::size_t(w) * std::size_t(h) * 4);
  for (int j = 0; j < h; ++j) {
    const std::uint8_t* c = img.row(y + j, z) + std::size_t(x) * texel;
    std::uint8_t* o = rgba.data() + std::size_t(j) * std::size_t(w) * 4;
    if (img.format == TexelFormat::rgba8) {
      std::memcpy(o, c, std::size_t(w) * 4);
      continue;
    }
    if (img.format == TexelFormat::rgbx8) {  // the common case outside the switch
      for (int i = 0; i < w; ++i, c += 4, o += 4) o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = 0xFF;
      continue;
    }
    for (int i = 0; i < w; ++i, c += texel, o += 4) {
      switch (img.format) {
        case TexelFormat::l8: o[0] = o[1] = o[2] = c[0], o[3] = 0xFF; break;
        case TexelFormat::l8a8: o[0] = o[1] = o[2] = c[0], o[3] = c[1]; break;
        case TexelFormat::rgbx8: o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = 0xFF; break;
        default: std::memcpy(o, c, 4); break;
      }
    }
  }
  return rgba;
}

void store_rgba_texels(TextureImage& img, const std::uint8_t* rgba, int x, int y, int z, int w, int h) {
  const std::size_t texel = img.texel_bytes();
  for (int j = 0; j < h; ++j) {
    std::uint8_t* o = img.row(y + j, z) + std::size_t(x) * texel;
    const std::uint8_t* c = rgba + std::size_t(j) * std::size_t(w) * 4;
    if (img.format == TexelFormat::rgba8) {
      std::memcpy(o, c, std::size_t(w) * 4);
      continue;
    }
    if (img.format == TexelFormat::rgbx8) {
      for (int i = 0; i < w; ++i, o += 4, c += 4) o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = 0xFF;
      continue;
    }
    for (int i = 0; i < w; ++i, o += texel, c += 4) {
      switch (img.format) {
        case TexelFormat::l8: o[0] = c[0]; break;
        case TexelFormat::l8a8: o[0] = c[0], o[1] = c[3]; break;
        case TexelFormat::rgbx8: o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = 0xFF; break;
        default: std::memcpy(o, c, 4); break;
      }
    }
  }
}

namespace {

// Blocks decoded straight into 16-bit texels (EAC R11, RG11).
void decode_raw(const CompressedFormat& f, TextureImage& img, int x, int y, int z, int w, int h) {
  const std::size_t texel = img.texel_bytes(), stride = img.row_bytes();
  std::uint8_t* const slice = img.row(0, z);
  std::uint8_t texels[16 * 4];
  for (int by = y / 4; by * 4 < std::min(y + h, img.height); ++by) {
    const std::uint8_t* block = img.blocks.data() + block_offset(img, x / 4, by, z);
    for (int bx = x / 4; bx * 4 < std::min(x + w, img.width); ++bx, block += f.block_bytes) {
      f.decode_raw(block, texels);
      const std::size_t nx = std::size_t(std::min(4, img.width - 4 * bx)) * texel;
      std::uint8_t* at = slice + std::size_t(4 * by) * stride + std::size_t(4 * bx) * texel;
      for (int j = 0; j < 4 && 4 * by + j < img.height; ++j)
        std::memcpy(at + std::size_t(j) * stride, texels + std::size_t(4 * j) * texel, nx);
    }
  }
}

void decode_with(DecodeBlock decode, TextureImage& img, int x, int y, int z, int w, int h) {
  const CompressedFormat& f = *img.compressed;
  if (f.decode_raw) return decode_raw(f, img, x, y, z, w, h);
  const int bw = f.block_width, bh = f.block_height;
  // The image's geometry once, not per row (row() looks the texel size up).
  const bool rgba8 = img.format == TexelFormat::rgba8, rgbx8 = img.format == TexelFormat::rgbx8;
  const std::size_t stride = img.row_bytes();
  std::uint8_t* const slice = img.row(0, z);
  std::uint8_t rgba[32][4];
  for (int by = y / bh; by * bh < std::min(y + h, img.height); ++by) {
    const std::uint8_t* block = img.blocks.data() + block_offset(img, x / bw, by, z);
    for (int bx = x / bw; bx * bw < std::min(x + w, img.width); ++bx, block += f.block_bytes) {
      decode(block, rgba);
      const int x0 = bx * bw, y0 = by * bh;
      const int nx = std::min(bw, img.width - x0);
      const int ny = std::min(bh, img.height - y0);
      if (rgbx8) {
        // RGBX8 stores alpha 255 whatever the decoder gave.
        for (int k = 0; k < bw * bh; ++k) rgba[k][3] = 0xFF;
      } else if (!rgba8) {
        for (int j = 0; j < ny; ++j) store_rgba_texels(img, rgba[j * bw], x0, y0 + j, z, nx, 1);
        continue;
      }
      std::uint8_t* at = slice + std::size_t(y0) * stride + std::size_t(x0) * 4;
      if (nx == 4)
        for (int j = 0; j < ny; ++j) std::memcpy(at + std::size_t(j) * stride, rgba[j * bw], 16);
      else
        for (int j = 0; j < ny; ++j) std::memcpy(at + std::size_t(j) * stride, rgba[j * bw], std::size_t(nx) * 4);
    }
  }
}

}  // namespace

void decode_blocks(TextureImage& img, int x, int y, int z, int w, int h) {
  decode_with(img.compressed->decode, img, x, y, z, w, h);
}

std::shared_ptr<TextureImage> read_back_image(const TextureImage& img) {
  if (!img.compressed || !img.compressed->read_back) return nullptr;
  auto copy = std::make_shared<TextureImage>(img);
  for (int z = 0; z < copy->depth; ++z) decode_with(img.compressed->read_back, *copy, 0, 0, z, copy->width, copy->height);
  return copy;
}

void encode_blocks(TextureImage& img, int x, int y, int z, int w, int h) {
  const CompressedFormat& f = *img.compressed;
  if (w <= 0 || h <= 0) return;
  const bool whole = x == 0 && y == 0 && w == img.width && h == img.height;
  if (whole && img.format == TexelFormat::rgba8) {
    // A whole RGBA8 slice is already what the compressor reads (no copy).
    f.encode(img.row(0, z), w, h, img.blocks.data() + block_offset(img, 0, 0, z));
    return decode_blocks(img, x, y, z, w, h);
  }
  const std::vector<std::uint8_t> rgba = rgba_texels(img, x, y, z, w, h);
  const int bw = f.block_width, bh = f.block_height;
  const int across = (w + bw - 1) / bw, down = (h + bh - 1) / bh;
  const std::size_t row_bytes = std::size_t(across) * f.block_bytes;
  if (whole) {
    // A whole slice: its blocks are the compressor's output as laid out.
    f.encode(rgba.data(), w, h, img.blocks.data() + block_offset(img, 0, 0, z));
    return decode_blocks(img, x, y, z, w, h);
  }
  // The compressor writes in place and leaves a byte alone here and there (DXT5's
  // alpha of a block only 0 or only 255): it keeps what the storage held.
  std::vector<std::uint8_t> blocks(std::size_t(down) * row_bytes);
  for (int by = 0; by < down; ++by)
    std::memcpy(blocks.data() + std::size_t(by) * row_bytes, img.blocks.data() + block_offset(img, x / bw, y / bh + by, z),
                row_bytes);
  f.encode(rgba.data(), w, h, blocks.data());
  for (int by = 0; by < down; ++by)
    std::memcpy(img.blocks.data() + block_offset(img, x / bw, y / bh + by, z), blocks.data() + std::size_t(by) * row_bytes,
                row_bytes);
  decode_blocks(img, x, y, z, w, h);
}

}  // namespace mgl
