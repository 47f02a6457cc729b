// The benchmark workloads as plain GL and OSMesa calls. This file is compiled twice:
// with MGL_BENCH_SIDE=minigl against miniGL's headers (gl* and OSMesa* are #defined onto
// the mgl* exports) and with MGL_BENCH_SIDE=mesa against the system headers (Mesa's
// libOSMesa). Everything lives in a namespace named after the side so the two copies
// never share a symbol, and the vertex data comes from an integer generator so both
// copies build bit-identical inputs.
#include "bench_side.hpp"

#define GL_GLEXT_PROTOTYPES  // Mesa's side: the GL 1.5 and extension prototypes of glext.h
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/glu.h>  // each side's own GLU: miniGL's, or Debian's libGLU on Mesa's side

#include <cmath>
#include <cstddef>
#include <vector>

// Not through an include directory: the Mesa copy must not see miniGL's headers.
#include "../src/util/large_alloc.hpp"
// mgl-mesh's view: <minigl/mesh.h>'s drawing, compiled here against this side's GL.
#include "../demos/trimmed_surface.h"
#include "../tools/mesh/mesh_view.h"

#if !defined(MGL_BENCH_SIDE) || !defined(MGL_BENCH_SIDE_NAME)
#error "MGL_BENCH_SIDE (minigl or mesa) and MGL_BENCH_SIDE_NAME must be defined by the build"
#endif

#define MGL_BENCH_CAT2(a, b) a##b
#define MGL_BENCH_CAT(a, b) MGL_BENCH_CAT2(a, b)

namespace mgl::bench::MGL_BENCH_SIDE {

namespace {

// splitmix64: fixed sequence per seed, and floats made exactly from 24 bits so that
// both compilations see the same numbers whatever the compiler does with float maths.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float unit() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
  float signed_unit() { return unit() * 2.0f - 1.0f; }                              // [-1, 1)

 private:
  std::uint64_t state_;
};

struct Vertex {
  float r, g, b;
  float x, y, z;
  float a = 1.0f;
};

constexpr int kQuads = 20;
constexpr int kUploadSize = 256;
// EXT_texture_compression_s3tc's formats (miniGL's GL/gl.h names GL 1.5's enums only).
constexpr GLint kCompressedDxt1 = 0x83F0, kCompressedDxt5 = 0x83F3;
constexpr int kGridCols = 250, kGridRows = 200;  // 2 * 250 * 200 = 100,000 triangles
constexpr int kLines = 100000;
constexpr int kSphereSlices = 250, kSphereStacks = 200;  // 2 * 250 * 200 = 100,000 triangles

// A vertex of a lit workload: its normal, then its position.
struct LitVertex {
  float nx, ny, nz;
  float x, y, z;
};

enum class Workload {
  none, clear, quads_flat, quads_smooth, quads_blended, triangles, triangles_list, lines, sphere_lit, lights8,
  sphere_lit_elements, mesh_1m,
  triangles_arrays, triangles_elements, instancing_software, instancing_hardware, texture_upload,
  texture_generate_mipmap16, texture_upload_compressed,
  quads_textured, plane_mipmapped, quads_multitexture, bezier_surface, select_names, bitmap_text, accum_motion_blur,
  drawpixels_rgba, readpixels_frame,
  nurbs_trimmed,
  occlusion_boxes, stencil_mirror
};

constexpr int kInstances = 500, kInstanceCols = 25, kPatchCells = 10;  // 500 x 2 x 10 x 10 = 100k triangles
constexpr int kBezierGrid = 64;     // bezier_surface: 64 x 64 cells, 8,192 triangles
constexpr int kSelectNames = 10000;  // select_names
constexpr int kOcclusionBoxes = 1000;  // occlusion_boxes

class GLSide final : public Side {
 public:
  ~GLSide() override { destroy(); }

  const char* name() const override { return MGL_BENCH_SIDE_NAME; }

