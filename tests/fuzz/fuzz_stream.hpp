// The fuzzers' decoder: a byte string becomes a stream of GL calls. Input reads the
// bytes (side-independent); the stream (fuzz_stream.cpp and the generated command table,
// compiled twice, against miniGL's and Mesa's headers) turns them into calls on several
// contexts. Both compilations decode the same bytes into the same calls: no decision
// depends on what the GL answers.
//
// Client memory is one heap block (scratch): AddressSanitizer's red zones around it
// catch any read or write past its ends. Each size argument is bounded by the class of
// its command so that what the GL may legitimately touch stays inside the block:
//   kFixed  pointers of fixed-size arguments (a vector, a matrix, a stipple, a glGet):
//           the block's last 256 bytes;
//   kSized  commands that read or write as much as a size argument says (pixels,
//           arrays, names): pointers at the block's start, sizes 0..16 or negative;
//   kAny    sizes that only describe state (viewport, scissor): anything, huge included.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace mgl::fuzz {

enum SizeClass { kAny, kFixed, kSized };

// The most a pixel command may read or write under the pixel-store modes kPixelStore and
// kPixelStoreImages set (values up to 16, sizes up to 16, 16 bytes a pixel): a 3D image
// of 16 x 16 x 16 past 16 skipped images of 16 rows of 16 + 16 pixels, about 135 KB.
inline constexpr std::size_t kScratchBytes = 256 * 1024;
inline constexpr std::size_t kFixedRegion = 256;

