// Helpers for scene files, compiled into both sides with them. Everything is in an
// anonymous namespace: an inline function that calls GL would otherwise be one
// symbol with a miniGL body and a Mesa body, and the linker would keep only one.
//
// The random generator is integer-only (SplitMix64) and turns its output into floats
// exactly, so both compilations of a scene draw the same triangles from the same seed.
// Both compilations use the same compiler flags and the same libm, so floating-point
// arithmetic in scenes (std::sin, std::pow included) gives identical values on both sides.
#pragma once

#include <GL/gl.h>

#include "scene.hpp"

#include <cmath>
#include <cstdint>

namespace {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed * 0xD1B54A32D192ED03ull + 0x2545F4914F6CDD1Dull) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), a multiple of 2^-24: exactly representable as a float.
  float uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }
  float range(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n).
  int below(int n) { return static_cast<int>((next() >> 33) % static_cast<std::uint64_t>(n)); }
  // Log-uniform in [lo, hi): sizes spread over several orders of magnitude.
  float log_range(float lo, float hi) { return lo * std::pow(hi / lo, uniform()); }

 private:
  std::uint64_t state_;
};

// A 24-bit colour from an index, never black, for telling triangles apart.
inline void id_color(unsigned index) {
  std::uint64_t z = (static_cast<std::uint64_t>(index) + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 31)) * 0xBF58476D1CE4E5B9ull;
  glColor3ub(static_cast<GLubyte>(0x30 | (z & 0xFF)), static_cast<GLubyte>((z >> 8) & 0xFF),
             static_cast<GLubyte>((z >> 16) & 0xFF));
}

// Projection mapping object coordinates to window pixels (0..w, 0..h), z in [-1, 1].
inline void pixel_projection(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// A new 2x2 RGBA texture (red, green / blue, yellow), bound to GL_TEXTURE_2D with
// NEAREST filtering, under the environment `env`; returns its name.
inline GLuint bind_quad_texture(GLenum env) {
  const GLubyte texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(env));
  return tex;
}

// Records a value for the harness to compare between the sides (Image::values).
inline void record(const mgl::harness::SceneParams& p, double v) {
  if (p.values) p.values->push_back(v);
}

// Records the 16 floats of a matrix as glGetFloatv returns them.
inline void record_matrix(const mgl::harness::SceneParams& p, GLenum which) {
  GLfloat m[16];
  glGetFloatv(which, m);
  for (GLfloat x : m) record(p, x);
}

inline void clear_to(float r, float g, float b) {
  glClearColor(r, g, b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// A colour from a hue in [0, 1), fully saturated: vivid smooth gradients.
inline void hue_color(float h, float alpha = 1.0f) {
  h -= static_cast<float>(static_cast<int>(h));
  const float x = h * 6.0f;
  const int sector = static_cast<int>(x);
  const float f = x - static_cast<float>(sector);
  float r = 0, g = 0, b = 0;
  switch (sector) {
    case 0: r = 1; g = f; break;
    case 1: r = 1 - f; g = 1; break;
    case 2: g = 1; b = f; break;
    case 3: g = 1 - f; b = 1; break;
    case 4: r = f; b = 1; break;
    default: r = 1; b = 1 - f; break;
  }
  glColor4f(r, g, b, alpha);
}

}  // namespace
