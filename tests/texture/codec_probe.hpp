// Compressed-texture jobs run through one side's GL (codec_probe.cpp is compiled twice,
// against miniGL's headers and against Mesa's), side-neutrally declared so that
// codec_test.cpp can compare either side with miniGL's codecs called directly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mgl::codec_probe {

struct Job {
  unsigned internal_format = 0;
  int width = 0, height = 0;
  // An upload: glCompressedTexImage2D of `data` (true), or glTexImage2D of `data` as
  // GL_RGBA / GL_UNSIGNED_BYTE rows (false). Unpack and pack alignment 1.
  bool compressed = false;
  std::vector<std::uint8_t> data;
  // What glGetTexImage reads back (nothing when read_bytes is 0).
  unsigned read_format = 0, read_type = 0;
  std::size_t read_bytes = 0;

  // Results: the upload's error, GL_TEXTURE_COMPRESSED_IMAGE_SIZE and the bytes of
  // glGetCompressedTexImage (when the image is compressed), glGetTexImage's texels.
  unsigned error = 0;
  int compressed_size = 0;
  std::vector<std::uint8_t> compressed_bytes, texels;
};

namespace minigl {
void run(std::vector<Job>& jobs);
}
namespace mesa {
void run(std::vector<Job>& jobs);
}

}  // namespace mgl::codec_probe
