// The table of texture sequences and their runner (the driver, tests/api/
// differential_test.cpp, reaches it through api_log.hpp). Compiled twice, against
// miniGL's headers and Mesa's.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include "texture_sequences.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mgl::apitest::MGL_SCENE_SIDE {

const std::vector<Sequence>& sequences() {
  static const std::vector<Sequence> table = {
      {"texture: defaults and limits", "[texture][state]", texture_defaults, {}},
      {"texture: glGenTextures, glBindTexture, glDeleteTextures, glIsTexture", "[texture][errors]", texture_objects, {}},
      {"texture: glPrioritizeTextures and glAreTexturesResident", "[texture][errors]", texture_priorities, {}},
      {"texture: glTexParameter values and errors", "[texture][errors]", texture_parameters, {}},
      {"texture: glTexEnv values and errors", "[texture][errors]", texture_environment, {}},
      {"texture: glTexGen values and errors", "[texture][errors]", texture_coordinate_generation, {}},
      {"texture: units, enables and bindings", "[texture][state]", texture_units, {}},
      {"texture: internal formats from every format and type and read back", "[texture][images]", texture_image_formats, {}},
      {"texture: glTexImage errors and borders and cube faces", "[texture][errors]", texture_image_errors, {}},
      {"texture: proxy targets", "[texture][errors]", texture_proxies, {}},
      {"texture: glTexSubImage and the image queries", "[texture][errors]", texture_sub_image_and_queries, {}},
      {"texture: unpack and pack rules", "[texture][images]", texture_pixel_store, {}},
      {"texture: attribute stacks", "[texture][state]", texture_attrib_stack, {}},
      {"texture: display lists", "[texture][lists]", texture_display_lists, {}},
      {"texture: glCopyTexImage and glCopyTexSubImage", "[texture][copy]", texture_copy_images, {}},
      {"texture: GL_GENERATE_MIPMAP", "[texture][images]", texture_generate_mipmap, {}},
      {"texture: compressed images, formats and errors", "[texture][errors]", texture_compressed, {}},
      {"texture: S3TC compressor from uncompressed uploads", "[texture][compressed]", texture_compressed_uploads, {}},
      {"texture: S3TC decoder, compressed sub-images", "[texture][compressed]", texture_compressed_blocks, {}},
      {"texture: compressed mipmaps, cube faces, lists and proxies", "[texture][compressed]",
       texture_compressed_mipmaps_and_lists, {}},
      {"texture: depth formats uploaded and read back", "[texture][images]", texture_image_depth_formats, {}},
      {"fog: glFog values and errors, GL_FOG_BIT, lists, texture matrices per unit", "[fog][errors]", fog_state, {}},
  };
  return table;
}

bool run(const std::string& name, Log& log) {
  for (const Sequence& s : sequences()) {
    if (name != s.name) continue;
    const SequenceConfig& c = s.config;
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(c.width) * c.height * 4, 0);
    Env env{log, buffer, c.width, c.height};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, c.depth_bits, c.stencil_bits, c.accum_bits, nullptr);
    if (!ctx) return false;
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, c.width, c.height)) {
      OSMesaDestroyContext(ctx);
      return false;
    }
    s.fn(env);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return true;
  }
  return false;
}

}  // namespace mgl::apitest::MGL_SCENE_SIDE
