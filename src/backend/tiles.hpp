// The binned, deferred back end (issue #4). Setup appends each EdgePrimitive to the
// bins of the screen tiles it touches, glClear appends a clear command to the bins it
// covers, and nothing is drawn until a flush point (glFinish, glFlush, glReadPixels, any
// read or rebinding of the framebuffer, context destruction, or the bins' memory limit).
// A flush rasterizes rows of tiles on the worker pool: a tile's commands run in
// submission order on one thread and tiles share no pixel, so the bytes written do not depend on
// the thread count or on which thread takes which tile. When the bins fill up before a
// flush point, their commands go to the worker threads and binning goes on into a
// second set of bins meanwhile, so the application's thread (transform, setup,
// binning) and the workers (rasterization) overlap; the next submission or flush waits
// for them first, so tiles still see their commands in order.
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
  ~TileBins();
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
  bool pending() const { return in_flight_ != 0 || !commands_[filling_].empty(); }
  // Changes with every flush, so holders of a slot know when to add their state again.
  std::uint64_t epoch() const { return epoch_; }

  // threads <= 0: the process default.
  void set_threads(int threads);
  int threads() const { return threads_; }

 private:
  struct StateSlot {
    raster::RasterState state;
    raster::Rect clip;
  };
  struct BinnedPrimitive {
    raster::EdgePrimitive prim;
    std::uint32_t slot;
  };
  // A bin entry is an index into prims, or into clears with kClearBit set.
  static constexpr std::uint32_t kClearBit = 0x80000000u;

  // Commands binned since the last submission, with the storage they reference.
  struct Commands {
    TileBins* owner = nullptr;
    std::vector<StateSlot> states;
    std::vector<BinnedPrimitive> prims;
    std::vector<ClearCommand> clears;
    std::vector<std::vector<std::uint32_t>> bins;  // per tile, row-major
    std::size_t entries = 0;                       // bin entries
    bool empty() const { return prims.empty() && clears.empty(); }
  };

  void fit_grid();
  // Hands the filling commands to the workers and fills the other set meanwhile.
  void submit();
  // Waits for the commands in flight, if any, and makes their set reusable.
  void land();
  static void reset(Commands& c);
  void run_band(Commands& c, int ty);  // one row of tiles: a job of the worker pool
  void run_command(const Commands& c, std::uint32_t entry, const raster::Rect& tile);
  raster::Rect tile_rect(int tx, int ty) const;

  Framebuffer& fb_;
  int threads_ = 1;
  std::uint64_t epoch_ = 1;
  int width_ = 0, height_ = 0, cols_ = 0, rows_ = 0;
  Commands commands_[2];
  int filling_ = 0;              // the set being filled; the other may be in flight
  std::uint64_t in_flight_ = 0;  // the worker pool's ticket for the other set, or 0
};

}  // namespace mgl::backend
