#include "backend/tiles.hpp"

#include "backend/workers.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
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

}  // namespace

void run_clear(const void* body, Framebuffer& fb, const raster::Rect& r) {
  const ClearCommand& c = *static_cast<const ClearCommand*>(body);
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

TileBins::TileBins(Framebuffer& fb) : fb_(fb), threads_(default_thread_count()) {
  for (Commands& c : commands_) c.owner = this;
}

TileBins::~TileBins() {
  land();
  for (Commands& c : commands_) reset(c);  // what was never flushed still owns its bodies' state
}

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

namespace {

// A hash of what usually tells snapshots apart (equality still compares all of them).
std::uint64_t state_hash(const fragment::RasterState& s, const raster::Rect& clip) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 0x100000001b3ull; };
  mix(static_cast<std::uint64_t>(s.depth_test) | static_cast<std::uint64_t>(s.depth_write) << 1 |
      static_cast<std::uint64_t>(s.flat_shading) << 2 | static_cast<std::uint64_t>(s.color_sum) << 3 |
      static_cast<std::uint64_t>(s.blend.enabled) << 5 |
      static_cast<std::uint64_t>(s.depth_func) << 8 | static_cast<std::uint64_t>(s.color_write_mask) << 32);
  mix(static_cast<std::uint64_t>(s.blend.src_rgb) | static_cast<std::uint64_t>(s.blend.dst_rgb) << 16 |
      static_cast<std::uint64_t>(s.blend.src_alpha) << 32 | static_cast<std::uint64_t>(s.blend.dst_alpha) << 48);
  mix(static_cast<std::uint64_t>(s.blend.equation_rgb) | static_cast<std::uint64_t>(s.blend.equation_alpha) << 16 |
      static_cast<std::uint64_t>(s.blend.color) << 32);
  // Draws that change only the alpha test, the stencil test or the logic op (80 alpha
  // functions in one frame of alpha_test_functions) must not all probe one chain.
  mix(static_cast<std::uint64_t>(s.alpha.enabled) | static_cast<std::uint64_t>(s.stencil.enabled) << 1 |
      static_cast<std::uint64_t>(s.logic_op) << 2 | static_cast<std::uint64_t>(static_cast<bool>(s.shade)) << 3 |
      static_cast<std::uint64_t>(s.alpha.func) << 8 | static_cast<std::uint64_t>(s.alpha.ref) << 24 |
      static_cast<std::uint64_t>(s.logic_op_mode) << 40);
  mix(static_cast<std::uint64_t>(s.stencil.func) | static_cast<std::uint64_t>(s.stencil.ref) << 16 |
      static_cast<std::uint64_t>(s.stencil.value_mask) << 32 | static_cast<std::uint64_t>(s.stencil.write_mask) << 48);
  mix(static_cast<std::uint64_t>(s.stencil.fail) | static_cast<std::uint64_t>(s.stencil.zfail) << 16 |
      static_cast<std::uint64_t>(s.stencil.zpass) << 32);
  for (std::size_t i = 0; i < s.polygon_stipple.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, s.polygon_stipple.data() + i, 8);
    mix(w);
  }
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(clip.x0)) | static_cast<std::uint64_t>(static_cast<std::uint32_t>(clip.y0)) << 32);
  mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(clip.x1)) | static_cast<std::uint64_t>(static_cast<std::uint32_t>(clip.y1)) << 32);
  return h ^ (h >> 29);
}

bool same(const raster::Rect& a, const raster::Rect& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

}  // namespace

