#include "backend/tiles.hpp"

#include "backend/workers.hpp"

#include <algorithm>
#include <cmath>
#include <new>

namespace mgl::backend {

namespace {

// Whether some pixel centre of r may be inside every edge: each edge function's largest
// value over r's pixel centres must be non-negative (a necessary condition, exact per
// edge, so a tile is only skipped when the rasterizer would draw nothing in it).
bool may_cover(const raster::EdgeFunction* edges, int edge_count, const raster::Rect& r) {
  for (int i = 0; i < edge_count; ++i) {
    const raster::EdgeFunction& e = edges[i];
    const std::int64_t x = e.dx > 0 ? r.x1 - 1 : r.x0, y = e.dy > 0 ? r.y1 - 1 : r.y0;
    if (e.c + e.dx * x + e.dy * y < 0) return false;
  }
  return true;
}

// Keeps the bits of `dst` where `mask` is zero (the write masks of § 4.2.2).
template <class T>
void fill_masked(T* dst, std::size_t n, T value, T mask) {
  const T keep = static_cast<T>(~mask), set = static_cast<T>(value & mask);
  for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<T>((dst[i] & keep) | set);
}

void clear_rect(Framebuffer& fb, const ClearCommand& c, const raster::Rect& r) {
  const std::size_t w = static_cast<std::size_t>(r.x1 - r.x0);
  if (c.color) {
    if (c.color_mask == 0xFFFFFFFFu)
      for (int y = r.y0; y < r.y1; ++y) std::fill_n(fb.color_row(y) + r.x0, w, c.color_value);
    else
      for (int y = r.y0; y < r.y1; ++y) fill_masked(fb.color_row(y) + r.x0, w, c.color_value, c.color_mask);
  }
  if (c.depth)
    for (int y = r.y0; y < r.y1; ++y) std::fill_n(fb.depth_row(y) + r.x0, w, c.depth_value);
  if (c.stencil) {
    if (c.stencil_mask == 0xFF)
      for (int y = r.y0; y < r.y1; ++y) std::fill_n(fb.stencil_row(y) + r.x0, w, c.stencil_value);
    else
      for (int y = r.y0; y < r.y1; ++y) fill_masked(fb.stencil_row(y) + r.x0, w, c.stencil_value, c.stencil_mask);
  }
}

}  // namespace

TileBins::TileBins(Framebuffer& fb) : fb_(fb), threads_(default_thread_count()) {
  for (Commands& c : commands_) c.owner = this;
}

TileBins::~TileBins() { land(); }

void TileBins::set_threads(int threads) { threads_ = threads > 0 ? threads : default_thread_count(); }

void TileBins::fit_grid() {
  if (fb_.width() == width_ && fb_.height() == height_) return;
  land();  // the commands in flight were binned for the old grid
  width_ = fb_.width();
  height_ = fb_.height();
  cols_ = (width_ + kTileSize - 1) / kTileSize;
  rows_ = (height_ + kTileSize - 1) / kTileSize;
  for (Commands& c : commands_) c.bins.resize(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_));
}

raster::Rect TileBins::tile_rect(int tx, int ty) const {
  return raster::Rect{tx * kTileSize, ty * kTileSize, std::min((tx + 1) * kTileSize, width_),
                      std::min((ty + 1) * kTileSize, height_)};
}

std::uint32_t TileBins::add_state(const raster::RasterState& state, const raster::Rect& clip) {
  fit_grid();
  std::vector<StateSlot>& states = commands_[filling_].states;
  states.push_back(StateSlot{state, clip});
  return static_cast<std::uint32_t>(states.size() - 1);
}

bool TileBins::bin_across(Commands& c, const raster::Rect& r, const raster::EdgeFunction* edges, int edge_count,
                          std::uint32_t index) {
  const int tx0 = r.x0 >> kTileShift, tx1 = (r.x1 - 1) >> kTileShift;
  const int ty0 = r.y0 >> kTileShift, ty1 = (r.y1 - 1) >> kTileShift;
  bool binned = false;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      // Skip the tiles its edges miss.
      if (!may_cover(edges, edge_count, intersect(r, tile_rect(tx, ty)))) continue;
      c.bins[static_cast<std::size_t>(ty) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(tx)].push_back(index);
      ++c.entries;
      binned = true;
    }
  }
  return binned;
}

void TileBins::allocate_arena(Commands& c) {
  c.arena.reset((kMaxPrimitiveBytes + sizeof(RecordHeader) + kMaxRecordBytes) / 8);
}

void TileBins::add_primitive(std::uint32_t slot, const raster::EdgePrimitive& prim) {
  add_record(slot, prim.bounds, prim.edge.data(), prim.edge_count, sizeof(raster::EdgePrimitive), nullptr,
             [&](void* record) { new (record) raster::EdgePrimitive(prim); });
}

void TileBins::add_clear(const ClearCommand& clear) {
  fit_grid();
  const raster::Rect r = intersect(clear.rect, raster::Rect{0, 0, width_, height_});
  if (empty(r)) return;
  Commands& c = commands_[filling_];
  const auto index = static_cast<std::uint32_t>(c.clears.size()) | kClearBit;
  c.clears.push_back(clear);
  // A clear of every byte of every buffer the drawable has over a whole tile makes what
  // the tile's bin held so far invisible: the bin restarts with the clear.
  const bool all = clear.color && clear.unmasked() && (clear.depth || !fb_.has_depth()) &&
                   (clear.stencil || !fb_.has_stencil());
  for (int ty = r.y0 / kTileSize; ty <= (r.y1 - 1) / kTileSize; ++ty) {
    for (int tx = r.x0 / kTileSize; tx <= (r.x1 - 1) / kTileSize; ++tx) {
      const raster::Rect t = tile_rect(tx, ty);
      std::vector<std::uint32_t>& bin = c.bins[static_cast<std::size_t>(ty) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(tx)];
      if (all && r.x0 <= t.x0 && r.y0 <= t.y0 && r.x1 >= t.x1 && r.y1 >= t.y1) bin.clear();
      bin.push_back(index);
      ++c.entries;
    }
  }
  if (c.entries >= kMaxEntries) submit();
}

