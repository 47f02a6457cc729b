// The binned, deferred back end. Setup appends each primitive, as a record the workers
// expand into an EdgePrimitive, to the bins of the
// screen tiles it touches; the other tile commands (a clear, and the pixel images,
// copies and accumulation operations of the pixel-rectangle work) go to the bins of
// the tiles their rectangle covers. Nothing is drawn until a flush point (glFinish,
// glFlush, glReadPixels, any read or rebinding of the framebuffer, context destruction,
// or the bins' memory limit). A flush rasterizes rows of tiles on the worker pool: a
// tile's commands run in submission order on one thread and tiles share no pixel, so
// the bytes written do not depend on the thread count or on which thread takes which
// tile. When the bins fill up before a flush point, their commands go to the worker
// threads and binning goes on into a second set of bins meanwhile, so the application's
// thread (transform, setup, binning) and the workers (rasterization) overlap; the next
// submission or flush waits for them first, so tiles still see their commands in order.
//
// With two colour buffers selected (glDrawBuffer(GL_FRONT_AND_BACK) or GL_LEFT of a
// double-buffered drawable, § 4.2.1) a submission runs twice, once per buffer, each run
// starting from the depth and stencil buffers as they were (Framebuffer::save_depth_stencil)
// and only the first counting for occlusion queries: what llvmpipe's fragment shader
// does in one run, testing and updating depth and stencil once and blending its colour
// into each buffer with that buffer's pixels. Such submissions run at once, not
// overlapped with binning.
//
// A bin entry is a tagged offset into its submission's arena: a primitive record, or a
// tile command (a function run over the part of its rectangle in one tile, with its
// body after the header). Payloads too large for the arena (a pixel image) live in the
// submission's payload storage until its commands have run. Equal state snapshots of
// one submission share one slot.
//
// All storage (primitives, commands, state snapshots, payloads, bins) is reused from
// flush to flush and never shrinks, so a steady frame allocates nothing and touches no
// fresh memory.
#pragma once

#include "raster/primitives.hpp"
#include "fragment/raster_state.hpp"
#include "surface/framebuffer.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace mgl::backend {

// glClear of one rectangle, the scissor box (GL 1.5 § 4.2.3), values already in the
// buffers' formats. The write masks of § 4.2.2 apply: a buffer is cleared where its mask
// has ones (colour per byte of the RGBA8 pixel, stencil per bit); a buffer whose mask is
// all zeros is not cleared at all (its flag is false), and the depth mask is all or
// nothing.
struct ClearCommand {
  raster::Rect rect;
  bool color = false, depth = false, stencil = false;
  std::uint32_t color_value = 0, depth_value = 0;
  std::uint32_t color_mask = 0xFFFFFFFFu;
  std::uint8_t stencil_value = 0, stencil_mask = 0xFF;
  // Whether it overwrites every byte of the buffers it clears (the memset path).
  bool unmasked() const { return (!color || color_mask == 0xFFFFFFFFu) && (!stencil || stencil_mask == 0xFF); }
};

// How a worker turns a binned record into the primitive the walks read: expanded into
// `scratch` (records are smaller than EdgePrimitives; setup may be deferred to the
// workers) and the result returned. It must be a pure function of the
// record, the state and the drawable's height, so the bytes drawn do not depend on
// which thread expands it or how often (once per tile the record is binned in).
using ExpandRecord = const raster::EdgePrimitive& (*)(const void* record, const fragment::RasterState& state,
                                                     int height, raster::EdgePrimitive& scratch);

// A tile command other than a primitive: runs `body` over `r`, the part of the command's
// rectangle within one tile (never empty). Like ExpandRecord it must depend only on its
// body, the payloads the body references and the pixels of `r`, so that tiles may run it
// in any order on any thread.
using RunCommand = void (*)(const void* body, Framebuffer& fb, const raster::Rect& r);

// glClear's command (its body is a ClearCommand).
void run_clear(const void* body, Framebuffer& fb, const raster::Rect& r);

class TileBins {
 public:
  // Tiles are kTileSize x kTileSize pixels (docs/performance.md has the measurements).
  static constexpr int kTileShift = 6;
  static constexpr int kTileSize = 1 << kTileShift;

  // Starts with the process's default thread count (backend/workers.hpp).
  explicit TileBins(Framebuffer& fb);
  ~TileBins();
  TileBins(const TileBins&) = delete;
  TileBins& operator=(const TileBins&) = delete;