// The block, allocated once per process; reset() refills it between runs so that both
// sides of the differential fuzzer start from the same client memory.
inline unsigned char* scratch_block() {
  static unsigned char* const block = new unsigned char[kScratchBytes];
  return block;
}
// Where the GL's answers go (glGet*, glReadPixels): as large, and apart, so that what one
// side writes never changes what the next call reads.
inline unsigned char* output_block() {
  static unsigned char* const block = new unsigned char[kScratchBytes];
  return block;
}

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size, bool differential)
      : differential(differential), p_(data), end_(data + size) {}
  // The stream keeps to calls Mesa survives (the differential fuzzer).
  const bool differential;
  // Whether the current context may be compiling a display list, as the stream's own
  // glNewList and glEndList say (never the GL's answer, which may differ between the
  // sides): true from a glNewList until a glEndList on the same context.
  bool maybe_compiling = false;
  bool done() const { return p_ >= end_; }
  std::uint8_t u8() { return p_ < end_ ? *p_++ : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint32_t u32() { return u16() | (static_cast<std::uint32_t>(u16()) << 16); }

  // Mostly a member of the parameter's registry group; sometimes any value.
  unsigned enumerant(const unsigned* group, std::size_t n) {
    const std::uint8_t b = u8();
    if (group && n && (b & 7) != 0) return group[u8() % n];
    switch (b >> 3 & 3) {
      case 0: return 0;
      case 1: return 0xFFFFFFFFu;
      case 2: return u16();
      default: return 0x1D00 + (u8() & 0x3F);  // near real enums
    }
  }
  unsigned bits() {
    switch (u8() & 3) {
      case 0: return 0x00004100u;  // colour and depth
      case 1: return 1u << (u8() & 31);
      case 2: return 0xFFFFFFFFu;
      default: return u32();
    }
  }
  unsigned char boolean() { return (u8() & 1) ? u8() : 0; }
  double real() {
    static const double pool[] = {0.0,
                                  -0.0,
                                  1.0,
                                  -1.0,
                                  0.5,
                                  2.0,
                                  3.0,
                                  10.0,
                                  100.0,
                                  -100.0,
                                  1e30,
                                  -1e30,
                                  1e-30,
                                  1e300,
                                  std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<float>::max(),
                                  std::numeric_limits<float>::denorm_min(),
                                  0.25,
                                  -0.5,
                                  64.0,
                                  16384.0,
                                  1e10};
    const std::uint8_t b = u8();
    if (b < 200) return pool[b % (sizeof pool / sizeof pool[0])];
    std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  long long integer() {
    static const long long pool[] = {0, 1, -1, 2, 3, 4, 7, 8, 16, 64, 255, 256, 1000, 65535, 16384, 16385,
                                     std::numeric_limits<int>::max(), std::numeric_limits<int>::min(), -2};
    const std::uint8_t b = u8();
    if (b < 220) return pool[b % (sizeof pool / sizeof pool[0])];
    return static_cast<std::int32_t>(u32());
  }
  long long size(SizeClass c) {
    if (c != kSized) return integer();
    const std::uint8_t b = u8();
    return b < 248 ? b % 17 : -1 - (b & 1);
  }
  unsigned object_name() { return u8() % 9; }
  void* pointer(SizeClass c) {
    unsigned char* s = scratch_block();
    return c == kSized ? s : s + kScratchBytes - kFixedRegion;
  }
  void* out_pointer(SizeClass c) {
    unsigned char* s = output_block();
    return c == kSized ? s : s + kScratchBytes - kFixedRegion;
  }
  void* pointer_array() {
    for (void*& p : pointers_) p = scratch_block();
    return pointers_;
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  void* pointers_[4] = {};
};

// MGL_FUZZ_TRACE=1 in the environment prints every decoded call (fuzz_replay FILE).
inline const bool g_trace = std::getenv("MGL_FUZZ_TRACE") != nullptr;
// While set, each generated call's text goes into g_last_call (the differential check
// judges some calls by their arguments).
inline bool g_record = false;
inline std::string g_last_call;

template <typename... A>
void trace_call(const char* name, const A&... args) {
  if (!g_trace && !g_record) return;
  std::string& out = g_last_call;
  out = name;
  out += '(';
  const char* sep = "";
  char buf[48];
  [[maybe_unused]] auto one = [&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_pointer_v<T>) {
      // Which block and where; for input, the first value read there as a float.
      const unsigned char* q = reinterpret_cast<const unsigned char*>(v);
      const bool output = q >= output_block() && q < output_block() + kScratchBytes;
      std::snprintf(buf, sizeof buf, "%s%s+%td", sep, output ? "out" : "in", q - (output ? output_block() : scratch_block()));
      out += buf;
      if (!output && q >= scratch_block() && q + 4 <= scratch_block() + kScratchBytes) {
        float f;
        std::memcpy(&f, q, 4);
        std::snprintf(buf, sizeof buf, "[%g]", static_cast<double>(f));
        out += buf;
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      std::snprintf(buf, sizeof buf, "%s%g", sep, static_cast<double>(v));
      out += buf;
    } else {
      std::snprintf(buf, sizeof buf, "%s0x%llX", sep, static_cast<unsigned long long>(v));
      out += buf;
    }
    sep = ", ";
  };
  (one(args), ...);
  out += ')';
  if (g_trace) std::fprintf(stderr, "%s\n", out.c_str());
}

// What a run observed, per side: the error after each decoded operation, and on
// miniGL's side whether it reached a feature not implemented yet.
struct Trace {
  std::vector<std::uint32_t> errors;
  std::vector<std::uint8_t> gap;
  std::vector<std::uint16_t> ops;  // the operation each error belongs to (command index)
  std::vector<std::string> calls;  // generated commands: the call with its arguments
};

int minigl_unimplemented_calls();  // fuzz_gaps.cpp
// miniGL's GLUT, headless (fuzz_glut.cpp): one decoded GLUT operation, and the end of a
// run that used any (glutExit: every window and menu destroyed).
void glut_operation(Input& in);
void glut_end();

// The command table's entries (generated).
struct Command {
  const char* name;
  void (*invoke)(Input&);
};

}  // namespace mgl::fuzz

#define MGL_FUZZ_DECLARE_SIDE(side)                                                        \
  namespace mgl::fuzz::side {                                                              \
  /* Decodes and runs `data` on fresh contexts of this side; every context is destroyed  \
     before it returns. `differential` keeps to what Mesa survives. */                     \
  void run(const std::uint8_t* data, std::size_t size, bool differential, Trace* trace); \
  const char* op_name(std::uint16_t op);                                                   \
  }
MGL_FUZZ_DECLARE_SIDE(minigl)
MGL_FUZZ_DECLARE_SIDE(mesa)