void TileBins::run_command(const Commands& c, std::uint32_t entry, const raster::Rect& t,
                           raster::EdgePrimitive& scratch) {
  if (entry & kClearBit) {
    const ClearCommand& clear = c.clears[entry & ~kClearBit];
    const raster::Rect r = intersect(clear.rect, t);
    if (!empty(r)) clear_rect(fb_, clear, r);
    return;
  }
  const std::uint64_t* at = c.arena.get() + entry;
  const RecordHeader& h = *std::launder(reinterpret_cast<const RecordHeader*>(at));
  const StateSlot& s = c.states[h.slot];
  const void* payload = at + kHeaderWords;
  const raster::EdgePrimitive& prim = h.expand ? h.expand(payload, s.state, fb_.height(), scratch)
                                               : *std::launder(static_cast<const raster::EdgePrimitive*>(payload));
  const raster::Rect r = intersect(intersect(s.clip, t), prim.bounds);
  if (empty(r)) return;
  raster::draw_edge_primitive(s.state, prim, fb_, r);
}

// A job of the worker pool is a run of tiles of one row. Runs of kRunTiles tiles let
// every thread share the work of a submission whose primitives lie in one or two rows
// (consecutive primitives usually do: at 1920x1080 a row held 60-100 % of a
// submission's bin entries). A submission with clears has whole rows as jobs instead: a
// clear that is the first command of every tile of the run that it reaches is done
// first over the run's whole rows of pixels, and only rows as wide as the drawable are
// contiguous memory, which memset fills at full speed (runs of 4 tiles made the clear
// workload 5 times slower at 1920x1080). The tiles' own commands follow, tile by tile,
// while the run is in the cache.
int TileBins::plan_jobs(Commands& c) const {
  c.job_tiles = c.clears.empty() ? std::min(kRunTiles, cols_) : cols_;
  return rows_ * ((cols_ + c.job_tiles - 1) / c.job_tiles);
}

void TileBins::run_tiles(Commands& c, int job) {
  const int runs = (cols_ + c.job_tiles - 1) / c.job_tiles;
  const int ty = job / runs, tx0 = job % runs * c.job_tiles, tx1 = std::min(cols_, tx0 + c.job_tiles);
  std::vector<std::uint32_t>* bins = &c.bins[static_cast<std::size_t>(ty) * static_cast<std::size_t>(cols_)];
  std::uint32_t lead = 0;  // the clear done over the run, if any (kClearBit set)
  if (!bins[tx0].empty() && (bins[tx0][0] & kClearBit)) {
    lead = bins[tx0][0];
    const ClearCommand& clear = c.clears[lead & ~kClearBit];
    for (int tx = tx0 + 1; tx < tx1 && lead; ++tx)
      if (!empty(intersect(clear.rect, tile_rect(tx, ty))) && (bins[tx].empty() || bins[tx][0] != lead)) lead = 0;
    if (lead) {
      const raster::Rect run{tx0 * kTileSize, ty * kTileSize, std::min(tx1 * kTileSize, width_),
                             std::min((ty + 1) * kTileSize, height_)};
      const raster::Rect r = intersect(clear.rect, run);
      if (!empty(r)) clear_rect(fb_, clear, r);
    }
  }
  raster::EdgePrimitive scratch;
  for (int tx = tx0; tx < tx1; ++tx) {
    std::vector<std::uint32_t>& bin = bins[tx];
    // Tiles the clear does not reach do not start with it: their first command runs.
    const std::size_t first = lead && !bin.empty() && bin[0] == lead ? 1 : 0;
    if (bin.size() > first) {
      const raster::Rect t = tile_rect(tx, ty);
      for (std::size_t i = first; i < bin.size(); ++i) run_command(c, bin[i], t, scratch);
    }
    bin.clear();
  }
}

void TileBins::reset(Commands& c) {
  c.used = 0;
  c.clears.clear();
  c.states.clear();
  c.entries = 0;
}

void TileBins::land() {
  if (!in_flight_) return;
  wait_parallel(in_flight_);
  in_flight_ = 0;
  reset(commands_[1 - filling_]);
}

void TileBins::submit() {
  land();
  Commands& c = commands_[filling_];
  in_flight_ = start_parallel(threads_, plan_jobs(c), [](void* d, int job) {
    Commands& cmds = *static_cast<Commands*>(d);
    cmds.owner->run_tiles(cmds, job);
  }, &c);
  if (!in_flight_) reset(c);  // one thread: already done
  filling_ = 1 - filling_;
  ++epoch_;
}

void TileBins::flush() {
  land();
  Commands& c = commands_[filling_];
  if (!c.empty()) {
    run_parallel(threads_, plan_jobs(c), [](void* d, int job) {
      Commands& cmds = *static_cast<Commands*>(d);
      cmds.owner->run_tiles(cmds, job);
    }, &c);
  }
  reset(c);
  ++epoch_;
}

}  // namespace mgl::backend