// Each Setup (a piece of up to 1,020 vertices) adds its snapshot; pieces of one draw,
// and draws of one state, find the slot already there.
std::uint32_t TileBins::add_state(const fragment::RasterState& state, const raster::Rect& clip) {
  fit_grid();
  Commands& c = commands_[filling_];
  std::vector<StateSlot>& states = c.states;
  std::vector<std::uint32_t>& table = c.state_table;
  if (2 * (states.size() + 1) > table.size()) [[unlikely]] {
    // Rehash into twice the room (kept for later submissions).
    std::vector<std::uint32_t> grown(2 * table.size(), 0);
    for (std::uint32_t slot = 0; slot < states.size(); ++slot) {
      std::size_t at = state_hash(states[slot].state, states[slot].clip) & (grown.size() - 1);
      while (grown[at]) at = (at + 1) & (grown.size() - 1);
      grown[at] = slot + 1;
    }
    table.swap(grown);
  }
  const std::size_t mask = table.size() - 1;
  for (std::size_t at = state_hash(state, clip) & mask;; at = (at + 1) & mask) {
    const std::uint32_t entry = table[at];
    if (entry == 0) {
      states.push_back(StateSlot{state, clip});
      table[at] = static_cast<std::uint32_t>(states.size());
      return static_cast<std::uint32_t>(states.size() - 1);
    }
    const StateSlot& s = states[entry - 1];
    if (s.state == state && same(s.clip, clip)) return entry - 1;
  }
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

void TileBins::add_clear(const ClearCommand& clear) {
  // A clear of every byte of every buffer the drawable has makes what the tiles it
  // covers whole held so far invisible.
  const bool overwrites = clear.color && clear.unmasked() && (clear.depth || !fb_.has_depth()) &&
                          (clear.stencil || !fb_.has_stencil());
  add_command(clear.rect, sizeof(ClearCommand), run_clear, overwrites,
              [&](void* body) { new (body) ClearCommand(clear); });
}

void* TileBins::bin_command(const raster::Rect& rect, std::size_t bytes, RunCommand run, bool overwrites) {
  fit_grid();
  const raster::Rect r = intersect(rect, raster::Rect{0, 0, width_, height_});
  if (empty(r) || bytes > kMaxCommandBytes) return nullptr;
  Commands& c = commands_[filling_];
  if (!c.arena) [[unlikely]]
    allocate_arena(c);
  const auto index = static_cast<std::uint32_t>(c.used) | kCommandBit;
  for (int ty = r.y0 >> kTileShift; ty <= (r.y1 - 1) >> kTileShift; ++ty) {
    for (int tx = r.x0 >> kTileShift; tx <= (r.x1 - 1) >> kTileShift; ++tx) {
      const raster::Rect t = tile_rect(tx, ty);
      std::vector<std::uint32_t>& bin = c.bins[static_cast<std::size_t>(ty) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(tx)];
      if (overwrites && r.x0 <= t.x0 && r.y0 <= t.y0 && r.x1 >= t.x1 && r.y1 >= t.y1) bin.clear();
      bin.push_back(index);
      ++c.entries;
    }
  }
  const std::size_t words = kCommandHeaderWords + (bytes + 7) / 8;
  std::uint64_t* at = c.arena.get() + c.used;
  new (at) CommandHeader{run, static_cast<std::uint32_t>(words), 0, r};
  c.used += words;
  c.has_commands = true;
  return at + kCommandHeaderWords;
}

void* TileBins::add_payload(std::size_t bytes) {
  Commands& c = commands_[filling_];
  if (c.payloads_used == c.payloads.size()) c.payloads.emplace_back();
  std::vector<std::byte>& p = c.payloads[c.payloads_used++];
  p.resize(bytes + 16);
  c.payload_bytes += bytes;
  // vector<byte>'s storage is aligned for new; align the start to 16 for SIMD readers.
  void* start = p.data();
  std::size_t space = p.size();
  return std::align(16, bytes, start, space);
}

void TileBins::run_command(const Commands& c, std::uint32_t entry, const raster::Rect& t,
                           raster::EdgePrimitive& scratch) {
  if (entry & kCommandBit) {
    const CommandHeader& h = command_at(c, entry);
    const raster::Rect r = intersect(h.rect, t);
    if (!empty(r)) h.run(&h + 1, fb_, r);
    return;
  }
  const std::uint64_t* at = c.arena.get() + entry;
  const RecordHeader& h = *std::launder(reinterpret_cast<const RecordHeader*>(at));
  const StateSlot& s = c.states[h.slot];
  const void* payload = at + kHeaderWords;
  const raster::EdgePrimitive& prim = h.expand(payload, s.state, fb_.height(), scratch);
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
  c.job_tiles = c.has_commands ? cols_ : std::min(kRunTiles, cols_);
  return rows_ * ((cols_ + c.job_tiles - 1) / c.job_tiles);
}

void TileBins::run_tiles(Commands& c, int job) {
  // A repeat for another colour buffer: its fragments were counted by the first run.
  const bool repeat = c.pass > 0, last = c.pass + 1 == c.passes;
  if (repeat) fragment::count_samples = false;
  const int runs = (cols_ + c.job_tiles - 1) / c.job_tiles;
  const int ty = job / runs, tx0 = job % runs * c.job_tiles, tx1 = std::min(cols_, tx0 + c.job_tiles);
  std::vector<std::uint32_t>* bins = &c.bins[static_cast<std::size_t>(ty) * static_cast<std::size_t>(cols_)];
  std::uint32_t lead = 0;  // the clear done over the run, if any (kCommandBit set)
  if (!bins[tx0].empty() && (bins[tx0][0] & kCommandBit) && command_at(c, bins[tx0][0]).run == run_clear) {
    lead = bins[tx0][0];
    const CommandHeader& clear = command_at(c, lead);
    for (int tx = tx0 + 1; tx < tx1 && lead; ++tx)
      if (!empty(intersect(clear.rect, tile_rect(tx, ty))) && (bins[tx].empty() || bins[tx][0] != lead)) lead = 0;
    if (lead) {
      const raster::Rect run{tx0 * kTileSize, ty * kTileSize, std::min(tx1 * kTileSize, width_),
                             std::min((ty + 1) * kTileSize, height_)};
      const raster::Rect r = intersect(clear.rect, run);
      if (!empty(r)) run_clear(&clear + 1, fb_, r);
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
    if (last) bin.clear();
  }
  if (repeat) fragment::count_samples = true;
}

void TileBins::run_all(Commands& c) {
  const auto job = [](void* d, int index) {
    Commands& cmds = *static_cast<Commands*>(d);
    cmds.owner->run_tiles(cmds, index);
  };
  c.passes = fb_.draw_color_count();
  if (c.passes == 1) {
    run_parallel(threads_, plan_jobs(c), job, &c);
    return;
  }
  fb_.save_depth_stencil();
  for (c.pass = 0; c.pass < c.passes; ++c.pass) {
    if (c.pass > 0) fb_.restore_depth_stencil();
    fb_.draw_color(c.pass);
    run_parallel(threads_, plan_jobs(c), job, &c);
  }
  fb_.draw_color(0);
}

void TileBins::reset(Commands& c) {
  for (const auto& [body, destroy] : c.destroy) destroy(body);
  c.destroy.clear();
  c.used = 0;
  c.has_commands = false;
  if (!c.states.empty()) std::fill(c.state_table.begin(), c.state_table.end(), 0u);
  c.states.clear();
  c.payloads_used = 0;
  c.payload_bytes = 0;
  c.entries = 0;
  c.pass = 0;
  c.passes = 1;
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
  if (fb_.draw_color_count() > 1) {
    // The runs for each colour buffer are not overlapped with binning (see above).
    run_all(c);
    reset(c);
    ++epoch_;
    return;
  }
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
  if (!c.empty()) run_all(c);
  reset(c);
  ++epoch_;
}

}  // namespace mgl::backend
