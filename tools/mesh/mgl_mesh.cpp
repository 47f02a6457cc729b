// mgl-mesh: renders a mesh file (Wavefront OBJ) or a built-in primitive headlessly
// through miniGL into a PNG: the thumbnail job of a CI pipeline. See usage().
#include "mesh_view.h"  // <minigl/mesh.h> and <GL/gl.h>
#include "mesh_png.h"   // map_Kd images

#include <minigl/minigl.h>

#include <png.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

int usage(int status) {
  std::fputs(R"(usage: mgl-mesh [options] MODEL.obj OUT.png
       mgl-mesh [options] --primitive NAME OUT.png
Renders the model headlessly through miniGL, the camera framing it, and writes a PNG.

  --size WxH          image size (of each view with --turntable; default 512x512)
  --view AZ,EL        azimuth and elevation in degrees (default 30,20)
  --turntable N       N views around the model (azimuth + 360 i / N) as a contact sheet
  --wireframe         black edges over the lit model
  --lights 1|2        the key light alone, or with the fill light (default 2)
  --background R,G,B  0-255 each (default 38,43,51)
  --draw arrays|buffers|list   how the mesh reaches GL (default buffers)
  --info              print the mesh's counts and measurements
A material's map_Kd image (PNG, relative to its .mtl file) textures its faces, modulating
the lit colour, where the model has texture coordinates.
  --primitive NAME    cube, pyramid, cylinder, cone, uvsphere, icosphere, torus, disk
                      instead of a file
Exit status: 0 written, 1 the model cannot be read (the message names the file and
line), 2 usage, 3 rendering or writing failed.
)", status ? stderr : stdout);
  return status;
}

mglMesh* primitive(const std::string& name) {
  if (name == "cube") return mglMeshCube(1.5f);
  if (name == "pyramid") return mglMeshPyramid(1.5f, 1.5f);
  if (name == "cylinder") return mglMeshCylinder(0.7f, 1.6f, 48);
  if (name == "cone") return mglMeshCone(0.8f, 1.6f, 48);
  if (name == "uvsphere") return mglMeshUVSphere(1.0f, 48, 24);
  if (name == "icosphere") return mglMeshIcosphere(1.0f, 3);
  if (name == "torus") return mglMeshTorus(1.0f, 0.35f, 32, 64);
  if (name == "disk") return mglMeshDisk(0.4f, 1.0f, 48);
  return nullptr;
}

bool write_png(const char* path, int w, int h, const std::vector<unsigned char>& top_first) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = PNG_FORMAT_RGBA;
  return png_image_write_to_file(&img, path, 0, top_first.data(), 0, nullptr) != 0;
}

}  // namespace

