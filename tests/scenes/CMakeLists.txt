# Built-in scenes: the core pipeline (core_scenes.cpp), coverage batches
# (coverage_scenes.cpp), smooth, depth-tested scenes (smooth_depth_scenes.cpp) and line and
# point batches (line_scenes.cpp), lighting and the colour sum (lighting_scenes.cpp).
# mgl_core_scenes is an INTERFACE target carrying both compilations of every scene:
# linking it puts the scene objects, miniGL (static) and libOSMesa on the consumer's
# link line, so every scene registers. Used by the render tests and the gallery.
add_library(mgl_core_scenes INTERFACE)
mgl_add_scenes(mgl_core_scenes core_scenes.cpp coverage_scenes.cpp smooth_depth_scenes.cpp line_scenes.cpp
  blend_scenes.cpp lighting_scenes.cpp smooth_scenes.cpp array_scenes.cpp list_scenes.cpp
  piece_scenes.cpp random_state_scenes.cpp finding_scenes.cpp texture_scenes.cpp eval_scenes.cpp
  fragment_scenes.cpp bitmap_scenes.cpp accum_scenes.cpp pixel_scenes.cpp)
