// The binned, deferred back end (issue #4). Setup appends each EdgePrimitive to the
// bins of the screen tiles it touches, glClear appends a clear command to the bins it
// covers, and nothing is drawn until a flush point (glFinish, glFlush, glReadPixels, any
// read or rebinding of the framebuffer, context destruction, or the bins' memory limit).
// A flush rasterizes rows of tiles on the worker pool: a tile's commands run in
// submission order on one thread and tiles share no pixel, so the bytes written do not depend on
// the thread count or on which thread takes which tile.
//
// All storage (primitives, state snapshots, bins) is reused from flush to flush and
// never shrinks, so a steady frame allocates nothing and touches no fresh memory.
#pragma once

#include "raster/primitives.hpp"
#include "raster/raster_state.hpp"
#include "surface/framebuffer.hpp"

#include <cstdint>
#include <vector>

namespace mgl::backend {

// glClear of one rectangle (GL 1.5 § 4.2.3), values already in the buffers' formats.
struct ClearCommand {
  raster::Rect rect;
  bool color = false, depth = false, stencil = false;
  std::uint32_t color_value = 0, depth_value = 0;
  std::uint8_t stencil_value = 0;
};

class TileBins {
 public:
  // Tiles are kTileSize x kTileSize pixels (docs/performance.md has the measurements).
  static constexpr int kTileSize = 64;

  // Starts with the process's default thread count (backend/workers.hpp).
  explicit TileBins(Framebuffer& fb);
  ~TileBins() = default;
  TileBins(const TileBins&) = delete;
  TileBins& operator=(const TileBins&) = delete;

  // A state snapshot and the clip rectangle of the primitives that will reference it;
  // returns its slot. Slots stay valid until the next flush (see epoch()).
  std::uint32_t add_state(const raster::RasterState& state, const raster::Rect& clip);
  // Bins a primitive drawn with the snapshot in `slot`. May flush when the bins are full.
  void add_primitive(std::uint32_t slot, const raster::EdgePrimitive& prim);
  void add_clear(const ClearCommand& clear);

  // Runs every pending command; afterwards the framebuffer holds the result.
  void flush();
  bool pending() const { return !prims_.empty() || !clears_.empty(); }
  // Changes with every flush, so holders of a slot know when to add their state again.
  std::uint64_t epoch() const { return epoch_; }

  // threads <= 0: the process default.
  void set_threads(int threads);
  int threads() const { return threads_; }

  // One row of tiles: a job of the worker pool (public for its trampoline).
  void run_band(int ty);

 private:
  struct StateSlot {
    raster::RasterState state;
    raster::Rect clip;
  };
  struct BinnedPrimitive {
    raster::EdgePrimitive prim;
    std::uint32_t slot;
  };
  // A bin entry is an index into prims_, or into clears_ with kClearBit set.
  static constexpr std::uint32_t kClearBit = 0x80000000u;

  void fit_grid();
  void run_command(std::uint32_t entry, const raster::Rect& tile);
  raster::Rect tile_rect(int tx, int ty) const;

  Framebuffer& fb_;
  int threads_ = 1;
  std::uint64_t epoch_ = 1;
  int width_ = 0, height_ = 0, cols_ = 0, rows_ = 0;
  std::vector<StateSlot> states_;
  std::vector<BinnedPrimitive> prims_;
  std::vector<ClearCommand> clears_;
  std::vector<std::vector<std::uint32_t>> bins_;
  std::size_t entries_ = 0;  // bin entries since the last flush
};

}  // namespace mgl::backend