int main(int argc, char** argv) {
  mglMeshView view = mglMeshViewDefault();
  int width = 512, height = 512, turntable = 0;
  bool info = false;
  std::string prim;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "mgl-mesh: %s needs a value\n", a.c_str());
        std::exit(usage(2));
      }
      return argv[++i];
    };
    char tail = 0;
    if (a == "-h" || a == "--help") return usage(0);
    if (a == "--size") {
      if (std::sscanf(value(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 || height <= 0 || width > 8192 ||
          height > 8192)
        return usage(2);
    } else if (a == "--view") {
      if (std::sscanf(value(), "%f,%f%c", &view.azimuth, &view.elevation, &tail) != 2 || !std::isfinite(view.azimuth) ||
          !std::isfinite(view.elevation))
        return usage(2);
    } else if (a == "--turntable") {
      if (std::sscanf(value(), "%d%c", &turntable, &tail) != 1 || turntable < 1 || turntable > 64) return usage(2);
    } else if (a == "--wireframe") {
      view.wireframe = 1;
    } else if (a == "--lights") {
      if (std::sscanf(value(), "%d%c", &view.lights, &tail) != 1 || view.lights < 1 || view.lights > 2) return usage(2);
    } else if (a == "--background") {
      int r, g, b;
      if (std::sscanf(value(), "%d,%d,%d%c", &r, &g, &b, &tail) != 3 || r < 0 || g < 0 || b < 0 || r > 255 || g > 255 ||
          b > 255)
        return usage(2);
      view.background[0] = r / 255.0f, view.background[1] = g / 255.0f, view.background[2] = b / 255.0f;
    } else if (a == "--draw") {
      const std::string d = value();
      if (d == "arrays") view.draw = MGL_VIEW_ARRAYS;
      else if (d == "buffers") view.draw = MGL_VIEW_BUFFERS;
      else if (d == "list") view.draw = MGL_VIEW_LIST;
      else return usage(2);
    } else if (a == "--info") {
      info = true;
    } else if (a == "--primitive") {
      prim = value();
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "mgl-mesh: unknown option %s\n", a.c_str());
      return usage(2);
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != (prim.empty() ? 2u : 1u)) return usage(2);
  const char* out = files.back().c_str();

  mglMesh* mesh = nullptr;
  const auto t0 = std::chrono::steady_clock::now();
  if (!prim.empty()) {
    mesh = primitive(prim);
    if (!mesh) {
      std::fprintf(stderr, "mgl-mesh: no primitive named %s\n", prim.c_str());
      return 2;
    }
  } else {
    char error[512];
    mesh = mglMeshLoadOBJ(files[0].c_str(), error, sizeof error);
    if (!mesh) {
      std::fprintf(stderr, "mgl-mesh: %s\n", error);
      return 1;
    }
    if (mesh->warning[0]) std::fprintf(stderr, "mgl-mesh: warning: %s\n", mesh->warning);
  }
  // The materials' map_Kd images (PNG), applied as textures where the mesh has texture
  // coordinates.
  mgl_mesh_png::Images images;
  if (prim.empty()) {
    images = mgl_mesh_png::read_images(mesh, files[0]);
    if (!images.warning.empty())
      std::fprintf(stderr, "mgl-mesh: warning: %s: the material is drawn untextured\n", images.warning.c_str());
  }
  const auto t1 = std::chrono::steady_clock::now();
  if (info) {
    float lo[3], hi[3];
    double c[3];
    mglMeshBounds(mesh, lo, hi);
    mglMeshCentroid(mesh, c);
    std::printf("%u vertices, %u triangles, %u groups, %u materials, %d textures%s\n", mesh->vertex_count,
                mesh->triangle_count, mesh->group_count, mesh->material_count, images.loaded,
                images.loaded && !mesh->texcoords ? " (unused: no texture coordinates)" : "");
    std::printf("area %.6g, volume %.6g, centroid (%.6g, %.6g, %.6g)\n", mglMeshArea(mesh), mglMeshVolume(mesh), c[0],
                c[1], c[2]);
    std::printf("bounds (%.6g, %.6g, %.6g) - (%.6g, %.6g, %.6g)\n", lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  }

  MGLconfig config;
  mglDefaultConfig(&config);
  MGLcontext* ctx = mglCreateContext(&config);
  const int views = turntable ? turntable : 1;
  const int cols = turntable ? static_cast<int>(std::ceil(std::sqrt(static_cast<double>(views)))) : 1;
  const int rows = (views + cols - 1) / cols;
  std::vector<unsigned char> cell(static_cast<std::size_t>(width) * height * 4);
  std::vector<unsigned char> sheet(static_cast<std::size_t>(width) * cols * height * rows * 4, 0);
  if (!ctx || !mglMakeCurrent(ctx, nullptr, width, height)) {
    std::fprintf(stderr, "mgl-mesh: cannot create a %dx%d context\n", width, height);
    mglMeshFree(mesh);
    return 3;
  }
  std::vector<GLuint> textures(mesh->material_count, 0);
  if (images.loaded) {
    mglMeshCreateTextures(mesh, images.images.data(), textures.data());
    view.textures = textures.data();
  }
  mglMeshViewState state{};
  const float azimuth0 = view.azimuth;
  for (int v = 0; v < views; ++v) {
    view.azimuth = azimuth0 + 360.0f * v / views;
    mglMeshViewRender(mesh, &view, &state, width, height);
    mglReadColor(ctx, cell.data());
    const int cx = v % cols, cy = v / cols;
    for (int y = 0; y < height; ++y)  // bottom row first in, top row first out
      std::memcpy(&sheet[((static_cast<std::size_t>(cy) * height + (height - 1 - y)) * width * cols +
                          static_cast<std::size_t>(cx) * width) * 4],
                  &cell[static_cast<std::size_t>(y) * width * 4], static_cast<std::size_t>(width) * 4);
  }
  const GLenum error = glGetError();
  const auto t2 = std::chrono::steady_clock::now();
  mglMeshViewRelease(&state);
  mglMeshDeleteTextures(mesh, textures.data());
  mglMakeCurrent(nullptr, nullptr, 0, 0);
  mglDestroyContext(ctx);
  const unsigned triangles = mesh->triangle_count;
  mglMeshFree(mesh);
  if (error != GL_NO_ERROR) {
    std::fprintf(stderr, "mgl-mesh: GL error 0x%04X while drawing (a bug: please report it)\n", error);
    return 3;
  }
  if (!write_png(out, width * cols, height * rows, sheet)) {
    std::fprintf(stderr, "mgl-mesh: cannot write %s\n", out);
    return 3;
  }
  const double load_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double render_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::printf("mgl-mesh: wrote %s (%dx%d, %d view%s, %u triangles; load %.1f ms, render %.1f ms)\n", out, width * cols,
              height * rows, views, views == 1 ? "" : "s", triangles, load_ms, render_ms);
  return 0;
}
