// Wavefront OBJ and MTL reading (mglMeshLoadOBJ, mglMeshParseOBJ). Statements read:
// v, vt, vn, f (any number of corners, v, v/vt, v//vn, v/vt/vn, negative indices
// relative to the end), g, o, usemtl, mtllib; newmtl, Kd, d, Tr, map_Kd in .mtl files.
// Others (s, l, p, vp, curves) are passed over. Faces become triangle fans. Every
// malformed statement is an error with the file name and line number; the input is
// never trusted (indices are range-checked, numbers parsed with their ends checked).
#include "mesh_internal.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace mgl::mesh {
namespace {

struct ParseError {
  std::string message;
};

struct Vec3 {
  float x, y, z;
};

// The statement's words, split on blanks.
std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f' || line[i] == '\v')) ++i;
    std::size_t j = i;
    while (j < line.size() && !(line[j] == ' ' || line[j] == '\t' || line[j] == '\r' || line[j] == '\f' || line[j] == '\v')) ++j;
    if (j > i) w.push_back(line.substr(i, j - i));
    i = j;
  }
  return w;
}

// Everything after the keyword, trimmed: names may contain blanks.
std::string rest_of(std::string_view line, std::string_view keyword) {
  std::size_t at = line.find(keyword);
  std::string_view r = at == std::string_view::npos ? std::string_view() : line.substr(at + keyword.size());
  while (!r.empty() && (r.front() == ' ' || r.front() == '\t')) r.remove_prefix(1);
  while (!r.empty() && (r.back() == ' ' || r.back() == '\t' || r.back() == '\r')) r.remove_suffix(1);
  return std::string(r);
}

class Reader {
 public:
  Reader(std::string name, std::string directory) : name_(std::move(name)), dir_(std::move(directory)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError{name_ + ":" + std::to_string(line_) + ": " + what};
  }

