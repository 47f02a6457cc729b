// The block codecs of the compressed formats (texture/compressed.hpp), one file per
// family: s3tc.cpp (DXT1, DXT3, DXT5, and LATC1 and LATC2, whose blocks are DXT5's alpha
// block). Each decoder produces
// what llvmpipe's gallivm fetch produces for a texel; each encoder the bytes Mesa's
// compressor writes.
#pragma once

#include <cstdint>

namespace mgl::codec {

// S3TC (EXT_texture_compression_s3tc): gallivm's lp_bld_format_s3tc.c decode, Mesa's
// texcompress_s3tc_tmp.h compressor.
void decode_dxt1_rgb(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_dxt1_rgba(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_dxt3(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_dxt5(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void encode_dxt1_rgb(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);
void encode_dxt1_rgba(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);
void encode_dxt3(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);
void encode_dxt5(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);

// LATC (EXT_texture_compression_latc): gallivm's latc1/latc2_to_rgba_aos, Mesa's
// texcompress_rgtc_tmp.h compressor of the luminance (red) and alpha channels.
void decode_latc1(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void decode_latc2(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
// What glGetTexImage reads from LATC2: Mesa's C decoder (u_format_rgtc.c).
void read_latc2(const std::uint8_t* block, std::uint8_t (*rgba)[4]);
void encode_latc1(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);
void encode_latc2(const std::uint8_t* rgba, int width, int height, std::uint8_t* blocks);

}  // namespace mgl::codec
