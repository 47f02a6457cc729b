// Evaluator state (GL 1.5 § 5.1, tables 6.24-6.25): the one- and two-dimensional maps
// of every target and the grids of glMapGrid. The enables live in Capabilities; the
// grids and enables are GL_EVAL_BIT's, the maps are no attribute group's.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <vector>

namespace mgl {

namespace eval {
inline constexpr int kMaxOrder = 30;  // GL_MAX_EVAL_ORDER
}

// The map targets in one order for both dimensions (table 5.1).
enum class MapTarget : int { vertex3, vertex4, index, color4, normal, texcoord1, texcoord2, texcoord3, texcoord4 };
inline constexpr int kMapTargets = 9;

struct Map1 {
  int order = 1;
  float u1 = 0.0f, u2 = 1.0f;
  float du = 0.0f;  // 1 / (u2 - u1), as Mesa keeps it (0 until glMap1 sets it)
  std::vector<float> points;  // order x components, then zero padding (vertex/evaluator.cpp reads past the last)
};

struct Map2 {
  int uorder = 1, vorder = 1;
  float u1 = 0.0f, u2 = 1.0f, v1 = 0.0f, v2 = 1.0f;
  float du = 0.0f, dv = 0.0f;
  std::vector<float> points;  // uorder x vorder x components (v fastest), then zero padding
};

struct MapGrids {
  int un1 = 1;
  float u1_1 = 0.0f, u2_1 = 1.0f, du1 = 0.0f;  // glMapGrid1; du as Mesa computes it, 0 before
  int un2 = 1, vn2 = 1;
  float u1_2 = 0.0f, u2_2 = 1.0f, v1_2 = 0.0f, v2_2 = 1.0f, du2 = 0.0f, dv2 = 0.0f;
};

struct EvalState {
  std::array<Map1, kMapTargets> map1 = initial<Map1>();
  std::array<Map2, kMapTargets> map2 = initial<Map2>();
  MapGrids grids;

  // The initial maps (§ 5.1): order 1 with the current values' defaults.
  template <typename M>
  static std::array<M, kMapTargets> initial() {
    static const float vertex[4] = {0, 0, 0, 1}, index[1] = {1}, color[4] = {1, 1, 1, 1}, normal[3] = {0, 0, 1},
                       texcoord[4] = {0, 0, 0, 1};
    const float* init[kMapTargets] = {vertex, vertex, index, color, normal, texcoord, texcoord, texcoord, texcoord};
    const int n[kMapTargets] = {3, 4, 1, 4, 3, 1, 2, 3, 4};
    std::array<M, kMapTargets> maps;
    for (int t = 0; t < kMapTargets; ++t) {
      maps[static_cast<std::size_t>(t)].points.assign(init[t], init[t] + n[t]);
      maps[static_cast<std::size_t>(t)].points.resize(static_cast<std::size_t>(4 * n[t]), 0.0f);
    }
    return maps;
  }
};

}  // namespace mgl
