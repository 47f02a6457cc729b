// The benchmark's view of one implementation ("side"): an OSMesa context on its own
// buffer and the workloads, as plain C++ with no GL types. bench_side.cpp holds the GL
// code and is compiled twice, once against miniGL's headers and once against Mesa's,
// so the two sides run exactly the same calls; this header must therefore stay free of
// any GL header, because the driver that includes it sees both sides at once.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace mgl::bench {

struct WorkloadInfo {
  std::string_view name;
  std::string_view description;
};

// The workloads, in the order the bench runs them. Each frame is glClear(colour|depth),
// the workload's draw calls, then glFinish.
inline constexpr std::array<WorkloadInfo, 43> kWorkloads = {{
    {"clear", "glClear of colour+depth only"},
    {"quads_flat", "20 overlapping full-screen depth-tested quads, flat colour"},
    {"quads_flat_depth16", "the quads of 'quads_flat' in a context with a 16-bit depth buffer (no stencil)"},
    {"quads_smooth", "20 overlapping full-screen depth-tested quads, smooth colour"},
    {"quads_blended", "20 overlapping full-screen quads, smooth colour and alpha, GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA"},
    {"quads_smooth_saturate", "the quads of 'quads_blended' under GL_POLYGON_SMOOTH, GL_SRC_ALPHA_SATURATE/GL_ONE"},
    {"quads_stipple", "the quads of 'quads_smooth' (depth-tested) under GL_POLYGON_STIPPLE"},
    {"quads_blended_stipple", "the quads of 'quads_blended' under GL_POLYGON_STIPPLE"},
    {"quads_blended_stipple_masked", "'quads_blended_stipple' with glColorMask(TRUE, FALSE, TRUE, TRUE)"},
    {"quads_alpha_test", "the quads of 'quads_blended' with glAlphaFunc(GL_GREATER, 0.5): about half the fragments killed"},
    {"quads_stencil", "the quads of 'quads_smooth' (depth-tested) with the stencil test, GL_INCR_WRAP on every fragment"},
    {"stencil_mirror", "a stencil mirror: a floor marks the stencil, 400 smooth triangles reflected where it is 1, the floor blended over them, the triangles above"},
    {"quads_logic_op", "the quads of 'quads_smooth' (depth-tested) through glLogicOp(GL_XOR)"},
    {"triangles", "100k small smooth-coloured depth-tested triangles, immediate mode"},
    {"triangles_list", "the triangles workload compiled once into a display list, glCallList per frame"},
    {"lines", "100k random 1-pixel smooth-coloured lines (GL_LINES), ends within 1/4 viewport of starts"},
    {"lines_smooth_blended", "20k long GL_LINE_SMOOTH lines, ends anywhere in the viewport, GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA"},
    {"sphere_lit", "100k-triangle lit sphere, one directional light, smooth, depth-tested, immediate mode"},
    {"lights8", "the 100k-triangle sphere under 8 lights (directional, positional, attenuated, spot), specular"},
    {"sphere_lit_elements", "the lit sphere of 'sphere_lit' indexed: 50k shared vertices and normals in buffer objects, one glDrawElements"},
    {"triangles_arrays", "the 100k triangles of 'triangles' from client vertex arrays, one glDrawArrays"},
    {"triangles_elements", "the same mesh indexed: 50k shared vertices and 300k indices in buffer objects, one glDrawElements"},
    {"instancing_software", "one 200-triangle mesh drawn 500 times, a glTranslate/glScale and glDrawArrays each"},
    {"instancing_hardware", "the same mesh once with glDrawArraysInstancedARB(primcount 500): same matrix for all"},
    {"clear_bgra", "glClear of colour+depth into an OSMESA_BGRA buffer: the conversion at glFinish"},
    {"mesh_1m", "mgl-mesh's view of a 1M-triangle torus (tools/mesh/mesh_view.h): buffer objects, 2 lights, smooth"},
    {"bitmap_text", "2,000 8x13 glBitmap glyphs in 40 rows from glWindowPos, advancing the raster position"},
    {"accum_motion_blur", "8 passes of 'quads_smooth' (20 depth-tested quads) through glAccum(LOAD/ACCUM, 1/8), then GL_RETURN"},
    {"texture_upload", "glTexImage2D of a 256x256 mipmap chain from RGBA and RGB bytes, glTexSubImage2D from luminance"},
    {"texture_generate_mipmap16", "glTexImage2D of a 256x256 GL_RGBA16 image from unsigned shorts, GL_GENERATE_MIPMAP: its levels below"},
    {"quads_textured", "10 full-screen depth-tested smooth quads, 256x256 RGBA texture, LINEAR, MODULATE"},
    {"quads_multitexture", "'quads_textured' with a second unit: a 64x64 texture repeated 3 times, LINEAR, MODULATE"},
    {"plane_mipmapped", "a floor receding to the horizon, 256x256 mipmapped texture repeated 40 times, LINEAR_MIPMAP_LINEAR"},
    {"quads_compressed", "'quads_textured' with the texture compressed: GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, LINEAR, MODULATE"},
    {"plane_compressed", "'plane_mipmapped' with its levels compressed: GL_COMPRESSED_RGB_S3TC_DXT1_EXT"},
    {"texture_upload_compressed", "glTexImage2D of a 256x256 mipmap chain from RGBA bytes into DXT1 and DXT5 (compressed on upload), glCompressedTexImage2D of given blocks"},
    {"sphere_lit_fogged", "the lit sphere of 'sphere_lit' with an OBJECT_LINEAR texgen LINEAR_MIPMAP_LINEAR texture and EXP fog"},
    {"bezier_surface", "a lit bicubic Bezier patch, GL_AUTO_NORMAL, glEvalMesh2(GL_FILL) over a 64x64 grid"},
    {"occlusion_boxes", "1,000 depth-tested boxes of 6 quads, each in a GL_SAMPLES_PASSED query, every result read back"},
    {"select_names", "GL_SELECT of 10,000 named quads (glLoadName each, a quarter of them culled), glRenderMode back"},
    {"drawpixels_rgba", "glDrawPixels of a full-screen RGBA/UNSIGNED_BYTE image from glWindowPos2i(0, 0)"},
    {"readpixels_frame", "glReadPixels of the whole cleared frame as RGBA/UNSIGNED_BYTE into client memory"},
    {"nurbs_trimmed", "a lit bicubic NURBS surface of 3x3 patches with a hole trimmed out, gluBeginSurface..gluEndSurface each frame"},
}};

class Side {
 public:
  virtual ~Side() = default;
  // "miniGL" or "Mesa".
  virtual const char* name() const = 0;
  // Creates the context with OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL) and makes
  // it current on a fresh, already touched width x height RGBA buffer of its own.
  virtual bool create(int width, int height) = 0;
  virtual void destroy() = 0;
  virtual std::string gl_string(int which) const = 0;  // 0 vendor, 1 renderer, 2 version
  // Sets all GL state the workload relies on and builds its vertex data (untimed).
  virtual bool prepare(std::string_view workload) = 0;
  // One frame of the prepared workload: glClear, draw, glFinish.
  virtual void frame() = 0;
  // glGetError after the frames: 0 when everything was accepted.
  virtual unsigned error() = 0;
  // The caller's colour buffer, RGBA8, bottom row first, width * height * 4 bytes.
  virtual const std::uint8_t* pixels() const = 0;
};

std::unique_ptr<Side> make_side_minigl();
std::unique_ptr<Side> make_side_mesa();

}  // namespace mgl::bench