  // A state snapshot and the clip rectangle of the primitives that will reference it;
  // returns its slot. Slots stay valid until the next flush (see epoch()).
  std::uint32_t add_state(const fragment::RasterState& state, const raster::Rect& clip);
  // Bins a record of `bytes` bytes (at most kMaxRecordBytes, 8-byte aligned) that
  // `expand` turns into a primitive with these bounds and edges (the edges only decide
  // which tiles it may cover); write(void*) fills it in. May flush when the bins are full.
  template <class Write>
  void add_record(std::uint32_t slot, const raster::Rect& bounds, const raster::EdgeFunction* edges, int edge_count,
                  std::size_t bytes, ExpandRecord expand, Write&& write) {
    Commands& c = commands_[filling_];
    if (void* record = bin_record(c, slot, bounds, edges, edge_count, bytes, expand)) {
      write(record);
      end_record(c);
    }
  }
  static constexpr std::size_t kMaxRecordBytes = 1024;
  // Whether bounds lie within one tile, where add_record does not read the edges.
  static bool within_one_tile(const raster::Rect& b) {
    return (b.x0 >> kTileShift) == ((b.x1 - 1) >> kTileShift) && (b.y0 >> kTileShift) == ((b.y1 - 1) >> kTileShift);
  }
  void add_clear(const ClearCommand& clear);
  // Bins a tile command over `rect` (clipped to the drawable) whose body of `bytes`
  // bytes (at most kMaxCommandBytes) write(void*) fills in. `overwrites` says that it
  // sets every byte of every buffer the drawable has over its rectangle, so that a
  // tile it covers whole can forget its earlier commands. May submit when the bins are full.
  template <class Write>
  void add_command(const raster::Rect& rect, std::size_t bytes, RunCommand run, bool overwrites, Write&& write) {
    if (void* body = bin_command(rect, bytes, run, overwrites)) {
      write(body);
      end_record(commands_[filling_]);
    }
  }
  static constexpr std::size_t kMaxCommandBytes = kMaxRecordBytes - 16;
  // add_command with a body that is a copy of `body`. Its destructor runs when the set
  // of commands it is in has run (a body may own what it references: a RasterState's
  // ShadeState; the arena itself is never destroyed object by object).
  template <class T>
  void add_command_object(const raster::Rect& rect, RunCommand run, bool overwrites, const T& body) {
    static_assert(sizeof(T) <= kMaxCommandBytes, "a command body fits a record");
    add_command(rect, sizeof(T), run, overwrites, [&](void* at) {
      new (at) T(body);
      if constexpr (!std::is_trivially_destructible_v<T>)
        commands_[filling_].destroy.push_back({at, [](void* p) { std::destroy_at(static_cast<T*>(p)); }});
    });
  }
  // Storage of `bytes` bytes (16-byte aligned) for a payload of the commands binned
  // next, valid until they have run; the bins are submitted once payloads pass a limit.
  // Call it right before add_command, which may submit.
  void* add_payload(std::size_t bytes);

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
    fragment::RasterState state;
    raster::Rect clip;
  };
  // Every binned primitive is a record in its set's arena: this header, then what
  // `expand` reads.
  struct RecordHeader {
    ExpandRecord expand;
    std::uint32_t slot;
    std::uint32_t words;  // of the whole record, header included
  };
  static constexpr std::size_t kHeaderWords = sizeof(RecordHeader) / 8;
  // Every other command: this header, then the body `run` reads.
  struct CommandHeader {
    RunCommand run;
    std::uint32_t words;  // of the whole command, header included
    std::uint32_t unused = 0;
    raster::Rect rect;  // within the drawable
  };
  static constexpr std::size_t kCommandHeaderWords = sizeof(CommandHeader) / 8;
  static_assert(sizeof(CommandHeader) + kMaxCommandBytes <= sizeof(RecordHeader) + kMaxRecordBytes,
                "the arena's room past its limit holds the longest command");
  // A bin entry is an offset in the arena (in 8-byte words), of a command with
  // kCommandBit set, of a primitive record without it.
  static constexpr std::uint32_t kCommandBit = 0x80000000u;

  // Commands binned since the last submission, with the storage they reference.
  struct Commands {
    TileBins* owner = nullptr;
    std::vector<StateSlot> states;
    util::ZeroedArray<std::uint64_t> arena;  // records, allocated on first use, never touched ahead
    std::size_t used = 0;                    // words of arena
    bool has_commands = false;                     // other than primitives (see plan_jobs)
    std::vector<std::vector<std::byte>> payloads;  // add_payload's storage; payloads_used of them hold this set's
    std::size_t payloads_used = 0, payload_bytes = 0;
    // The command bodies to destroy when the set is reset (add_command_object).
    std::vector<std::pair<void*, void (*)(void*)>> destroy;
    // states' slots by hash, open addressing: slot + 1, 0 where empty; at most half full.
    std::vector<std::uint32_t> state_table = std::vector<std::uint32_t>(64, 0);
    std::vector<std::vector<std::uint32_t>> bins;  // per tile, row-major
    std::size_t entries = 0;                       // bin entries
    int job_tiles = 0;                             // tiles of a row per job (see run_tiles)
    int pass = 0, passes = 1;                      // the run of the commands, of how many (one per colour buffer)
    bool empty() const { return used == 0; }
  };

  static raster::Rect intersect(const raster::Rect& a, const raster::Rect& b) {
    return raster::Rect{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  }
  static bool empty(const raster::Rect& r) { return r.x0 >= r.x1 || r.y0 >= r.y1; }

  // Bin memory limits: past either, the bins are submitted and binning goes on in the
  // other set. They bound the memory held for deferred work and keep it small enough to
  // stay in the cache between binning and rasterization. Records are of their own size
  // (about 150 bytes for a smooth triangle whose setup the workers do, 300 for a full
  // EdgePrimitive).
  static constexpr std::size_t kMaxPrimitiveBytes = std::size_t{512} << 10;
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 17;
  static constexpr std::size_t kMaxPayloadBytes = std::size_t{64} << 20;

  // The tiles' bins get the record's offset; returns where to write it, or null when
  // it reaches no tile. `c` is the filling set. Inline, as end_record(): setup bins
  // every triangle, most of them within one tile, and the call cost as much as that.
  void* bin_record(Commands& c, std::uint32_t slot, const raster::Rect& bounds, const raster::EdgeFunction* edges,
                   int edge_count, std::size_t bytes, ExpandRecord expand) {
    const raster::Rect r = intersect(bounds, c.states[slot].clip);
    if (empty(r)) return nullptr;
    const auto index = static_cast<std::uint32_t>(c.used);
    const int tx = r.x0 >> kTileShift, ty = r.y0 >> kTileShift;
    if (tx == (r.x1 - 1) >> kTileShift && ty == (r.y1 - 1) >> kTileShift) {
      // Within one tile a primitive always covers something of it (its bounds are tight).
      c.bins[static_cast<std::size_t>(ty) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(tx)].push_back(index);
      ++c.entries;
    } else if (!bin_across(c, r, edges, edge_count, index)) {
      return nullptr;
    }
    // The arena holds the limit and one record more, so a record never moves.
    if (!c.arena) [[unlikely]]
      allocate_arena(c);
    const std::size_t words = kHeaderWords + (bytes + 7) / 8;
    std::uint64_t* at = c.arena.get() + c.used;
    new (at) RecordHeader{expand, slot, static_cast<std::uint32_t>(words)};
    c.used += words;
    return at + kHeaderWords;
  }
  // Submits when a limit is reached.
  void end_record(const Commands& c) {
    // Past the limits, submit; the caller sees the new epoch and adds its state again.
    if (c.used * 8 >= kMaxPrimitiveBytes || c.entries >= kMaxEntries || c.payload_bytes >= kMaxPayloadBytes) [[unlikely]]
      submit();
  }
  void* bin_command(const raster::Rect& rect, std::size_t bytes, RunCommand run, bool overwrites);
  const CommandHeader& command_at(const Commands& c, std::uint32_t entry) const {
    return *std::launder(reinterpret_cast<const CommandHeader*>(c.arena.get() + (entry & ~kCommandBit)));
  }
  // bin_record's bins for a record across tiles `r` reaches: those its edges may cover.
  // Returns whether there was one.
  bool bin_across(Commands& c, const raster::Rect& r, const raster::EdgeFunction* edges, int edge_count,
                  std::uint32_t index);
  static void allocate_arena(Commands& c);

  void fit_grid();
  // Hands the filling commands to the workers and fills the other set meanwhile.
  void submit();
  // Waits for the commands in flight, if any, and makes their set reusable.
  void land();
  static void reset(Commands& c);
  // The worker pool's jobs: runs of c.job_tiles tiles of a row (see run_tiles). Returns
  // how many jobs `c` makes.
  static constexpr int kRunTiles = 4;
  int plan_jobs(Commands& c) const;
  void run_tiles(Commands& c, int job);
  // Runs every command of `c` on the worker pool (once per colour buffer drawn) and
  // returns when they have run.
  void run_all(Commands& c);
  void run_command(const Commands& c, std::uint32_t entry, const raster::Rect& tile, raster::EdgePrimitive& scratch);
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