  float number(std::string_view w, const char* what) const {
    std::string_view digits = w;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    float v = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    // Out of range is read as the nearest float (inf or 0), as strtof does; junk is an error.
    if (digits.empty() || end != digits.data() + digits.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
      fail(std::string(what) + ": \"" + std::string(w.substr(0, 40)) + "\" is not a number");
    if (ec == std::errc::result_out_of_range) v = std::strtof(std::string(digits).c_str(), nullptr);
    return v;
  }

  void vec(const std::vector<std::string_view>& w, int min, int max, std::vector<Vec3>& into, const char* what) {
    const int n = static_cast<int>(w.size()) - 1;
    if (n < min || n > max)
      fail(std::string(what) + " needs " + std::to_string(min) + (min == max ? "" : " to " + std::to_string(max)) +
           " numbers, not " + std::to_string(n));
    Vec3 v{0, 0, 0};
    v.x = number(w[1], what);
    if (n > 1) v.y = number(w[2], what);
    if (n > 2) v.z = number(w[3], what);
    into.push_back(v);
  }

  // An index of a face corner: 1-based, or negative counting back from the end.
  std::size_t index(std::string_view w, std::size_t count, const char* what) const {
    const std::string s(w.substr(0, 40));
    long long v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (w.empty() || end != w.data() + w.size() || ec != std::errc())
      fail(std::string("face: \"") + s + "\" is not a " + what + " index");
    if (v == 0) fail(std::string("face: ") + what + " index 0 (OBJ counts from 1)");
    if (v > 0 && static_cast<unsigned long long>(v) <= count) return static_cast<std::size_t>(v - 1);
    if (v < 0 && static_cast<unsigned long long>(-(v + 1)) < count) return count - static_cast<std::size_t>(-v);
    const std::string noun = count == 1 ? what : std::string(what) == "vertex" ? "vertices" : std::string(what) + "s";
    fail(std::string("face: ") + what + " index " + s + " but only " + std::to_string(count) + " " + noun +
         (count == 1 ? " is" : " are") + " defined so far");
  }

  void face(const std::vector<std::string_view>& w, Mesh& m) {
    if (w.size() < 4) fail("face needs at least 3 corners, not " + std::to_string(w.size() - 1));
    corners_.clear();
    for (std::size_t i = 1; i < w.size(); ++i) {
      const std::string_view c = w[i];
      const std::size_t s1 = c.find('/');
      const std::size_t s2 = s1 == std::string_view::npos ? std::string_view::npos : c.find('/', s1 + 1);
      if (s2 != std::string_view::npos && c.find('/', s2 + 1) != std::string_view::npos)
        fail("face: corner \"" + std::string(c) + "\" has more than v/vt/vn");
      Key k;
      k.v = index(c.substr(0, s1), positions_.size(), "vertex");
      if (s1 != std::string_view::npos) {
        const std::string_view t = c.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
        if (!t.empty()) k.t = index(t, texcoords_.size(), "texture coordinate") + 1;
        if (s2 != std::string_view::npos) {
          const std::string_view n = c.substr(s2 + 1);
          if (n.empty()) fail("face: corner \"" + std::string(c) + "\" ends in an empty normal index");
          k.n = index(n, normals_.size(), "normal") + 1;
        } else if (t.empty()) {
          fail("face: corner \"" + std::string(c) + "\" has an empty texture coordinate index");
        }
      }
      if (!k.n) missing_normals_ = true;
      if (k.t) any_texcoords_ = true;
      corners_.push_back(vertex(k, m));
    }
    start_group_if_needed(m);
    for (std::size_t i = 2; i < corners_.size(); ++i) {
      m.indices.push_back(corners_[0]);
      m.indices.push_back(corners_[i - 1]);
      m.indices.push_back(corners_[i]);
    }
    m.groups.back().triangle_count += static_cast<unsigned>(corners_.size() - 2);
    if (m.indices.size() / 3 > 0xFFFFFFFFull / 4) fail("too many triangles");
  }

  void parse(std::string_view text, Mesh& m) {
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string_view::npos) eol = text.size();
      std::string_view line = text.substr(pos, eol - pos);
      pos = eol + 1;
      ++line_;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      if (line.find('\0') != std::string_view::npos) fail("a NUL byte: not a text file");
      const auto w = words_of(line);
      if (w.empty()) continue;
      const std::string_view k = w[0];
      if (k == "v") {
        // x y z [w] and, in some exporters, r g b after them: the colour is passed over.
        if (w.size() != 4 && w.size() != 5 && w.size() != 7) fail("vertex needs 3 numbers (x y z), not " + std::to_string(w.size() - 1));
        std::vector<std::string_view> xyz(w.begin(), w.begin() + 4);
        vec(xyz, 3, 3, positions_, "vertex");
        for (std::size_t i = 4; i < w.size(); ++i) number(w[i], "vertex");
      } else if (k == "vt") {
        vec(w, 1, 3, texcoords_, "texture coordinate");
      } else if (k == "vn") {
        vec(w, 3, 3, normals_, "normal");
      } else if (k == "f" || k == "fo") {
        face(w, m);
      } else if (k == "g" || k == "o") {
        group_name_ = rest_of(line, k);
        need_group_ = true;
      } else if (k == "usemtl") {
        if (w.size() < 2) fail("usemtl needs a material name");
        const std::string name = rest_of(line, "usemtl");
        material_ = -1;
        for (std::size_t i = 0; i < m.materials.size(); ++i)
          if (name == m.materials[i].name) material_ = static_cast<int>(i);
        if (material_ < 0) {
          // A material no .mtl defined: keep the name so the group shows it, default colour.
          mglMeshMaterial mat = default_material(name);
          m.materials.push_back(mat);
          material_ = static_cast<int>(m.materials.size() - 1);
          warn(name_ + ":" + std::to_string(line_) + ": material \"" + name + "\" is not defined by any .mtl read");
        }
        need_group_ = true;
      } else if (k == "mtllib") {
        if (w.size() < 2) fail("mtllib needs a file name");
        for (std::size_t i = 1; i < w.size(); ++i) mtllib(std::string(w[i]), m);
      } else if (k == "s" || k == "l" || k == "p" || k == "vp" || k == "cstype" || k == "deg" || k == "curv" ||
                 k == "curv2" || k == "surf" || k == "parm" || k == "end" || k == "bmat" || k == "step" ||
                 k == "mg" || k == "lod" || k == "usemap" || k == "maplib" || k == "shadow_obj" || k == "trace_obj" ||
                 k == "ctech" || k == "stech" || k == "bevel" || k == "c_interp" || k == "d_interp" ||
                 k == "trim" || k == "hole" || k == "scrv" || k == "sp" || k == "con") {
        // Smoothing groups, lines, points, free-form geometry: not drawn.
      } else {
        fail("unknown statement \"" + std::string(k.substr(0, 40)) + "\"");
      }
    }
    finish(m);
  }

  std::string warning;

 private:
  struct Key {
    std::size_t v = 0, t = 0, n = 0;  // t and n: index + 1, 0 when absent
    bool operator==(const Key& o) const { return v == o.v && t == o.t && n == o.n; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (k.v * 0x9E3779B97F4A7C15ull) ^ (k.t * 0xBF58476D1CE4E5B9ull) ^ (k.n * 0x94D049BB133111EBull);
    }
  };

  static mglMeshMaterial default_material(const std::string& name) {
    mglMeshMaterial mat{};
    std::snprintf(mat.name, sizeof mat.name, "%s", name.c_str());
    mat.diffuse[0] = mat.diffuse[1] = mat.diffuse[2] = 0.8f;
    mat.diffuse[3] = 1.0f;
    return mat;
  }

  void warn(const std::string& w) {
    if (warning.empty()) warning = w;
  }

  unsigned vertex(const Key& k, Mesh& m) {
    auto [it, added] = map_.try_emplace(k, static_cast<unsigned>(keys_.size()));
    if (added) {
      if (keys_.size() >= 0xFFFFFFF0u) fail("too many vertices");
      keys_.push_back(k);
    }
    (void)m;
    return it->second;
  }

  void start_group_if_needed(Mesh& m) {
    if (!need_group_ && !m.groups.empty()) return;
    if (!m.groups.empty() && m.groups.back().triangle_count == 0) m.groups.pop_back();
    mglMeshGroup g{};
    std::snprintf(g.name, sizeof g.name, "%s", group_name_.c_str());
    g.first_triangle = static_cast<unsigned>(m.indices.size() / 3);
    g.material = material_;
    m.groups.push_back(g);
    need_group_ = false;
  }

  void mtllib(const std::string& file, Mesh& m) {
    if (dir_.empty()) {
      warn(name_ + ":" + std::to_string(line_) + ": mtllib " + file + " not read (no directory to look in)");
      return;
    }
    const std::string path = dir_ + "/" + file;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      warn(name_ + ":" + std::to_string(line_) + ": cannot open " + path + ": materials get the default colour");
      return;
    }
    std::ostringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    // The material file's own errors name it and its line.
    const std::string saved_name = name_;
    const std::size_t saved_line = line_;
    name_ = path;
    line_ = 0;
    std::size_t pos = 0;
    mglMeshMaterial* cur = nullptr;
    while (pos < text.size()) {
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string::npos) eol = text.size();
      std::string_view line = std::string_view(text).substr(pos, eol - pos);
      pos = eol + 1;
      ++line_;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      const auto w = words_of(line);
      if (w.empty()) continue;
      if (w[0] == "newmtl") {
        if (w.size() < 2) fail("newmtl needs a name");
        m.materials.push_back(default_material(rest_of(line, "newmtl")));
        cur = &m.materials.back();
      } else if (w[0] == "Kd" || w[0] == "d" || w[0] == "Tr" || w[0] == "map_Kd") {
        if (!cur) fail(std::string(w[0]) + " before any newmtl");
        if (w[0] == "Kd") {
          if (w.size() != 4) fail("Kd needs 3 numbers (r g b), not " + std::to_string(w.size() - 1));
          for (int c = 0; c < 3; ++c) cur->diffuse[c] = number(w[1 + c], "Kd");
        } else if (w[0] == "map_Kd") {
          if (w.size() < 2) fail("map_Kd needs a file name");
          // Relative to the .mtl file, which is relative to the OBJ file: made relative to the
          // OBJ file's directory.
          const std::string image(w.back());
          const std::size_t slash = file.find_last_of('/');
          const std::string from_obj =
              image[0] == '/' || slash == std::string::npos ? image : file.substr(0, slash + 1) + image;
          std::snprintf(cur->texture, sizeof cur->texture, "%s", from_obj.c_str());
        } else {
          if (w.size() != 2) fail(std::string(w[0]) + " needs 1 number");
          const float v = number(w[1], w[0] == "d" ? "d" : "Tr");
          cur->diffuse[3] = w[0] == "d" ? v : 1.0f - v;
        }
      }  // Ka, Ks, Ns, illum, other maps: not used by the fixed-function drawing here
    }
    name_ = saved_name;
    line_ = saved_line;
  }

  void finish(Mesh& m) {
    if (m.indices.empty()) throw ParseError{name_ + ": no faces in its " + std::to_string(line_) + " lines"};
    if (!m.groups.empty() && m.groups.back().triangle_count == 0) m.groups.pop_back();
    const std::size_t n = keys_.size();
    m.positions.resize(n * 3);
    m.normals.resize(n * 3);
    if (any_texcoords_) m.texcoords.resize(n * 2);
    for (std::size_t i = 0; i < n; ++i) {
      const Key& k = keys_[i];
      const Vec3& p = positions_[k.v];
      m.positions[3 * i] = p.x, m.positions[3 * i + 1] = p.y, m.positions[3 * i + 2] = p.z;
      if (k.n) {
        const Vec3& q = normals_[k.n - 1];
        m.normals[3 * i] = q.x, m.normals[3 * i + 1] = q.y, m.normals[3 * i + 2] = q.z;
      }
      if (any_texcoords_ && k.t) {
        const Vec3& t = texcoords_[k.t - 1];
        m.texcoords[2 * i] = t.x, m.texcoords[2 * i + 1] = t.y;
      }
    }
    if (missing_normals_) compute_normals(m);
    // Materials the groups refer to stay valid: they were appended, never removed.
  }

  std::string name_, dir_;
  std::size_t line_ = 0;
  std::vector<Vec3> positions_, texcoords_, normals_;
  std::vector<Key> keys_;
  std::unordered_map<Key, unsigned, KeyHash> map_;
  std::vector<unsigned> corners_;
  std::string group_name_;
  int material_ = -1;
  bool need_group_ = true, missing_normals_ = false, any_texcoords_ = false;
};