  bool create(int width, int height) override {
    destroy();
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) return false;
    // Value-initialised, so every page is touched here and not in the first timed frame.
    buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u, 0);
    width_ = width;
    height_ = height;
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      destroy();
      return false;
    }
    return true;
  }

  void destroy() override {
    if (!ctx_) return;
    release_mesh();
    if (nurbs_) gluDeleteNurbsRenderer(nurbs_);
    nurbs_ = nullptr;
    if (list_) glDeleteLists(list_, 1);
    list_ = 0;
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
    ctx_ = nullptr;
    if (bgra_ctx_) OSMesaDestroyContext(bgra_ctx_);
    bgra_ctx_ = nullptr;
    second_ = Second::none;
    buffers_[0] = buffers_[1] = 0;  // the names died with the context
  }

  std::string gl_string(int which) const override {
    const GLenum names[] = {GL_VENDOR, GL_RENDERER, GL_VERSION};
    if (!ctx_ || which < 0 || which > 2) return {};
    const GLubyte* s = glGetString(names[which]);
    return s ? reinterpret_cast<const char*>(s) : "(null)";
  }

  bool prepare(std::string_view workload) override {
    if (!ctx_) return false;
    release_mesh();
    workload_ = Workload::none;
    vertices_.clear();
    if (list_) glDeleteLists(list_, 1);
    list_ = 0;
    if (!use_second(workload == "clear_bgra"           ? Second::bgra
                    : workload == "accum_motion_blur"  ? Second::accum
                    : workload == "quads_flat_depth16" ? Second::depth16
                                                       : Second::none))
      return false;
    if (workload == "quads_flat_depth16") return prepare_geometry("quads_flat");
    if (workload == "accum_motion_blur") {
      if (!prepare_geometry("quads_smooth")) return false;
      workload_ = Workload::accum_motion_blur;
      return glGetError() == GL_NO_ERROR;
    }
    return prepare_geometry(workload);
  }

  bool prepare_geometry(std::string_view workload) {
    indices_.clear();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

    // Common state: the whole buffer, identity transforms, clear to a fixed colour.
    glViewport(0, 0, width_, height_);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_POLYGON_SMOOTH);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_POLYGON_STIPPLE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_FOG);
    for (int u = 1; u >= 0; --u) {
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
      glDisable(GL_TEXTURE_2D);
      glDisable(GL_TEXTURE_GEN_S);
      glDisable(GL_TEXTURE_GEN_T);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    }
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_CULL_FACE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);

    Random rng(12345);
    // The variants of other workloads: the same geometry under one more state.
    if (workload == "quads_stipple" || workload == "quads_blended_stipple" ||
        workload == "quads_blended_stipple_masked") {
      if (!prepare(workload == "quads_stipple" ? "quads_smooth" : "quads_blended")) return false;
      // A checkerboard of 4x4-pixel squares, half the pixels.
      GLubyte pattern[128];
      for (int row = 0; row < 32; ++row)
        for (int b = 0; b < 4; ++b) pattern[row * 4 + b] = (row / 4) % 2 ? 0x0F : 0xF0;
      glPolygonStipple(pattern);
      glEnable(GL_POLYGON_STIPPLE);
      if (workload == "quads_blended_stipple_masked") glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "quads_alpha_test") {
      if (!prepare("quads_blended")) return false;
      glEnable(GL_ALPHA_TEST);
      glAlphaFunc(GL_GREATER, 0.5f);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "quads_stencil") {
      if (!prepare("quads_smooth")) return false;
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_ALWAYS, 1, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "quads_logic_op") {
      if (!prepare("quads_smooth")) return false;
      glEnable(GL_COLOR_LOGIC_OP);
      glLogicOp(GL_XOR);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "quads_smooth_saturate") {
      if (!prepare("quads_blended")) return false;
      glEnable(GL_POLYGON_SMOOTH);
      glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "quads_textured" || workload == "quads_multitexture") {
      if (!prepare("quads_smooth")) return false;
      // Half the quads of 'quads_smooth', textured: a 256x256 RGBA texture, LINEAR,
      // MODULATE (a second unit's 64x64 light map, MODULATE, for the multitexture one).
      vertices_.resize(vertices_.size() / 2);
      workload_ = workload == "quads_textured" ? Workload::quads_textured : Workload::quads_multitexture;
      bind_texture(0, kUploadSize, GL_LINEAR, GL_LINEAR);
      if (workload_ == Workload::quads_multitexture) bind_texture(1, 64, GL_LINEAR, GL_LINEAR);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "quads_compressed") {
      if (!prepare("quads_textured")) return false;
      bind_texture(0, kUploadSize, GL_LINEAR, GL_LINEAR, kCompressedDxt5);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "plane_compressed") {
      if (!prepare("plane_mipmapped")) return false;
      bind_texture(0, kUploadSize, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, kCompressedDxt1);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "plane_mipmapped") {
      // A floor receding to the horizon under perspective, LINEAR_MIPMAP_LINEAR over a
      // 256x256 mipmap chain repeated 40 times along it: every level is sampled.
      workload_ = Workload::plane_mipmapped;
      glEnable(GL_DEPTH_TEST);
      glMatrixMode(GL_PROJECTION);
      const double aspect = static_cast<double>(width_) / static_cast<double>(height_);
      glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 100.0);
      glMatrixMode(GL_MODELVIEW);
      bind_texture(0, kUploadSize, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "sphere_lit_fogged") {
      // The lit sphere mipmapped (texgen, LINEAR_MIPMAP_LINEAR) and fogged (EXP).
      if (!prepare("sphere_lit")) return false;
      bind_texture(0, kUploadSize, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
      glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
      glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
      const GLfloat s_plane[4] = {4.0f, 0.0f, 0.0f, 0.0f}, t_plane[4] = {0.0f, 4.0f, 0.0f, 0.0f};
      glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
      glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
      glEnable(GL_TEXTURE_GEN_S);
      glEnable(GL_TEXTURE_GEN_T);
      glEnable(GL_FOG);
      glFogi(GL_FOG_MODE, GL_EXP);
      glFogf(GL_FOG_DENSITY, 0.25f);
      const GLfloat fog_color[4] = {0.5f, 0.5f, 0.6f, 1.0f};
      glFogfv(GL_FOG_COLOR, fog_color);
      return glGetError() == GL_NO_ERROR;
    }
    if (workload == "clear" || workload == "clear_bgra") {
      workload_ = Workload::clear;
    } else if (workload == "quads_flat" || workload == "quads_smooth") {
      const bool smooth = workload == "quads_smooth";
      workload_ = smooth ? Workload::quads_smooth : Workload::quads_flat;
      glEnable(GL_DEPTH_TEST);
      glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
      // Drawn back to front, each nearer than the last, so every quad passes the depth
      // test everywhere: 20 full-screen fills per frame.
      const float corners[4][2] = {{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}};
      for (int q = 0; q < kQuads; ++q) {
        const float z = 0.95f - 0.095f * static_cast<float>(q);
        const float flat[3] = {rng.unit(), rng.unit(), rng.unit()};
        for (const auto& c : corners) {
          if (smooth)
            vertices_.push_back({rng.unit(), rng.unit(), rng.unit(), c[0], c[1], z});
          else
            vertices_.push_back({flat[0], flat[1], flat[2], c[0], c[1], z});
        }
      }
    } else if (workload == "quads_blended") {
      workload_ = Workload::quads_blended;
      // Translucent layers over each other, no depth test: every quad blends everywhere.
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      const float corners[4][2] = {{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}};
      for (int q = 0; q < kQuads; ++q)
        for (const auto& c : corners)
          vertices_.push_back({rng.unit(), rng.unit(), rng.unit(), c[0], c[1], 0.0f, 0.25f + 0.5f * rng.unit()});
    } else if (workload == "triangles" || workload == "triangles_list" || workload == "triangles_arrays" ||
               workload == "triangles_elements") {
      workload_ = workload == "triangles"          ? Workload::triangles
                  : workload == "triangles_list"   ? Workload::triangles_list
                  : workload == "triangles_arrays" ? Workload::triangles_arrays
                                                   : Workload::triangles_elements;
      glEnable(GL_DEPTH_TEST);
      // A mesh over the whole viewport (a saddle in depth, a random colour per grid
      // vertex shared by its neighbours), split into two triangles per cell: about
      // 2.6 pixels per triangle at 512x512 and 21 at 1920x1080.
      // Grid rows are made in order (so the generator's sequence is the grid's) and
      // the cells of each pair of rows emitted at once: only triangles_elements, which
      // draws from the grid itself, keeps the whole grid.
      const bool keep_grid = workload_ == Workload::triangles_elements;
      std::vector<Vertex> grid(static_cast<std::size_t>(keep_grid ? kGridRows + 1 : 2) * (kGridCols + 1));
      const auto row = [&](int j) {
        return grid.data() + static_cast<std::size_t>(keep_grid ? j : j % 2) * (kGridCols + 1);
      };
      const auto make_row = [&](int j) {
        Vertex* out = row(j);
        for (int i = 0; i <= kGridCols; ++i) {
          const float x = -1.0f + 2.0f * static_cast<float>(i) / kGridCols;
          const float y = -1.0f + 2.0f * static_cast<float>(j) / kGridRows;
          const float z = 0.3f * (x * x - y * y) + 0.2f * x * y;
          out[i] = Vertex{rng.unit(), rng.unit(), rng.unit(), x, y, z};
        }
      };
      vertices_.reserve(static_cast<std::size_t>(kGridCols) * kGridRows * 6);
      make_row(0);
      for (int j = 0; j < kGridRows; ++j) {
        make_row(j + 1);
        const Vertex *lo = row(j), *hi = row(j + 1);
        for (int i = 0; i < kGridCols; ++i) {
          const Vertex a = lo[i], b = lo[i + 1], c = hi[i + 1], d = hi[i];
          vertices_.insert(vertices_.end(), {a, b, d, b, c, d});
        }
      }
      if (workload_ == Workload::triangles_list) {
        // The same calls as "triangles", compiled once: a frame replays them.
        list_ = glGenLists(1);
        glNewList(list_, GL_COMPILE);
        draw(GL_TRIANGLES);
        glEndList();
      }
      if (workload_ == Workload::triangles_arrays) set_arrays(vertices_.data());
      if (workload_ == Workload::triangles_elements) {
        // The grid's vertices once, the triangles as indices, both in buffer objects.
        for (int j = 0; j < kGridRows; ++j)
          for (int i = 0; i < kGridCols; ++i) {
            const auto k = [](int x, int y) { return static_cast<GLuint>(y * (kGridCols + 1) + x); };
            indices_.insert(indices_.end(), {k(i, j), k(i + 1, j), k(i, j + 1), k(i + 1, j), k(i + 1, j + 1), k(i, j + 1)});
          }
        if (!buffers_[0]) glGenBuffers(2, buffers_);
        glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(grid.size() * sizeof(Vertex)), grid.data(), GL_STATIC_DRAW);
        set_arrays(nullptr);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices_.size() * sizeof(GLuint)), indices_.data(),
                     GL_STATIC_DRAW);
      }
    } else if (workload == "instancing_software" || workload == "instancing_hardware") {
      workload_ = workload == "instancing_software" ? Workload::instancing_software : Workload::instancing_hardware;
      // A patch of kPatchCells^2 cells, two triangles each, in [0, 1]^2 with random colours.
      for (int j = 0; j < kPatchCells; ++j)
        for (int i = 0; i < kPatchCells; ++i) {
          const float x0 = static_cast<float>(i) / kPatchCells, x1 = static_cast<float>(i + 1) / kPatchCells;
          const float y0 = static_cast<float>(j) / kPatchCells, y1 = static_cast<float>(j + 1) / kPatchCells;
          const Vertex a{rng.unit(), rng.unit(), rng.unit(), x0, y0, 0.0f}, b{rng.unit(), rng.unit(), rng.unit(), x1, y0, 0.0f};
          const Vertex c{rng.unit(), rng.unit(), rng.unit(), x1, y1, 0.0f}, d{rng.unit(), rng.unit(), rng.unit(), x0, y1, 0.0f};
          vertices_.insert(vertices_.end(), {a, b, d, b, c, d});
        }
      set_arrays(vertices_.data());
    } else if (workload == "lines") {
      workload_ = Workload::lines;
      // A random start anywhere in the viewport, the end up to a quarter of the viewport
      // away in x and in y (possibly outside it, so some lines are clipped): about 100
      // pixels long on average at 512x512. Endpoints uniform over the whole viewport
      // would make lines three times longer and bounding-box rasterizers ~7 times slower.
      vertices_.reserve(2 * kLines);
      for (int i = 0; i < kLines; ++i) {
        const float x0 = rng.signed_unit(), y0 = rng.signed_unit();
        const float x1 = x0 + 0.5f * rng.signed_unit(), y1 = y0 + 0.5f * rng.signed_unit();
        vertices_.push_back({rng.unit(), rng.unit(), rng.unit(), x0, y0, 0.0f});
        vertices_.push_back({rng.unit(), rng.unit(), rng.unit(), x1, y1, 0.0f});
      }
    } else if (workload == "lines_smooth_blended") {
      workload_ = Workload::lines;
      // Long lines: both ends anywhere in the viewport (a third of its width on average).
      glEnable(GL_LINE_SMOOTH);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      constexpr int kLongLines = 20000;
      vertices_.reserve(2 * kLongLines);
      for (int i = 0; i < 2 * kLongLines; ++i)
        vertices_.push_back({rng.unit(), rng.unit(), rng.unit(), rng.signed_unit(), rng.signed_unit(), 0.0f});
    } else if (workload == "sphere_lit" || workload == "lights8" || workload == "sphere_lit_elements") {
      workload_ = workload == "sphere_lit" ? Workload::sphere_lit
                  : workload == "lights8"  ? Workload::lights8
                                           : Workload::sphere_lit_elements;
      prepare_lit(workload_ == Workload::lights8, workload_ == Workload::sphere_lit_elements);
    } else if (workload == "mesh_1m") {
      // A 1,000,000-triangle torus as mgl-mesh draws it: buffer objects, two lights.
      workload_ = Workload::mesh_1m;
      mesh_ = mglMeshTorus(1.0f, 0.35f, 500, 1000);
      if (!mesh_) return false;
      mesh_view_ = mglMeshViewDefault();
      glPushAttrib(GL_ALL_ATTRIB_BITS);  // the view's lights and material stay its own
      mesh_attrib_pushed_ = true;
      mglMeshViewSetup(mesh_, &mesh_view_, width_, height_);
      mglMeshUpload(mesh_, &mesh_state_.buffers);
      mesh_state_.ready = 1;
    } else if (workload == "bezier_surface") {
      workload_ = Workload::bezier_surface;
      prepare_lit(false, false);
      lit_.clear();
      // A bicubic patch over [-1.2, 1.2]^2 with a bump and a dip, seen at an angle.
      GLfloat cp[4][4][3];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          cp[i][j][0] = -1.2f + 0.8f * static_cast<float>(j);
          cp[i][j][1] = -1.2f + 0.8f * static_cast<float>(i);
          const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
          cp[i][j][2] = inner ? (i == j ? 1.5f : -1.0f) : 0.2f * static_cast<float>(i - j);
        }
      glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
      glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &cp[0][0][0]);
      glEnable(GL_MAP2_VERTEX_3);
      glEnable(GL_AUTO_NORMAL);
      glMapGrid2f(kBezierGrid, 0.0f, 1.0f, kBezierGrid, 0.0f, 1.0f);
    } else if (workload == "nurbs_trimmed") {
      workload_ = Workload::nurbs_trimmed;
      prepare_lit(false, false);
      lit_.clear();
      glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
      glEnable(GL_AUTO_NORMAL);
      glEnable(GL_NORMALIZE);
      mgl_trimmed_wave(&wave_);
      if (!nurbs_) nurbs_ = gluNewNurbsRenderer();
      gluNurbsProperty(nurbs_, GLU_SAMPLING_TOLERANCE, 10.0f);
    } else if (workload == "select_names") {
      workload_ = Workload::select_names;
      // 10,000 small quads tiled over the view, every fourth one clockwise (culled).
      glEnable(GL_CULL_FACE);
      select_buffer_.assign(4 * kSelectNames + 16, 0);
      for (int k = 0; k < kSelectNames; ++k) {
        const float x = -1.0f + 0.02f * static_cast<float>(k % 100), y = -1.0f + 0.02f * static_cast<float>(k / 100);
        const float z = rng.signed_unit() * 0.9f;
        const bool cw = k % 4 == 3;
        const float cx[4] = {0.0f, 0.015f, 0.015f, 0.0f}, cy[4] = {0.0f, 0.0f, 0.015f, 0.015f};
        for (int c = 0; c < 4; ++c) {
          const int m = cw ? 3 - c : c;
          vertices_.push_back({1.0f, 1.0f, 1.0f, x + cx[m], y + cy[m], z});
        }
      }
    } else if (workload == "drawpixels_rgba" || workload == "readpixels_frame") {
      workload_ = workload == "drawpixels_rgba" ? Workload::drawpixels_rgba : Workload::readpixels_frame;
      texels_.resize(std::size_t(width_) * std::size_t(height_) * 4);
      for (std::size_t i = 0; i < texels_.size(); ++i) texels_[i] = static_cast<std::uint8_t>(i * 31 + (i >> 10));
    } else if (workload == "occlusion_boxes") {
      workload_ = Workload::occlusion_boxes;
      // 1,000 depth-tested boxes of 6 quads, each in an occlusion query; the nearer
      // hide parts of the farther.
      glEnable(GL_DEPTH_TEST);
      queries_.assign(kOcclusionBoxes, 0);
      glGenQueries(kOcclusionBoxes, queries_.data());
      samples_.assign(kOcclusionBoxes, 0);
      for (int k = 0; k < kOcclusionBoxes; ++k) {
        const float cx = rng.signed_unit() * 0.9f, cy = rng.signed_unit() * 0.9f, cz = rng.signed_unit() * 0.8f;
        const float h = 0.04f + 0.06f * (rng.signed_unit() * 0.5f + 0.5f);
        const float r = rng.signed_unit() * 0.5f + 0.5f, g = rng.signed_unit() * 0.5f + 0.5f;
        // The six faces, each a quad (x, y, z signs of its corners).
        static const int face[6][4][3] = {
            {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},     {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
            {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}}, {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
            {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},     {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
        for (int f = 0; f < 6; ++f)
          for (int c = 0; c < 4; ++c)
            vertices_.push_back({r, g, 0.2f + static_cast<float>(f) * 0.1f, cx + h * static_cast<float>(face[f][c][0]),
                                 cy + h * static_cast<float>(face[f][c][1]),
                                 cz + 0.5f * h * static_cast<float>(face[f][c][2])});
      }
    } else if (workload == "stencil_mirror") {
      workload_ = Workload::stencil_mirror;
      // 400 smooth triangles above the mirror's line y = -0.2, reflected in it.
      glEnable(GL_DEPTH_TEST);
      for (int k = 0; k < 3 * 400; ++k)
        vertices_.push_back({rng.signed_unit() * 0.5f + 0.5f, rng.signed_unit() * 0.5f + 0.5f,
                             rng.signed_unit() * 0.5f + 0.5f, rng.signed_unit() * 0.9f,
                             -0.15f + (rng.signed_unit() * 0.5f + 0.5f) * 1.1f, rng.signed_unit() * 0.8f});
    } else if (workload == "bitmap_text") {
      workload_ = Workload::bitmap_text;
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glColor3f(1.0f, 1.0f, 0.5f);
    } else if (workload == "texture_generate_mipmap16") {
      workload_ = Workload::texture_generate_mipmap16;
      texels_.resize(std::size_t(kUploadSize) * kUploadSize * 8);
      for (std::size_t i = 0; i < texels_.size(); ++i) texels_[i] = static_cast<std::uint8_t>(i * 29 + (i >> 9));
      if (!texture_) glGenTextures(1, &texture_);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    } else if (workload == "texture_upload_compressed") {
      workload_ = Workload::texture_upload_compressed;
      texels_.resize(std::size_t(kUploadSize) * kUploadSize * 4);
      for (std::size_t i = 0; i < texels_.size(); ++i) texels_[i] = static_cast<std::uint8_t>(i * 31 + (i >> 10));
      if (!texture_) glGenTextures(1, &texture_);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    } else if (workload == "texture_upload") {
      workload_ = Workload::texture_upload;
      texels_.resize(std::size_t(kUploadSize) * kUploadSize * 4);
      for (std::size_t i = 0; i < texels_.size(); ++i) texels_[i] = static_cast<std::uint8_t>(i * 31 + (i >> 10));
      if (!texture_) glGenTextures(1, &texture_);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    } else {
      return false;
    }
    return glGetError() == GL_NO_ERROR;
  }

  void frame() override {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    switch (workload_) {
      case Workload::none:
      case Workload::clear:
        break;
      case Workload::quads_flat:
      case Workload::quads_smooth:
      case Workload::quads_blended:
        draw(GL_QUADS);
        break;
      case Workload::quads_textured:
      case Workload::quads_multitexture: {
        // Texture coordinates by corner: each quad covers the texture once.
        static constexpr float kCorner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const bool multi = workload_ == Workload::quads_multitexture;
        glBegin(GL_QUADS);
        for (std::size_t i = 0; i < vertices_.size(); ++i) {
          const Vertex& v = vertices_[i];
          glColor4f(v.r, v.g, v.b, v.a);
          glMultiTexCoord2f(GL_TEXTURE0, kCorner[i % 4][0], kCorner[i % 4][1]);
          if (multi) glMultiTexCoord2f(GL_TEXTURE1, 3.0f * kCorner[i % 4][0], 3.0f * kCorner[i % 4][1]);
          glVertex3f(v.x, v.y, v.z);
        }
        glEnd();
        break;
      }
      case Workload::plane_mipmapped:
        glBegin(GL_QUADS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glTexCoord2f(0.0f, 0.0f);
        glVertex3f(-3.0f, -1.0f, -1.0f);
        glTexCoord2f(6.0f, 0.0f);
        glVertex3f(3.0f, -1.0f, -1.0f);
        glTexCoord2f(6.0f, 40.0f);
        glVertex3f(3.0f, -1.0f, -99.0f);
        glTexCoord2f(0.0f, 40.0f);
        glVertex3f(-3.0f, -1.0f, -99.0f);
        glEnd();
        break;
      case Workload::triangles:
        draw(GL_TRIANGLES);
        break;
      case Workload::triangles_list:
        glCallList(list_);
        break;
      case Workload::lines:
        draw(GL_LINES);
        break;
      case Workload::sphere_lit:
      case Workload::lights8:
        draw_lit(GL_TRIANGLES);
        break;
      case Workload::sphere_lit_elements:
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_.size()), GL_UNSIGNED_INT, nullptr);
        break;
      case Workload::triangles_arrays:
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
        break;
      case Workload::triangles_elements:
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_.size()), GL_UNSIGNED_INT, nullptr);
        break;
      case Workload::instancing_software: {
        // Software instancing: one matrix per copy, the copies tiled over the viewport.
        const float w = 2.0f / kInstanceCols, h = 2.0f / (kInstances / kInstanceCols);
        for (int k = 0; k < kInstances; ++k) {
          glPushMatrix();
          glTranslatef(-1.0f + w * static_cast<float>(k % kInstanceCols), -1.0f + h * static_cast<float>(k / kInstanceCols), 0.0f);
          glScalef(w, h, 1.0f);
          glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
          glPopMatrix();
        }
        break;
      }
      case Workload::mesh_1m:
        mglMeshViewDraw(mesh_, &mesh_view_, &mesh_state_);
        break;
      case Workload::accum_motion_blur:
        // 8 passes of the smooth quads, each accumulated with weight 1/8, then returned.
        for (int pass = 0; pass < 8; ++pass) {
          if (pass) glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
          draw(GL_QUADS);
          glAccum(pass ? GL_ACCUM : GL_LOAD, 1.0f / 8.0f);
        }
        glAccum(GL_RETURN, 1.0f);
        break;
      case Workload::drawpixels_rgba:
        glWindowPos2i(0, 0);
        glDrawPixels(width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, texels_.data());
        break;
      case Workload::readpixels_frame:
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, texels_.data());
        break;
      case Workload::bitmap_text: {
        // 2,000 glyphs of 8x13 (GLUT's 8x13 font size), 40 rows of 50, advancing.
        static const GLubyte glyph[13] = {0x00, 0x7E, 0x42, 0x42, 0x7E, 0x42, 0x42, 0x24, 0x18, 0xFF, 0x81, 0x81, 0xFF};
        for (int row = 0; row < 40; ++row) {
          glWindowPos2i(4, height_ - 16 - row * (height_ - 20) / 40);
          for (int c = 0; c < 50; ++c) glBitmap(8, 13, 0.0f, 2.0f, static_cast<float>(width_ - 8) / 50.0f, 0.0f, glyph);
        }
        break;
      }
      case Workload::texture_upload:
        // As a textbook program loads its textures: RGBA bytes into RGBA8, RGB bytes
        // into RGB (stored RGBX), a sub image of luminance bytes; mipmap-sized levels.
        for (int level = 0, size = kUploadSize; size >= 1; ++level, size /= 2) {
          glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels_.data());
          glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, texels_.data());
          glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, size, size, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels_.data());
        }
        break;
      case Workload::texture_upload_compressed:
        // Uncompressed data compressed on upload (Mesa's compressor), then the same
        // chain given as blocks (the texels' bytes as DXT5 blocks: decoding only).
        for (int level = 0, size = kUploadSize; size >= 1; ++level, size /= 2) {
          glTexImage2D(GL_TEXTURE_2D, level, kCompressedDxt1, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels_.data());
          glTexImage2D(GL_TEXTURE_2D, level, kCompressedDxt5, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels_.data());
          const int blocks = (size + 3) / 4;
          glCompressedTexImage2D(GL_TEXTURE_2D, level, kCompressedDxt5, size, size, 0, blocks * blocks * 16, texels_.data());
        }
        break;
      case Workload::texture_generate_mipmap16:
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, kUploadSize, kUploadSize, 0, GL_RGBA, GL_UNSIGNED_SHORT, texels_.data());
        break;
      case Workload::bezier_surface:
        glEvalMesh2(GL_FILL, 0, kBezierGrid, 0, kBezierGrid);
        break;
      case Workload::nurbs_trimmed: {
        MglTrimmedWave& w = wave_;
        gluBeginSurface(nurbs_);
        gluNurbsSurface(nurbs_, 10, w.s_knots, 9, w.t_knots, 5 * 3, 3, &w.ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
        gluBeginTrim(nurbs_);
        gluPwlCurve(nurbs_, 5, &w.border[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nurbs_);
        gluBeginTrim(nurbs_);
        gluNurbsCurve(nurbs_, 8, w.arc_knots, 2, &w.arc[0][0], 4, GLU_MAP1_TRIM_2);
        gluPwlCurve(nurbs_, 3, &w.back[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nurbs_);
        gluBeginTrim(nurbs_);
        gluPwlCurve(nurbs_, 4, &w.island[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nurbs_);
        gluEndSurface(nurbs_);
        break;
      }
      case Workload::stencil_mirror: {
        glClear(GL_STENCIL_BUFFER_BIT);
        const auto floor = [](float a) {
          glBegin(GL_QUADS);
          glColor4f(0.3f, 0.4f, 0.8f, a);
          glVertex3f(-0.9f, -0.95f, 0.0f);
          glVertex3f(0.9f, -0.95f, 0.0f);
          glColor4f(0.6f, 0.7f, 0.9f, a);
          glVertex3f(0.9f, -0.2f, 0.0f);
          glVertex3f(-0.9f, -0.2f, 0.0f);
          glEnd();
        };
        const auto objects = [this] {
          glBegin(GL_TRIANGLES);
          for (const Vertex& v : vertices_) {
            glColor3f(v.r, v.g, v.b);
            glVertex3f(v.x, v.y, v.z);
          }
          glEnd();
        };
        // The floor into the stencil alone.
        glEnable(GL_STENCIL_TEST);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_FALSE);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        floor(1.0f);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        // The reflection where the floor is.
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glPushMatrix();
        glTranslatef(0.0f, -0.4f, 0.0f);
        glScalef(1.0f, -1.0f, 1.0f);
        objects();
        glPopMatrix();
        glDisable(GL_STENCIL_TEST);
        // The floor blended over it, then the objects themselves.
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        floor(0.6f);
        glDisable(GL_BLEND);
        objects();
        break;
      }
      case Workload::occlusion_boxes: {
        // A query per box, then every result read back (the frame's result).
        for (int k = 0; k < kOcclusionBoxes; ++k) {
          glBeginQuery(GL_SAMPLES_PASSED, queries_[static_cast<std::size_t>(k)]);
          glBegin(GL_QUADS);
          for (int c = 0; c < 24; ++c) {
            const Vertex& v = vertices_[static_cast<std::size_t>(24 * k + c)];
            glColor3f(v.r, v.g, v.b);
            glVertex3f(v.x, v.y, v.z);
          }
          glEnd();
          glEndQuery(GL_SAMPLES_PASSED);
        }
        for (int k = 0; k < kOcclusionBoxes; ++k)
          glGetQueryObjectuiv(queries_[static_cast<std::size_t>(k)], GL_QUERY_RESULT, &samples_[static_cast<std::size_t>(k)]);
        break;
      }
      case Workload::select_names: {
        // A picking pass: one name per object, the hits read back (the frame's result).
        glSelectBuffer(static_cast<GLsizei>(select_buffer_.size()), select_buffer_.data());
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(0);
        for (int k = 0; k < kSelectNames; ++k) {
          glLoadName(static_cast<GLuint>(k));
          glBegin(GL_QUADS);
          for (int c = 0; c < 4; ++c) {
            const Vertex& v = vertices_[static_cast<std::size_t>(4 * k + c)];
            glVertex3f(v.x, v.y, v.z);
          }
          glEnd();
        }
        hits_ = glRenderMode(GL_RENDER);
        break;
      }
      case Workload::instancing_hardware: {
        // Fixed-function instancing has no per-instance input: every copy lands in the
        // first tile of the software workload, the same number of triangles and pixels.
        const float w = 2.0f / kInstanceCols, h = 2.0f / (kInstances / kInstanceCols);
        glPushMatrix();
        glTranslatef(-1.0f, -1.0f, 0.0f);
        glScalef(w, h, 1.0f);
        glDrawArraysInstancedARB(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()), kInstances);
        glPopMatrix();
        break;
      }
    }
    glFinish();
  }

  unsigned error() override { return ctx_ ? static_cast<unsigned>(glGetError()) : 0u; }

  const std::uint8_t* pixels() const override {
    return second_ != Second::none ? bgra_buffer_.data() : buffer_.data();
  }

 private:
  // clear_bgra renders through a second context whose colour buffer is OSMESA_BGRA: the
  // cost of a format that is not the renderer's own (both libraries convert at glFinish).
  // accum_motion_blur likewise renders through an RGBA context with an accumulation
  // buffer, so that the other workloads' context has none (as a program without one);
  // quads_flat_depth16 through one with a 16-bit depth buffer and no stencil.
  enum class Second { none, bgra, accum, depth16 };
  bool use_second(Second kind) {
    if (kind == second_) return true;
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) return false;
    if (bgra_ctx_) OSMesaDestroyContext(bgra_ctx_);
    bgra_ctx_ = nullptr;
    second_ = Second::none;
    buffers_[0] = buffers_[1] = 0;
    if (kind == Second::none) return true;
    const bool depth16 = kind == Second::depth16;
    bgra_ctx_ = OSMesaCreateContextExt(kind == Second::bgra ? OSMESA_BGRA : OSMESA_RGBA, depth16 ? 16 : 24,
                                       depth16 ? 0 : 8, kind == Second::accum ? 16 : 0, nullptr);
    if (!bgra_ctx_) return false;
    bgra_buffer_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4u, 0);
    if (!OSMesaMakeCurrent(bgra_ctx_, bgra_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) return false;
    glViewport(0, 0, width_, height_);
    second_ = kind;
    return true;
  }

  // A size x size RGBA texture of a fixed pattern on `unit` with its mipmap chain
  // (glTexImage2D per level), enabled, the unit's filters set; unit 0 is active after.
  void bind_texture(int unit, int size, GLenum min_filter, GLenum mag_filter, GLint internal = GL_RGBA) {
    if (!textures_[unit]) glGenTextures(1, &textures_[unit]);
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, textures_[unit]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> t(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4);
    for (int level = 0, s = size; s >= 1; ++level, s /= 2) {
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
          std::uint8_t* p = t.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(s) + x) * 4;
          const bool check = ((x * 8 / s) + (y * 8 / s)) % 2 != 0;
          p[0] = static_cast<std::uint8_t>(check ? 230 : 40 + level * 20);
          p[1] = static_cast<std::uint8_t>((x * 255) / s);
          p[2] = static_cast<std::uint8_t>((y * 255) / s);
          p[3] = 255;
        }
      glTexImage2D(GL_TEXTURE_2D, level, internal, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag_filter));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
  }

  // Immediate mode, one glBegin/glEnd for the whole workload: colour, then vertex.
  void draw(GLenum mode) const {
    glBegin(mode);
    for (const Vertex& v : vertices_) {
      glColor4f(v.r, v.g, v.b, v.a);
      glVertex3f(v.x, v.y, v.z);
    }
    glEnd();
  }

  // A unit sphere filling most of the view under perspective, lit: GL_LIGHT0 alone
  // (directional, white) or eight lights of every kind; a shiny material. The sphere is
  // a latitude-longitude mesh, two triangles per cell, one normal per vertex. The
  // state is left set for the frames (prepare resets what the other workloads use).
  void prepare_lit(bool eight, bool elements) {
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    const double aspect = static_cast<double>(width_) / static_cast<double>(height_);
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glEnable(GL_LIGHTING);
    for (int i = 0; i < 8; ++i) glDisable(static_cast<GLenum>(GL_LIGHT0 + i));
    const GLfloat ambient[4] = {0.2f, 0.15f, 0.1f, 1.0f}, diffuse[4] = {0.7f, 0.45f, 0.25f, 1.0f};
    const GLfloat specular[4] = {0.9f, 0.9f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    if (!eight) {
      glEnable(GL_LIGHT0);
      const GLfloat position[4] = {0.6f, 0.8f, 1.0f, 0.0f};
      glLightfv(GL_LIGHT0, GL_POSITION, position);
    } else {
      for (int i = 0; i < 8; ++i) {
        const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
        glEnable(l);
        const float a = 6.2831853f * static_cast<float>(i) / 8.0f;
        const float cx = 2.0f * (i % 4 == 0 ? 1.0f : i % 4 == 1 ? 0.0f : i % 4 == 2 ? -1.0f : 0.0f);
        const float cy = 2.0f * (i % 4 == 1 ? 1.0f : i % 4 == 3 ? -1.0f : 0.0f);
        const GLfloat position[4] = {cx + 0.3f * static_cast<float>(i % 2), cy + 0.2f * a, 2.0f, i < 4 ? 0.0f : 1.0f};
        glLightfv(l, GL_POSITION, position);
        const GLfloat colour[4] = {0.25f + 0.1f * static_cast<float>(i % 3), 0.2f + 0.05f * static_cast<float>(i % 4),
                                   0.3f - 0.03f * static_cast<float>(i), 1.0f};
        glLightfv(l, GL_DIFFUSE, colour);
        glLightfv(l, GL_SPECULAR, colour);
        if (i >= 4) glLightf(l, GL_QUADRATIC_ATTENUATION, 0.05f * static_cast<float>(i - 3));
        if (i >= 6) {
          const GLfloat direction[3] = {-position[0], -position[1], -position[2]};
          glLightfv(l, GL_SPOT_DIRECTION, direction);
          glLightf(l, GL_SPOT_CUTOFF, 35.0f);
          glLightf(l, GL_SPOT_EXPONENT, 4.0f);
        }
      }
    }
    std::vector<LitVertex> grid;
    grid.reserve(static_cast<std::size_t>(kSphereSlices + 1) * (kSphereStacks + 1));
    for (int j = 0; j <= kSphereStacks; ++j)
      for (int i = 0; i <= kSphereSlices; ++i) {
        const float phi = 3.14159265f * static_cast<float>(j) / kSphereStacks - 1.5707963f;
        const float theta = 6.2831853f * static_cast<float>(i) / kSphereSlices;
        const float nx = std::cos(phi) * std::cos(theta), ny = std::sin(phi), nz = std::cos(phi) * std::sin(theta);
        grid.push_back({nx, ny, nz, 1.2f * nx, 1.2f * ny, 1.2f * nz});
      }
    lit_.clear();
    if (elements) {
      // The grid's vertices once, the same triangles as indices, both in buffer objects.
      const auto k = [](int x, int y) { return static_cast<GLuint>(y * (kSphereSlices + 1) + x); };
      for (int j = 0; j < kSphereStacks; ++j)
        for (int i = 0; i < kSphereSlices; ++i)
          indices_.insert(indices_.end(), {k(i, j), k(i, j + 1), k(i + 1, j), k(i + 1, j), k(i, j + 1), k(i + 1, j + 1)});
      if (!buffers_[0]) glGenBuffers(2, buffers_);
      glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(grid.size() * sizeof(LitVertex)), grid.data(), GL_STATIC_DRAW);
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_NORMAL_ARRAY);
      glNormalPointer(GL_FLOAT, sizeof(LitVertex), reinterpret_cast<const void*>(offsetof(LitVertex, nx)));
      glVertexPointer(3, GL_FLOAT, sizeof(LitVertex), reinterpret_cast<const void*>(offsetof(LitVertex, x)));
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices_.size() * sizeof(GLuint)), indices_.data(),
                   GL_STATIC_DRAW);
      return;
    }
    lit_.reserve(static_cast<std::size_t>(kSphereSlices) * kSphereStacks * 6);
    auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j) * (kSphereSlices + 1) + i]; };
    for (int j = 0; j < kSphereStacks; ++j)
      for (int i = 0; i < kSphereSlices; ++i) {
        const LitVertex a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        lit_.insert(lit_.end(), {a, d, b, b, d, c});
      }
  }

  // Immediate mode, one glBegin/glEnd: normal, then vertex.
  void draw_lit(GLenum mode) const {
    glBegin(mode);
    for (const LitVertex& v : lit_) {
      glNormal3f(v.nx, v.ny, v.nz);
      glVertex3f(v.x, v.y, v.z);
    }
    glEnd();
  }

  // Colour and position arrays over Vertex records at `base` (an offset into the bound
  // array buffer when `base` is null and one is bound).
  static void set_arrays(const Vertex* base) {
    const char* p = reinterpret_cast<const char*>(base);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, sizeof(Vertex), p + offsetof(Vertex, r));
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), p + offsetof(Vertex, x));
  }

  OSMesaContext ctx_ = nullptr;
  // The large arrays are on huge pages where the kernel allows (util/large_alloc.hpp), on
  // both sides alike: filling them is then not mostly page faults.
  template <class T>
  using Array = std::vector<T, util::LargeAllocator<T>>;
  Array<std::uint8_t> buffer_;
  OSMesaContext bgra_ctx_ = nullptr;
  Array<std::uint8_t> bgra_buffer_;
  Second second_ = Second::none;
  int width_ = 0, height_ = 0;
  GLuint textures_[2] = {0, 0};
  Workload workload_ = Workload::none;
  GLUnurbs* nurbs_ = nullptr;  // nurbs_trimmed
  MglTrimmedWave wave_ = {};  // nurbs_trimmed: demos/trimmed_surface.h
  Array<Vertex> vertices_;
  Array<GLuint> indices_;
  GLuint buffers_[2] = {0, 0};
  Array<LitVertex> lit_;
  GLuint list_ = 0;  // the display list of triangles_list
  // mesh_1m: the mesh, its view and buffers, and the attributes pushed before its state.
  mglMesh* mesh_ = nullptr;
  mglMeshView mesh_view_{};
  mglMeshViewState mesh_state_{};
  bool mesh_attrib_pushed_ = false;
  void release_mesh() {
    mglMeshViewRelease(&mesh_state_);
    mglMeshFree(mesh_);
    mesh_ = nullptr;
    if (mesh_attrib_pushed_) glPopAttrib();
    mesh_attrib_pushed_ = false;
  }
  std::vector<std::uint8_t> texels_;  // texture_upload's client data
  std::vector<GLuint> select_buffer_;  // select_names' hit records
  std::vector<GLuint> queries_, samples_;  // occlusion_boxes' query names and results
  GLint hits_ = 0;
  GLuint texture_ = 0;
};

}  // namespace

}  // namespace mgl::bench::MGL_BENCH_SIDE

namespace mgl::bench {

std::unique_ptr<Side> MGL_BENCH_CAT(make_side_, MGL_BENCH_SIDE)() {
  return std::make_unique<MGL_BENCH_SIDE::GLSide>();
}

}  // namespace mgl::bench
