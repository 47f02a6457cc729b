// Helpers for the textbook tests: the C API's two-call list protocol (size, then fill)
// as a std::vector, and pixel sets for comparing algorithms with each other and with
// rendered images. No GL header: the tests reach GL only through the harness.
#pragma once

#include <minigl/textbook.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace tbtest {

// Calls fill(nullptr, 0) for the length, then fill(buffer, length); both must agree.
template <class T, class Fill>
std::vector<T> collect(Fill&& fill) {
  const int n = fill(static_cast<T*>(nullptr), 0);
  REQUIRE(n >= 0);
  std::vector<T> out(static_cast<std::size_t>(n));
  REQUIRE(fill(out.data(), n) == n);
  return out;
}

using PixelSet = std::set<std::pair<int, int>>;

inline PixelSet to_set(const std::vector<MGLtbPixel>& pixels) {
  PixelSet s;
  for (const MGLtbPixel& p : pixels) s.insert({p.x, p.y});
  return s;
}

inline PixelSet to_set(const std::vector<MGLtbSpan>& spans) {
  PixelSet s;
  for (const MGLtbSpan& sp : spans)
    for (int x = sp.x_start; x < sp.x_end; ++x) s.insert({x, sp.y});
  return s;
}

inline std::vector<MGLtbPixel> bresenham(int x0, int y0, int x1, int y1) {
  return collect<MGLtbPixel>([&](MGLtbPixel* b, int c) { return mgltbLineBresenham(x0, y0, x1, y1, b, c); });
}

inline std::vector<MGLtbSpan> fill(const std::vector<MGLtbVec2>& v, int rule) {
  return collect<MGLtbSpan>(
      [&](MGLtbSpan* b, int c) { return mgltbFillPolygon(v.data(), static_cast<int>(v.size()), rule, b, c); });
}

// Elements of a not in b.
inline PixelSet minus(const PixelSet& a, const PixelSet& b) {
  PixelSet out;
  for (const auto& p : a)
    if (!b.count(p)) out.insert(p);
  return out;
}

}  // namespace tbtest