void set_error(char* error, std::size_t size, const std::string& message) {
  if (error && size) std::snprintf(error, size, "%s", message.c_str());
}

}  // namespace
}  // namespace mgl::mesh

using namespace mgl::mesh;

extern "C" mglMesh* mglMeshParseOBJ(const char* text, size_t length, const char* name, const char* directory,
                                    char* error, size_t error_size) {
  set_error(error, error_size, "");
  if (!text && length) {
    set_error(error, error_size, "mglMeshParseOBJ: no text");
    return nullptr;
  }
  Reader r(name ? name : "(memory)", directory ? directory : "");
  Mesh m;
  try {
    r.parse(std::string_view(text ? text : "", length), m);
  } catch (const ParseError& e) {
    set_error(error, error_size, e.message);
    return nullptr;
  } catch (const std::bad_alloc&) {
    set_error(error, error_size, std::string(name ? name : "(memory)") + ": out of memory");
    return nullptr;
  }
  return publish(std::move(m), r.warning);
}

extern "C" mglMesh* mglMeshLoadOBJ(const char* path, char* error, size_t error_size) {
  if (!path) {
    set_error(error, error_size, "mglMeshLoadOBJ: no file name");
    return nullptr;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    set_error(error, error_size, std::string(path) + ": cannot open: " + std::strerror(errno));
    return nullptr;
  }
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::string dir = path;
  const std::size_t slash = dir.find_last_of('/');
  dir = slash == std::string::npos ? "." : dir.substr(0, slash == 0 ? 1 : slash);
  return mglMeshParseOBJ(text.data(), text.size(), path, dir.c_str(), error, error_size);
}
