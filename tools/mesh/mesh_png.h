// Reading a material's map_Kd image for <minigl/mesh.h>'s textures: PNG through libpng,
// which the tools and the tests depend on and libminigl_mesh does not. Shared by mgl-mesh
// and its render test.
#pragma once

#include "../../include/minigl/mesh.h"  // as mesh_view.h includes it

#include <png.h>

#include <cstring>
#include <string>
#include <vector>

namespace mgl_mesh_png {

// The path of material texture `t` (mglMeshMaterial::texture) of the OBJ file `obj`.
inline std::string texture_path(const std::string& obj, const char* t) {
  if (!t || !*t) return {};
  if (t[0] == '/') return t;
  const std::size_t slash = obj.find_last_of('/');
  return slash == std::string::npos ? std::string(t) : obj.substr(0, slash + 1) + t;
}

// Decodes `path` into 8-bit RGBA, top row first; false (with `error` set) when it cannot.
inline bool read_png(const std::string& path, int& width, int& height, std::vector<unsigned char>& rgba,
                     std::string& error) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    error = path + ": " + img.message;
    return false;
  }
  img.format = PNG_FORMAT_RGBA;
  rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgba.data(), 0, nullptr)) {
    error = path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  width = static_cast<int>(img.width);
  height = static_cast<int>(img.height);
  return true;
}

// The images of every material of `m` loaded from `obj`: images[i].rgba null where a
// material has none or it cannot be read (the first such message in `warning`).
struct Images {
  std::vector<std::vector<unsigned char>> pixels;
  std::vector<mglMeshImage> images;
  std::string warning;
  int loaded = 0;
};

inline Images read_images(const mglMesh* m, const std::string& obj) {
  Images out;
  out.pixels.resize(m->material_count);
  out.images.assign(m->material_count, mglMeshImage{0, 0, nullptr});
  for (unsigned i = 0; i < m->material_count; ++i) {
    const std::string path = texture_path(obj, m->materials[i].texture);
    if (path.empty()) continue;
    std::string error;
    int w = 0, h = 0;
    if (!read_png(path, w, h, out.pixels[i], error)) {
      if (out.warning.empty()) out.warning = error;
      continue;
    }
    out.images[i] = mglMeshImage{w, h, out.pixels[i].data()};
    ++out.loaded;
  }
  return out;
}

}  // namespace mgl_mesh_png
