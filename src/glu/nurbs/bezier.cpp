#include "bezier.hpp"

namespace mgl::glu::nurbs {

KnotDirection select_knots(const float* knots, int n, int order) {
  KnotDirection d;
  d.order = order;
  const int k = order;
  // The valid range runs from knot k - 1 to knot n - k; each end's run of equal knots
  // belongs to its breakpoint.
  int last = n - k;
  for (const float v = knots[last]; last != n && identical(knots[last], v);) ++last;
  int first = k - 1;
  const float v0 = knots[first];
  while (first != n && identical(knots[first], v0)) ++first;
  int run = first - 1;
  while (run >= 0 && identical(v0, knots[run])) --run;
  d.breaks.push_back({v0, first - (run + 1), 0});
  for (int i = first; i != last; ++i) {
    auto& b = d.breaks.back();
    if (identical(knots[i], b.value)) {
      ++b.multi;
    } else {
      b.def = k - b.multi;
      d.breaks.push_back({knots[i], 1, 0});
    }
  }
  d.breaks.back().def = k - d.breaks.back().multi;
  if (d.breaks.size() < 2) return d;

  // The knots the segments depend on, overwritten as knots are inserted: each
  // breakpoint, from the last, gets def - 1 more copies of its value.
  const int begin = first - k, end = last + d.breaks.back().def;
  if (begin < 0 || end > n || end - begin < k) return d;
  std::vector<float> kv(knots + begin, knots + end);
  const int m = end - begin;
  int mid = (m - 1) - k + d.breaks.back().multi;
  for (int b = static_cast<int>(d.breaks.size()) - 1; b >= 0; --b) {
    mid -= d.breaks[b].multi;
    const int insertions = d.breaks[b].def - 1;
    if (insertions <= 0) continue;
    const float value = d.breaks[b].value;
    const int kf = (mid - insertions) + (k - 1);
    if (mid - insertions + 1 < 0 || kf < -1 || kf + insertions >= m) return d;
    for (int kl = kf + insertions; kl != kf; --kl) {
      for (int kt = kl, kh = mid; kt != kf; --kh, --kt) d.factors.push_back((value - kv[kh]) / (kv[kt] - kv[kh]));
      kv[kl] = value;
    }
  }
  d.first_point = begin;
  d.in_points = m - k;
  d.offset = d.breaks.front().def > 1 ? d.breaks.front().def - 1 : 0;
  d.valid = true;
  return d;
}

void insert_knots(const KnotDirection& d, float* p, int stride, int nc) {
  std::size_t f = 0;
  // p[a] = t p[a] + (1 - t) p[b], one insertion step.
  auto blend = [&](int a, int b) {
    const float t = d.factors[f++];
    const float u = 1.0f - t;
    float* x = p + a * stride;
    const float* z = p + b * stride;
    for (int c = 0; c < nc; ++c) x[c] = t * x[c] + u * z[c];
  };
  auto copy = [&](int to, int from) {
    for (int c = 0; c < nc; ++c) p[to * stride + c] = p[from * stride + c];
  };
  int src = d.in_points - 1;
  int dst = d.segments() * d.order + d.offset - 1;
  // The last breakpoint's insertions act on the points in place.
  for (int end = src - d.breaks.back().def; src != end; ++end)
    for (int p1 = src, p2 = src - 1; p2 != end; p1 = p2, --p2) blend(p1, p2);
  // Then, breakpoint by breakpoint to the left, the points move to their segment
  // (the last one of each segment duplicated as the next one's first) while the
  // insertions at that breakpoint are made.
  for (int b = d.segments() - 1; b >= 0; --b) {
    for (int m = d.breaks[b].multi; m > 0; --m) copy(dst--, src--);
    for (int end = src - d.breaks[b].def; src != end; ++end, --dst) {
      copy(dst, src);
      for (int p1 = src, p2 = src - 1; p2 != end; p1 = p2, --p2) blend(p1, p2);
    }
  }
}

bool make_curve_quilt(Quilt& q, const float* knots, int count, const float* ctl, int stride, int order) {
  q.dims = 1;
  q.dir[0] = select_knots(knots, count, order);
  const KnotDirection& d = q.dir[0];
  if (!d.valid) return false;
  q.pts.assign(static_cast<std::size_t>(d.out_points() > d.in_points ? d.out_points() : d.in_points) * q.ncoords,
               0.0f);
  for (int i = 0; i < d.in_points; ++i)
    for (int c = 0; c < q.ncoords; ++c)
      q.pts[static_cast<std::size_t>(i) * q.ncoords + c] = ctl[(d.first_point + i) * stride + c];
  insert_knots(d, q.pts.data(), q.ncoords, q.ncoords);
  return true;
}

bool make_surface_quilt(Quilt& q, const float* sknots, int scount, const float* tknots, int tcount,
                        const float* ctl, int sstride, int tstride, int sorder, int torder) {
  q.dims = 2;
  q.dir[0] = select_knots(sknots, scount, sorder);
  q.dir[1] = select_knots(tknots, tcount, torder);
  const KnotDirection& s = q.dir[0];
  const KnotDirection& t = q.dir[1];
  if (!s.valid || !t.valid) return false;
  const int sdim = s.out_points() > s.in_points ? s.out_points() : s.in_points;
  const int tdim = t.out_points() > t.in_points ? t.out_points() : t.in_points;
  // The layout's u stride is the converted width, as libGLU lays the quilt out.
  if (sdim != s.out_points()) return false;
  q.pts.assign(static_cast<std::size_t>(sdim) * tdim * q.ncoords, 0.0f);
  for (int j = 0; j < t.in_points; ++j)
    for (int i = 0; i < s.in_points; ++i)
      for (int c = 0; c < q.ncoords; ++c)
        q.pts[(static_cast<std::size_t>(j) * sdim + i) * q.ncoords + c] =
            ctl[(s.first_point + i) * sstride + (t.first_point + j) * tstride + c];
  // u first on every input row, then v on every converted column.
  for (int j = 0; j < t.in_points; ++j)
    insert_knots(s, q.pts.data() + static_cast<std::size_t>(j) * sdim * q.ncoords, q.ncoords, q.ncoords);
  for (int i = s.offset; i < s.offset + s.segments() * s.order; ++i)
    insert_knots(t, q.pts.data() + static_cast<std::size_t>(i) * q.ncoords, sdim * q.ncoords, q.ncoords);
  return true;
}

}  // namespace mgl::glu::nurbs
