// The texture sequences (diff_texture_*.cpp) and what they share. Include after
// <GL/gl.h>.
#pragma once

#include "../api/diff_util.hpp"

#include <string>

namespace mgl::apitest::MGL_SCENE_SIDE {

void texture_defaults(Env&);
void texture_objects(Env&);
void texture_priorities(Env&);
void texture_parameters(Env&);
void texture_environment(Env&);
void texture_coordinate_generation(Env&);
void texture_units(Env&);
void texture_image_formats(Env&);
void texture_image_depth_formats(Env&);
void texture_image_errors(Env&);
void texture_proxies(Env&);
void texture_sub_image_and_queries(Env&);
void texture_pixel_store(Env&);
void texture_attrib_stack(Env&);
void texture_display_lists(Env&);
void texture_copy_images(Env&);
void texture_generate_mipmap(Env&);
void texture_compressed(Env&);
void texture_compressed_uploads(Env&);
void texture_compressed_blocks(Env&);
void texture_compressed_mipmaps_and_lists(Env&);
void fog_state(Env&);

}  // namespace mgl::apitest::MGL_SCENE_SIDE
