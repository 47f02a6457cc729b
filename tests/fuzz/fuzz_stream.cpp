// The fuzzers' stream of GL calls on one side (compiled twice; see fuzz_stream.hpp).
// An operation is one generated command of gl.xml (fuzz_calls.cpp) or one of the
// hand-written operations below, which bound what the registry cannot: display-list
// recursion, the buffer bindings later pointers depend on, pixel storage, element
// indices, contexts.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include "fuzz_stream.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#define MGL_FUZZ_STR2(x) #x
#define MGL_FUZZ_STR(x) MGL_FUZZ_STR2(x)
#define MGL_FUZZ_SIDE MGL_FUZZ_STR(MGL_SCENE_SIDE)
#include <string_view>

namespace mgl::fuzz::MGL_SCENE_SIDE {

extern const Command kCommands[];
extern const int kCommandCount;

namespace {

constexpr bool kMiniGL = std::string_view(MGL_FUZZ_SIDE) == "minigl";
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
constexpr bool kAddressSanitizer = false;
#endif

struct Slot {
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;
  int width = 0, height = 0;
};

enum HandOp : int {
  kNewList,
  kEndList,
  kCallList,
  kCallLists,
  kBindBuffer,
  kBufferData,
  kBufferSubData,
  kMapBuffer,
  kBufferScene,
  kPixelStore,
  kDrawElements,
  kInterleaved,
  kContext,
  kDeepStack,
  kFillScratch,
  kMultiDrawArrays,
  kReadBack,
  kGlu,
  kGlut,
  kPixelStoreImages,
  kGluMore,
  kTexImageFormats,
  kCompressed,
  kHandOpCount
};
const char* const kHandOpNames[] = {"newlist",    "endlist",      "calllist",   "calllists",  "bindbuffer",
                                    "bufferdata", "buffersubdata", "mapbuffer", "bufferscene", "pixelstore",
                                    "drawelements", "interleaved",  "context",    "deepstack",  "fillscratch",
                                    "multidrawarrays", "readback", "glu", "glut", "pixelstoreimages", "glumore",
                                    "teximageformats", "compressed"};

// An operation's code is a 16-bit hash of its name and a stored input keeps meaning the
// same operations as commands are added (a new one takes over only the codes between its
// hash and the next lower one): the first operation whose hash is >= the code.
std::uint16_t name_hash(const char* s) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 16777619u;
  return static_cast<std::uint16_t>(h ^ (h >> 16));
}

int decode_op(std::uint16_t code) {
  static const std::vector<std::pair<std::uint16_t, int>> table = [] {
    std::vector<std::pair<std::uint16_t, int>> t;
    for (int i = 0; i < kCommandCount; ++i) t.emplace_back(name_hash(kCommands[i].name), i);
    for (int i = 0; i < kHandOpCount; ++i) t.emplace_back(name_hash(kHandOpNames[i]), kCommandCount + i);
    std::sort(t.begin(), t.end());
    return t;
  }();
  auto it = std::lower_bound(table.begin(), table.end(), std::make_pair(code, -1));
  return it == table.end() ? table.front().second : it->second;
}

class Stream {
 public:
  Stream(Input& in, bool differential) : in_(in), differential_(differential) {}
  ~Stream() {
    if constexpr (kMiniGL)
      if (glut_used_) glut_end();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    for (Slot& s : slots_)
      if (s.ctx) OSMesaDestroyContext(s.ctx);
  }

  void run(Trace* trace) {
    open(0, 16, 16, 24, 8);
    int gaps_before = kMiniGL ? minigl_unimplemented_calls() : 0;
    g_record = trace != nullptr;
    for (int ops = 0; !in_.done() && ops < 4096; ++ops) {
      const int op = decode_op(in_.u16());
      g_last_call.clear();
      if (op < kCommandCount)
        kCommands[op].invoke(in_);
      else
        hand(op - kCommandCount);
      if (trace && current_ >= 0) {
        trace->errors.push_back(glGetError());
        trace->ops.push_back(static_cast<std::uint16_t>(op));
        trace->calls.push_back(g_last_call);
        const int gaps = kMiniGL ? minigl_unimplemented_calls() : 0;
        trace->gap.push_back(gaps != gaps_before);
        gaps_before = gaps;
        if (g_trace)
          std::fprintf(stderr, "  [%s] %s -> 0x%X\n", MGL_FUZZ_SIDE,
                       op < kCommandCount ? "" : kHandOpNames[op - kCommandCount], trace->errors.back());
      }
    }
    g_record = false;
  }

 private:
  Input& in_;
  bool differential_;
  Slot slots_[3];
  int current_ = -1;
  // List recursion is bounded without asking the GL whether a list is being compiled
  // (that answer may differ between the sides): every call names a list below the lowest
  // name ever opened, so no list reaches itself, and between two lowerings at most two
  // calls are issued, so a run's lists hold at most 2 x 9 references in all.
  unsigned lowest_opened_ = 9;
  bool compiling_[3] = {};  // Input::maybe_compiling, per context slot
  int calls_in_window_ = 0;
  bool glut_used_ = false;

  void open(int k, int w, int h, int depth, int stencil) {
    Slot& s = slots_[k];
    if (s.ctx) return;
    s.ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, nullptr);
    if (!s.ctx) return;
    s.buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
    s.width = w;
    s.height = h;
    make_current(k);
  }
  void make_current(int k) {
    Slot& s = slots_[k];
    if (!s.ctx) return;
    if (OSMesaMakeCurrent(s.ctx, s.buffer.data(), GL_UNSIGNED_BYTE, s.width, s.height)) current_ = k;
  }
  void close(int k) {
    Slot& s = slots_[k];
    if (!s.ctx) return;
    if (current_ == k) {
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      current_ = -1;
    }
    OSMesaDestroyContext(s.ctx);
    s.ctx = nullptr;
    compiling_[k] = false;
  }

  bool may_call() {
    if (calls_in_window_ >= 2 || lowest_opened_ <= 1) return false;
    ++calls_in_window_;
    return true;
  }
  unsigned callable_name() { return 1 + in_.u8() % (lowest_opened_ - 1); }

  // `count` list names (each relative to the list base 0) in the encoding of `type`.
  static void encode_names(GLenum type, const unsigned* names, int count, unsigned char* out) {
    for (int i = 0; i < count; ++i) {
      const unsigned n = names[i];
      switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE: out[i] = static_cast<unsigned char>(n); break;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT: {
          const std::uint16_t v = static_cast<std::uint16_t>(n);
          std::memcpy(out + 2 * i, &v, 2);
          break;
        }
        case GL_INT:
        case GL_UNSIGNED_INT: std::memcpy(out + 4 * i, &n, 4); break;
        case GL_FLOAT: {
          const float f = static_cast<float>(n);
          std::memcpy(out + 4 * i, &f, 4);
          break;
        }
        case GL_2_BYTES: out[2 * i] = 0, out[2 * i + 1] = static_cast<unsigned char>(n); break;
        case GL_3_BYTES: out[3 * i] = 0, out[3 * i + 1] = 0, out[3 * i + 2] = static_cast<unsigned char>(n); break;
        case GL_4_BYTES: std::memset(out + 4 * i, 0, 3), out[4 * i + 3] = static_cast<unsigned char>(n); break;
        default: std::memset(out + 4 * i, 0, 4); break;  // rejected types read nothing
      }
    }
  }

  // A primitive mode, or a bad one; the differential stream keeps to GL 1.5's (Mesa
  // also takes the adjacency modes 0xA-0xE).
  GLenum mode_arg() { return in_.enumerant(nullptr, 0) % (differential_ ? 10 : 16); }

  GLenum buffer_target() {
    static const GLenum targets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER};
    return in_.enumerant(targets, 2);
  }

  // The compressed formats (texture/compressed.hpp), which the registry's groups do not
  // name: images given as random blocks or compressed from random texels, sub-images,
  // read-backs. Sizes up to 16 (the read-backs of the generated calls fit the output
  // block) and 32768 (too large), odd and negative ones on miniGL's side alone (Mesa
  // takes sizes that are no power of two); imageSize right, off by one or random, never
  // beyond the scratch block (a list compiling the call copies that many bytes).
  void compressed() {
    // Format, block width, block bytes (blocks are 4 texels high): S3TC, the generic
    // formats, LATC, FXT1 (8x4 blocks), ETC2 and EAC (no online compression), and an
    // sRGB ETC2 format Mesa takes and miniGL does not.
    static const struct {
      GLenum format;
      GLsizei block_width, block_bytes;
    } formats[] = {{0x83F0, 4, 8},  {0x83F1, 4, 8},  {0x83F2, 4, 16}, {0x83F3, 4, 16}, {GL_COMPRESSED_RGB, 4, 8},
                   {GL_COMPRESSED_RGBA, 4, 16}, {0x8C70, 4, 8}, {0x8C72, 4, 16}, {0x86B0, 8, 16}, {0x86B1, 8, 16},
                   {0x9274, 4, 8},  {0x9278, 4, 16}, {0x9270, 4, 8},  {0x9272, 4, 16}, {0x9271, 4, 8},
                   {0x9273, 4, 16}, {0x9276, 4, 8},  {0x9275, 4, 8}};
    const auto& fmt = formats[in_.u8() % (std::size(formats) - (differential_ ? 1 : 0))];
    const GLenum f = fmt.format;
    const auto dim = [&]() -> GLsizei {
      const std::uint8_t b = in_.u8();
      if (!differential_ && (b & 0xC0) == 0xC0) return static_cast<GLsizei>(in_.size(kSized));
      return b % 16 == 15 ? 32768 : 1 << (b % 5);
    };
    const GLsizei w = dim(), h = dim();
    const GLsizei bytes = fmt.block_bytes;
    const auto blocks = [](GLsizei n, GLsizei b) { return n > 0 ? (n + b - 1) / b : 0; };
    GLsizei size = static_cast<GLsizei>(
        std::min<std::int64_t>(std::int64_t(blocks(w, fmt.block_width)) * blocks(h, 4) * bytes, kScratchBytes));
    switch (in_.u8() % 8) {
      case 0: size += 1; break;
      case 1: size = -1; break;
      case 2: size = static_cast<GLsizei>(in_.u16()); break;
      default: break;
    }
    size = std::min<GLsizei>(size, static_cast<GLsizei>(kScratchBytes));
    const GLenum target = (in_.u8() & 3) == 0 ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + in_.u8() % 6 : GL_TEXTURE_2D;
    const GLint level = static_cast<GLint>(in_.u8() % 5);
    // Each call goes through trace_call, so that a finding names it.
    const auto call = [](const char* name, auto gl, auto... args) {
      trace_call(name, args...);
      gl(args...);
    };
    switch (in_.u8() % 5) {
      case 0:
      case 1:
        call("glCompressedTexImage2D", glCompressedTexImage2D, target, level, f, w, h, 0, size,
             static_cast<const void*>(scratch_block()));
        break;
      case 2: {
        static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT_4_4_4_4, GL_BYTE};
        static const GLenum fmts[] = {GL_RGBA, GL_RGB, GL_LUMINANCE_ALPHA, GL_BGRA};
        const GLenum fmt = fmts[in_.u8() % 4], type = types[in_.u8() % 4];
        if (w <= 16 && h <= 16)
          call("glTexImage2D", glTexImage2D, target, level, static_cast<GLint>(f), w, h, 0, fmt, type,
               static_cast<const void*>(scratch_block()));
        break;
      }
      case 3: {
        const GLint x = static_cast<GLint>(in_.u8() % 6) * 2 - 2, y = static_cast<GLint>(in_.u8() % 6) * 2 - 2;
        if (in_.u8() & 1)
          call("glCompressedTexSubImage2D", glCompressedTexSubImage2D, target, level, x, y, w, h, f, size,
               static_cast<const void*>(scratch_block()));
        else if (w <= 16 && h <= 16)
          call("glTexSubImage2D", glTexSubImage2D, target, level, x, y, w, h, GLenum(GL_RGBA), GLenum(GL_UNSIGNED_BYTE),
               static_cast<const void*>(scratch_block()));
        break;
      }
      default:
        call("glGetCompressedTexImage", glGetCompressedTexImage, target, level, static_cast<void*>(output_block()));
        break;
    }
  }

  void hand(int op) {
    unsigned char* scratch = scratch_block();
    unsigned char* fixed = scratch + kScratchBytes - kFixedRegion;
    switch (op) {
      case kNewList: {
        static const GLenum modes[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE};
        const unsigned name = in_.object_name();
        const GLenum mode = in_.enumerant(modes, 2);
        if (name < lowest_opened_) {
          lowest_opened_ = name;
          calls_in_window_ = 0;
        }
        glNewList(name, mode);
        if (current_ >= 0) compiling_[current_] = true;
        in_.maybe_compiling = current_ >= 0;
        break;
      }
      case kEndList:
        glEndList();
        if (current_ >= 0) compiling_[current_] = false;
        in_.maybe_compiling = false;
        break;
      case kCallList:
        if (in_.u8() & 1) {
          glCallList(0);  // never a list: no effect (Mesa: INVALID_VALUE)
        } else if (may_call()) {
          glCallList(callable_name());
        }
        break;
      case kCallLists: {
        static const GLenum types[] = {GL_BYTE,  GL_UNSIGNED_BYTE, GL_SHORT,   GL_UNSIGNED_SHORT, GL_INT,
                                       GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
        const GLenum type = in_.enumerant(types, 10);
        const int n = static_cast<int>(in_.u8() % 4) - 1;  // -1 .. 2
        unsigned names[2] = {0, 0};
        if (n > 0 && !may_call()) break;
        for (int i = 0; i < std::max(n, 0); ++i) names[i] = callable_name();
        encode_names(type, names, 2, fixed);
        glCallLists(n, type, fixed);
        break;
      }
      case kBindBuffer: {
        // Client-memory pointers stay valid only while no array or element buffer is
        // bound: those bindings are made inside kBufferScene alone.
        const GLenum target = in_.enumerant(nullptr, 0);
        const unsigned name = in_.object_name();
        const bool array_target = target == GL_ARRAY_BUFFER || target == GL_ELEMENT_ARRAY_BUFFER;
        glBindBuffer(target, array_target ? 0 : name);
        break;
      }
      case kBufferData: {
        static const GLenum usages[] = {GL_STATIC_DRAW, GL_DYNAMIC_DRAW, GL_STREAM_READ, GL_STATIC_COPY};
        const GLenum target = buffer_target();
        const std::uint8_t how = in_.u8();
        const GLenum usage = in_.enumerant(usages, 4);
        if (how & 1) {
          glBufferData(target, static_cast<GLsizeiptr>(in_.u8()) * 16, scratch, usage);
        } else {
          // Sizes past any memory, without data: GL_OUT_OF_MEMORY or GL_INVALID_VALUE.
          static const GLsizeiptr sizes[] = {-1, 0, GLsizeiptr(1) << 40, std::numeric_limits<GLsizeiptr>::max(),
                                             std::numeric_limits<GLsizeiptr>::min()};
          // Not under ASan, whose operator new aborts instead of throwing.
          if (!differential_ && !kAddressSanitizer) glBufferData(target, sizes[(how >> 1) % 5], nullptr, usage);
        }
        break;
      }
      case kBufferSubData: {
        const GLenum target = buffer_target();
        const GLintptr offset = static_cast<GLintptr>(in_.integer());
        const GLsizeiptr size = static_cast<GLsizeiptr>(in_.size(kSized)) * 16;
        glBufferSubData(target, offset, size, scratch);
        break;
      }
      case kMapBuffer: {
        static const GLenum access[] = {GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE};
        const GLenum target = buffer_target();
        if (in_.u8() & 1)
          (void)glMapBuffer(target, in_.enumerant(access, 3));
        else
          (void)glUnmapBuffer(target);
        break;
      }
      case kBufferScene: buffer_scene(); break;
      case kPixelStore: {
        static const GLenum pnames[] = {GL_PACK_ALIGNMENT,   GL_UNPACK_ALIGNMENT,   GL_PACK_ROW_LENGTH,
                                        GL_UNPACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,     GL_UNPACK_SKIP_ROWS,
                                        GL_PACK_SKIP_PIXELS, GL_UNPACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES,
                                        GL_PACK_LSB_FIRST,   GL_UNPACK_LSB_FIRST};
        const GLenum pname = in_.enumerant(pnames, 11);
        const int value = static_cast<int>(in_.u8() % 19) - 2;  // -2 .. 16
        if (in_.u8() & 1)
          glPixelStorei(pname, value);
        else
          glPixelStoref(pname, static_cast<float>(value) + 0.25f);
        break;
      }
      case kPixelStoreImages: {
        // The 3D images' modes and the unpack byte swap (a separate operation so that
        // stored inputs keep decoding kPixelStore's names as they did).
        static const GLenum pnames[] = {GL_PACK_SKIP_IMAGES, GL_UNPACK_SKIP_IMAGES, GL_PACK_IMAGE_HEIGHT,
                                        GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SWAP_BYTES};
        const GLenum pname = in_.enumerant(pnames, 5);
        const int value = static_cast<int>(in_.u8() % 19) - 2;  // -2 .. 16
        if (in_.u8() & 1)
          glPixelStorei(pname, value);
        else
          glPixelStoref(pname, static_cast<float>(value) + 0.25f);
        break;
      }
      case kDrawElements: draw_elements(); break;
      case kInterleaved: {
        static const GLenum formats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F,
                                         GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F,
                                         GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
        const GLenum format = in_.enumerant(formats, 14);
        glInterleavedArrays(format, static_cast<GLsizei>(in_.size(kSized)) * 4, scratch);
        break;
      }
      case kContext: {
        static const int sizes[] = {1, 2, 3, 16, 33, 64};
        const std::uint8_t b = in_.u8();
        const int k = b % 3;
        switch (b >> 2 & 3) {
          case 0: open(k, sizes[in_.u8() % 6], sizes[in_.u8() % 6], (in_.u8() & 1) ? 24 : 0, (b & 0x40) ? 8 : 0); break;
          case 1: make_current(k); break;
          case 2: close(k); break;
          default:
            OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
            current_ = -1;
            break;
        }
        in_.maybe_compiling = current_ >= 0 && compiling_[current_];
        break;
      }
      case kDeepStack: {
        const int n = in_.u8();
        switch (in_.u8() % 6) {
          case 0: for (int i = 0; i < n; ++i) glPushMatrix(); break;
          case 1: for (int i = 0; i < n; ++i) glPopMatrix(); break;
          case 2: for (int i = 0; i < n; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS); break;
          case 3: for (int i = 0; i < n; ++i) glPopAttrib(); break;
          case 4: for (int i = 0; i < n; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); break;
          default: for (int i = 0; i < n; ++i) glPopClientAttrib(); break;
        }
        break;
      }
      case kFillScratch: {
        // Sixteen values for the fixed-size pointers (matrices, vectors), as floats,
        // doubles or integers; or a stretch of raw bytes at the block's start.
        const std::uint8_t how = in_.u8();
        if (how % 4 == 0) {
          for (int i = 0; i < 16; ++i) {
            const float f = static_cast<float>(in_.real());
            std::memcpy(fixed + 4 * i, &f, 4);
          }
        } else if (how % 4 == 1) {
          for (int i = 0; i < 16; ++i) {
            const double d = in_.real();
            std::memcpy(fixed + 8 * i, &d, 8);
          }
        } else if (how % 4 == 2) {
          for (int i = 0; i < 16; ++i) {
            const std::int32_t v = static_cast<std::int32_t>(in_.integer());
            std::memcpy(fixed + 4 * i, &v, 4);
          }
        } else {
          const int n = in_.u8();
          for (int i = 0; i < n; ++i) scratch[(how >> 2) * 64 + i] = in_.u8();
        }
        break;
      }
      case kMultiDrawArrays: {
        GLint first[4];
        GLsizei count[4];
        for (int i = 0; i < 4; ++i) {
          first[i] = static_cast<GLint>(in_.size(kSized));
          count[i] = static_cast<GLsizei>(in_.size(kSized));
        }
        const GLenum mode = mode_arg();
        glMultiDrawArrays(mode, first, count, static_cast<GLsizei>(in_.u8() % 6) - 1);
        break;
      }
      case kReadBack: {
        // The whole colour buffer when it fits the block, as the tests read it.
        glFinish();
        const Slot* s = current_ >= 0 ? &slots_[current_] : nullptr;
        if (s && s->width <= 16 && s->height <= 16)
          glReadPixels(0, 0, s->width, s->height, GL_RGBA, GL_UNSIGNED_BYTE, output_block());
        break;
      }
      case kCompressed: compressed(); break;
      case kGlu:
        if constexpr (kMiniGL) {
          if (!differential_) glu();
        }
        break;
      case kTexImageFormats: tex_image_formats(); break;
      case kGluMore:
        if constexpr (kMiniGL) {
          if (!differential_) glu_more();
        }
        break;
      case kGlut:
        // miniGL's side alone, as GLU. GLUT makes its windows' contexts current: the
        // calls that follow go there until a kContext operation makes a slot current.
        if constexpr (kMiniGL) {
          if (!differential_) {
            glut_operation(in_);
            glut_used_ = true;
            current_ = -1;
          }
        }
        break;
      default: break;
    }
  }

  // GLU (miniGL's: mglu*) on miniGL's side alone: GLU reports its errors as return values
  // and through callbacks, not through glGetError, so the differential check has nothing
  // to compare, and Debian's libGLU crashes on inputs miniGL's must survive (order-1 NURBS
  // patches under GLU_PARAMETRIC_ERROR). Sizes are bounded as the GL commands' are: what
  // GLU may legitimately read stays inside the client block.
  static void APIENTRY glu_enum(GLenum) {}
  static void APIENTRY glu_floats(GLfloat*) {}
  static void APIENTRY glu_none() {}
  static void APIENTRY glu_enum_data(GLenum, void*) {}
  static void APIENTRY glu_floats_data(GLfloat*, void*) {}
  static void APIENTRY glu_data(void*) {}
  // The GL commands as the tessellator calls its callbacks (a vertex's data is a void*):
  // clang's -fsanitize=function reports glVertex3dv called through another type.
  static void APIENTRY glu_begin(GLenum mode) { glBegin(mode); }
  static void APIENTRY glu_vertex(void* v) { glVertex3dv(static_cast<const GLdouble*>(v)); }
  static void APIENTRY glu_edge_flag(GLboolean flag) { glEdgeFlag(flag); }
  static void APIENTRY glu_end() { glEnd(); }
  static void APIENTRY glu_combine(GLdouble coords[3], void*[4], GLfloat[4], void** out) {
    static GLdouble pool[64][3];
    static int next = 0;
    GLdouble* v = pool[next++ % 64];
    for (int i = 0; i < 3; ++i) v[i] = coords[i];
    *out = v;
  }
  template <typename F>
  static _GLUfuncptr callback(F f) {
    return reinterpret_cast<_GLUfuncptr>(f);
  }

  float* fixed_floats() { return reinterpret_cast<float*>(scratch_block() + kScratchBytes - kFixedRegion); }
  double* fixed_doubles() { return reinterpret_cast<double*>(scratch_block() + kScratchBytes - kFixedRegion); }
  int* fixed_ints() { return reinterpret_cast<int*>(scratch_block() + kScratchBytes - kFixedRegion); }
  int small_count(int most) { return static_cast<int>(in_.u8() % (most + 3)) - 2; }  // -2 .. most

  void glu() {
    static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_BGRA,
                                     GL_BGR,  GL_RED, GL_DEPTH_COMPONENT, GL_COLOR_INDEX, GL_STENCIL_INDEX};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                   GL_FLOAT, GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                   GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_BYTE_3_3_2};
    static const GLenum internals[] = {GL_RGBA, GL_RGB, 4, 3, 2, 1, GL_LUMINANCE, GL_ALPHA, GL_RGBA8, GL_INTENSITY};
    unsigned char* in = scratch_block();
    unsigned char* out = output_block();
    const auto real = [&] { return in_.real(); };
    const auto format = [&] { return in_.enumerant(formats, std::size(formats)); };
    const auto type = [&] { return in_.enumerant(types, std::size(types)); };
    const auto internal = [&] { return static_cast<GLint>(in_.enumerant(internals, std::size(internals))); };
    const auto size = [&] { return static_cast<GLsizei>(in_.size(kSized)); };
    switch (in_.u8() % 16) {
      case 0: gluPerspective(real(), real(), real(), real()); break;
      case 1: gluOrtho2D(real(), real(), real(), real()); break;
      case 2: gluLookAt(real(), real(), real(), real(), real(), real(), real(), real(), real()); break;
      case 3: {
        GLint viewport[4];
        for (int& v : viewport) v = static_cast<GLint>(in_.integer());
        gluPickMatrix(real(), real(), real(), real(), viewport);
        break;
      }
      case 4: {
        // Matrices from the fixed region (which kFillScratch fills with doubles, NaN and
        // huge values among them), answers into the output block.
        const double* m = fixed_doubles();
        GLint viewport[4];
        for (int& v : viewport) v = static_cast<GLint>(in_.integer());
        double* r = reinterpret_cast<double*>(out);
        switch (in_.u8() % 3) {
          case 0: gluProject(real(), real(), real(), m, m + 16, viewport, r, r + 1, r + 2); break;
          case 1: gluUnProject(real(), real(), real(), m, m + 16, viewport, r, r + 1, r + 2); break;
          default: gluUnProject4(real(), real(), real(), real(), m, m + 16, viewport, real(), real(), r, r + 1, r + 2, r + 3);
        }
        break;
      }
      case 5: {
        const GLenum f = format();
        const GLsizei wi = size(), hi = size();
        const GLenum ti = type();
        const GLsizei wo = size(), ho = size();
        gluScaleImage(f, wi, hi, ti, in, wo, ho, type(), out);
        break;
      }
      case 6: gluBuild1DMipmaps(in_.enumerant(nullptr, 0) % 2 ? GL_TEXTURE_1D : GL_TEXTURE_2D, internal(), size(),
                                format(), type(), in);
        break;
      case 7: {
        const GLenum target = in_.u8() % 4 ? GL_TEXTURE_2D : GL_PROXY_TEXTURE_2D;
        const GLint fmt = internal();
        const GLsizei w = size(), h = size();
        const GLenum f = format(), t = type();
        if (in_.u8() & 1)
          gluBuild2DMipmaps(target, fmt, w, h, f, t, in);
        else
          gluBuild2DMipmapLevels(target, fmt, w, h, f, t, small_count(8), small_count(8), small_count(8), in);
        break;
      }
      case 8: {
        const GLint fmt = internal();
        const GLsizei w = small_count(8), h = small_count(8), d = small_count(8);
        const GLenum f = format(), t = type();
        gluBuild3DMipmaps(GL_TEXTURE_3D, fmt, w, h, d, f, t, in);
        break;
      }
      case 9:
      case 10: quadric(); break;
      case 11:
      case 12: tessellate(); break;
      case 13:
      case 14: nurbs(); break;
      default: {
        const GLubyte* e = gluErrorString(in_.enumerant(nullptr, 0));
        const GLubyte* g = gluGetString(in_.u8() % 3 ? GLU_VERSION : GLU_EXTENSIONS);
        if (e && g) (void)gluCheckExtension(reinterpret_cast<const GLubyte*>("GLU_EXT_nurbs_tessellator"), g);
      }
    }
  }

  // glTexImage with the internal formats by name: the generated calls read glTexImage's
  // internal format (a GLint in gl.xml) as a size, 0 to 16, so they reach only 1 to 4.
  // The image is specified, replaced in part and read back in any format and type.
  void tex_image_formats() {
    static const GLenum internals[] = {
        GL_ALPHA, GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16, GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8,
        GL_LUMINANCE12, GL_LUMINANCE16, GL_LUMINANCE_ALPHA, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2,
        GL_LUMINANCE8_ALPHA8, GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16, GL_INTENSITY,
        GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16, GL_R3_G3_B2, GL_RGB, GL_RGB4, GL_RGB5, GL_RGB8,
        GL_RGB10, GL_RGB12, GL_RGB16, GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12,
        GL_RGBA16, GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32,
        GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA, GL_COMPRESSED_INTENSITY,
        GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_RED, GL_BGRA, 1, 2, 3, 4};
    static const GLenum formats[] = {GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, GL_RED, GL_GREEN,
                                     GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGR,
                                     GL_BGRA};
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
                                   GL_FLOAT, GL_BITMAP, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV,
                                   GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,
                                   GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
                                   GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
                                   GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
    static const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_PROXY_TEXTURE_1D,
                                     GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D, GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                                     GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_PROXY_TEXTURE_CUBE_MAP};
    unsigned char* in = scratch_block();
    const GLenum target = in_.enumerant(targets, std::size(targets));
    const GLint level = static_cast<GLint>(in_.u8() % 6) - 1;  // -1 .. 4
    const GLint internal = static_cast<GLint>(in_.enumerant(internals, std::size(internals)));
    const GLsizei w = static_cast<GLsizei>(in_.size(kSized)), h = static_cast<GLsizei>(in_.size(kSized)),
                  d = static_cast<GLsizei>(in_.size(kSized));
    const GLint border = in_.u8() % 8 == 0;
    const GLenum format = in_.enumerant(formats, std::size(formats)), type = in_.enumerant(types, std::size(types));
    const std::uint8_t what = in_.u8();
    const void* pixels = what & 1 ? nullptr : in;
    const int dims = target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D   ? 1
                     : target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D ? 3
                                                                                : 2;
    trace_call("teximageformats", target, level, internal, w, h, d, border, format, type);
    if (dims == 1)
      glTexImage1D(target, level, internal, w, border, format, type, pixels);
    else if (dims == 2)
      glTexImage2D(target, level, internal, w, h, border, format, type, pixels);
    else
      glTexImage3D(target, level, internal, w, h, d, border, format, type, pixels);
    const GLenum sub_format = in_.enumerant(formats, std::size(formats)), sub_type = in_.enumerant(types, std::size(types));
    const GLint x = static_cast<GLint>(in_.u8() % 20) - 2, y = static_cast<GLint>(in_.u8() % 20) - 2;
    const GLsizei sw = static_cast<GLsizei>(in_.size(kSized)), sh = static_cast<GLsizei>(in_.size(kSized));
    if (what & 2) {
      if (dims == 1)
        glTexSubImage1D(target, level, x, sw, sub_format, sub_type, in);
      else if (dims == 2)
        glTexSubImage2D(target, level, x, y, sw, sh, sub_format, sub_type, in);
      else
        glTexSubImage3D(target, level, x, y, 0, sw, sh, 1, sub_format, sub_type, in);
    }
    if (what & 4) {
      GLint v = 0;
      glGetTexLevelParameteriv(target, level, in_.u8() & 1 ? GL_TEXTURE_INTERNAL_FORMAT : GL_TEXTURE_DEPTH_SIZE, &v);
    }
    if (what & 8) glGetTexImage(target, level, sub_format, sub_type, output_block());
  }

  // The GLU commands glu() leaves out (a separate operation so that stored inputs keep
  // decoding glu()'s as they did): the level builders, GLU 1.1's polygon interface, the
  // property queries and the NURBS callback data.
  void glu_more() {
    static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_BGRA,
                                     GL_BGR,  GL_RED, GL_DEPTH_COMPONENT, GL_COLOR_INDEX, GL_STENCIL_INDEX};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                   GL_FLOAT, GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                   GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_BYTE_3_3_2};
    static const GLenum internals[] = {GL_RGBA, GL_RGB, 4, 3, 2, 1, GL_LUMINANCE, GL_ALPHA, GL_RGBA8, GL_INTENSITY};
    static const GLenum targets_1d[] = {GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D, GL_TEXTURE_2D};
    static const GLenum targets_3d[] = {GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D, GL_TEXTURE_2D};
    static const GLenum tess_properties[] = {GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY, GLU_TESS_TOLERANCE};
    static const GLenum nurbs_properties[] = {GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_CULLING,
                                              GLU_AUTO_LOAD_MATRIX, GLU_PARAMETRIC_TOLERANCE, GLU_SAMPLING_METHOD,
                                              GLU_U_STEP, GLU_V_STEP, GLU_NURBS_MODE};
    static const GLenum contour_types[] = {GLU_EXTERIOR, GLU_INTERIOR, GLU_UNKNOWN, GLU_CW, GLU_CCW};
    unsigned char* in = scratch_block();
    const auto format = [&] { return in_.enumerant(formats, std::size(formats)); };
    const auto type = [&] { return in_.enumerant(types, std::size(types)); };
    const auto internal = [&] { return static_cast<GLint>(in_.enumerant(internals, std::size(internals))); };
    switch (in_.u8() % 5) {
      case 0: {
        const GLenum target = in_.enumerant(targets_1d, std::size(targets_1d));
        const GLint fmt = internal();
        const GLsizei w = static_cast<GLsizei>(in_.size(kSized));
        const GLenum f = format(), t = type();
        const GLint level = small_count(8), base = small_count(8), max = small_count(8);
        gluBuild1DMipmapLevels(target, fmt, w, f, t, level, base, max, in);
        break;
      }
      case 1: {
        const GLenum target = in_.enumerant(targets_3d, std::size(targets_3d));
        const GLint fmt = internal();
        const GLsizei w = small_count(8), h = small_count(8), d = small_count(8);
        const GLenum f = format(), t = type();
        const GLint level = small_count(8), base = small_count(8), max = small_count(8);
        gluBuild3DMipmapLevels(target, fmt, w, h, d, f, t, level, base, max, in);
        break;
      }
      case 2: {
        // GLU 1.1's polygons: gluBeginPolygon, gluNextContour, gluEndPolygon, on the
        // client block's first doubles as tessellate() takes them.
        GLUtesselator* t = gluNewTess();
        if (!t) return;
        const std::uint8_t calls = in_.u8();
        if (calls & 1) gluTessCallback(t, GLU_TESS_BEGIN, callback(glu_begin));
        if (calls & 2) gluTessCallback(t, GLU_TESS_VERTEX, callback(glu_vertex));
        if (calls & 4) gluTessCallback(t, GLU_TESS_END, callback(glu_end));
        if (calls & 8) gluTessCallback(t, GLU_TESS_COMBINE, callback(glu_combine));
        double* v = reinterpret_cast<double*>(scratch_block());
        const bool balanced = in_.u8() % 8 != 0;
        gluBeginPolygon(t);
        const int contours = 1 + in_.u8() % 3;
        for (int c = 0; c < contours; ++c) {
          if (c > 0 || in_.u8() % 4 == 0) gluNextContour(t, in_.enumerant(contour_types, std::size(contour_types)));
          const int n = in_.u8() % 17;
          for (int i = 0; i < n; ++i) {
            double* p = v + 3 * (in_.u8() % 48);
            gluTessVertex(t, p, p);
          }
        }
        if (balanced) gluEndPolygon(t);
        GLdouble value = 0;
        gluGetTessProperty(t, in_.enumerant(tess_properties, std::size(tess_properties)), &value);
        gluDeleteTess(t);
        break;
      }
      default: {
        GLUnurbs* n = gluNewNurbsRenderer();
        if (!n) return;
        for (int i = in_.u8() % 4; i > 0; --i) {
          const GLenum property = in_.enumerant(nurbs_properties, std::size(nurbs_properties));
          gluNurbsProperty(n, property, static_cast<float>(in_.real()));
          GLfloat value = 0;
          gluGetNurbsProperty(n, in_.enumerant(nurbs_properties, std::size(nurbs_properties)), &value);
        }
        if (in_.u8() & 1)
          gluNurbsCallbackData(n, scratch_block());
        else
          gluNurbsCallbackDataEXT(n, scratch_block());
        gluNurbsCallback(n, GLU_NURBS_BEGIN_DATA, callback(glu_enum_data));
        gluNurbsCallback(n, GLU_NURBS_VERTEX_DATA, callback(glu_floats_data));
        gluNurbsCallback(n, GLU_NURBS_END_DATA, callback(glu_data));
        if (in_.u8() & 1) gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
        const GLint k = static_cast<GLint>(in_.u8() % 19) - 2, s = static_cast<GLint>(in_.u8() % 18) - 1;
        const GLint o = static_cast<GLint>(in_.u8() % 10) - 1;
        gluBeginCurve(n);
        gluNurbsCurve(n, k, fixed_floats(), s, reinterpret_cast<float*>(scratch_block()), o, GL_MAP1_VERTEX_4);
        gluEndCurve(n);
        gluDeleteNurbsRenderer(n);
      }
    }
  }

  void quadric() {
    static const GLenum styles[] = {GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE};
    static const GLenum normals[] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
    static const GLenum orientations[] = {GLU_OUTSIDE, GLU_INSIDE};
    GLUquadric* q = gluNewQuadric();
    if (!q) return;
    gluQuadricDrawStyle(q, in_.enumerant(styles, 4));
    gluQuadricNormals(q, in_.enumerant(normals, 3));
    gluQuadricOrientation(q, in_.enumerant(orientations, 2));
    gluQuadricTexture(q, in_.boolean());
    if (in_.u8() % 8 == 0) gluQuadricCallback(q, GLU_ERROR, callback(glu_enum));
    const int slices = small_count(40), stacks = small_count(40);
    switch (in_.u8() % 4) {
      case 0: gluSphere(q, in_.real(), slices, stacks); break;
      case 1: gluCylinder(q, in_.real(), in_.real(), in_.real(), slices, stacks); break;
      case 2: gluDisk(q, in_.real(), in_.real(), slices, stacks); break;
      default: gluPartialDisk(q, in_.real(), in_.real(), slices, stacks, in_.real(), in_.real());
    }
    gluDeleteQuadric(q);
  }

  // Up to three contours of up to 16 vertices, their coordinates the client block's
  // first doubles (kFillScratch writes raw bytes there: NaN, Inf and huge values too).
  void tessellate() {
    static const GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                   GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
    GLUtesselator* t = gluNewTess();
    if (!t) return;
    gluTessProperty(t, GLU_TESS_WINDING_RULE, in_.enumerant(rules, 5));
    if (in_.u8() & 1) gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, in_.u8() & 1);
    if (in_.u8() % 4 == 0) gluTessProperty(t, GLU_TESS_TOLERANCE, in_.real());
    if (in_.u8() & 1) gluTessNormal(t, in_.real(), in_.real(), in_.real());
    const std::uint8_t calls = in_.u8();
    if (calls & 1) gluTessCallback(t, GLU_TESS_BEGIN, callback(glu_begin));
    if (calls & 2) gluTessCallback(t, GLU_TESS_VERTEX, callback(glu_vertex));
    if (calls & 4) gluTessCallback(t, GLU_TESS_END, callback(glu_end));
    if (calls & 8) gluTessCallback(t, GLU_TESS_COMBINE, callback(glu_combine));
    if (calls & 16) gluTessCallback(t, GLU_TESS_EDGE_FLAG, callback(glu_edge_flag));
    if (calls & 32) gluTessCallback(t, GLU_TESS_ERROR, callback(glu_enum));
    if (calls & 64) gluTessCallback(t, GLU_TESS_BEGIN_DATA, callback(glu_enum_data));
    double* v = reinterpret_cast<double*>(scratch_block());
    const bool balanced = in_.u8() % 8 != 0;
    gluTessBeginPolygon(t, nullptr);
    const int contours = 1 + in_.u8() % 3;
    for (int c = 0; c < contours; ++c) {
      gluTessBeginContour(t);
      const int n = in_.u8() % 17;
      for (int i = 0; i < n; ++i) {
        double* p = v + 3 * (in_.u8() % 48);
        gluTessVertex(t, p, p);
      }
      if (balanced || c + 1 < contours) gluTessEndContour(t);
    }
    if (balanced) gluTessEndPolygon(t);
    gluDeleteTess(t);
  }

  // A curve or a trimmed surface of up to 16 knots per direction, knots from the fixed
  // region, control points from the client block's first floats.
  void nurbs() {
    static const GLenum properties[] = {GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE,     GLU_CULLING,
                                        GLU_AUTO_LOAD_MATRIX,   GLU_PARAMETRIC_TOLERANCE, GLU_SAMPLING_METHOD,
                                        GLU_U_STEP,             GLU_V_STEP,           GLU_NURBS_MODE};
    static const GLenum values[] = {GLU_FILL,          GLU_OUTLINE_POLYGON,  GLU_OUTLINE_PATCH, GLU_PATH_LENGTH,
                                    GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE, GLU_OBJECT_PATH_LENGTH,
                                    GLU_OBJECT_PARAMETRIC_ERROR, GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR};
    static const GLenum curves[] = {GL_MAP1_VERTEX_3,         GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_NORMAL,
                                    GL_MAP1_TEXTURE_COORD_2,  GL_MAP1_INDEX,    GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3};
    static const GLenum surfaces[] = {GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_NORMAL,
                                      GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_4};
    GLUnurbs* n = gluNewNurbsRenderer();
    if (!n) return;
    for (int i = in_.u8() % 4; i > 0; --i) {
      const GLenum property = in_.enumerant(properties, std::size(properties));
      const float value = in_.u8() & 1 ? static_cast<float>(in_.enumerant(values, std::size(values)))
                                       : static_cast<float>(in_.real());
      gluNurbsProperty(n, property, value);
    }
    const std::uint8_t calls = in_.u8();
    if (calls & 1) gluNurbsCallback(n, GLU_NURBS_ERROR, callback(glu_enum));
    if (calls & 2) gluNurbsCallback(n, GLU_NURBS_BEGIN, callback(glu_enum));
    if (calls & 4) gluNurbsCallback(n, GLU_NURBS_VERTEX, callback(glu_floats));
    if (calls & 8) gluNurbsCallback(n, GLU_NURBS_NORMAL_DATA, callback(glu_floats_data));
    if (calls & 16) gluNurbsCallback(n, GLU_NURBS_END, callback(glu_none));
    if (calls & 32) gluNurbsCallback(n, GLU_NURBS_END_DATA, callback(glu_data));
    if (calls & 64) gluNurbsCallback(n, GLU_NURBS_BEGIN_DATA, callback(glu_enum_data));
    if (calls & 128) {
      GLint viewport[4];
      for (int& v : viewport) v = static_cast<GLint>(in_.integer());
      gluLoadSamplingMatrices(n, fixed_floats(), fixed_floats() + 16, viewport);
    }
    float* knots = fixed_floats();
    float* control = reinterpret_cast<float*>(scratch_block());
    const auto order = [&] { return static_cast<GLint>(in_.u8() % 10) - 1; };     // -1 .. 8
    const auto stride = [&] { return static_cast<GLint>(in_.u8() % 18) - 1; };    // -1 .. 16
    const auto knot_count = [&] { return static_cast<GLint>(in_.u8() % 19) - 2; };  // -2 .. 16
    const bool balanced = in_.u8() % 8 != 0;
    if (in_.u8() & 1) {
      gluBeginCurve(n);
      for (int i = 1 + in_.u8() % 2; i > 0; --i) {
        const GLint k = knot_count(), s = stride(), o = order();
        gluNurbsCurve(n, k, knots, s, control, o, in_.enumerant(curves, std::size(curves)));
      }
      if (balanced) gluEndCurve(n);
    } else {
      gluBeginSurface(n);
      const GLint sk = knot_count(), tk = knot_count();
      const GLint ss = stride() * 4, ts = stride();
      const GLint so = order(), to = order();
      gluNurbsSurface(n, sk, knots, tk, knots + 16, ss, ts, control, so, to,
                      in_.enumerant(surfaces, std::size(surfaces)));
      for (int trims = in_.u8() % 3; trims > 0; --trims) {
        gluBeginTrim(n);
        if (in_.u8() & 1) {
          const GLint count = small_count(16), s = stride();
          gluPwlCurve(n, count, control + 64, s, in_.u8() & 1 ? GLU_MAP1_TRIM_2 : GLU_MAP1_TRIM_3);
        } else {
          const GLint k = knot_count(), s = stride(), o = order();
          gluNurbsCurve(n, k, knots + 32, s, control + 64, o, in_.u8() & 1 ? GLU_MAP1_TRIM_2 : GLU_MAP1_TRIM_3);
        }
        if (balanced) gluEndTrim(n);
      }
      if (balanced) gluEndSurface(n);
    }
    gluDeleteNurbsRenderer(n);
  }

  // Indices below 17 in every encoding, so a client-memory draw reads at most 17
  // vertices of at most 16 x 4 bytes' stride.
  void draw_elements() {
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
    const GLenum mode = mode_arg();
    const GLenum type = in_.enumerant(types, 3);
    const GLsizei count = static_cast<GLsizei>(in_.size(kSized));
    unsigned char* idx = scratch_block() + kScratchBytes - kFixedRegion;
    for (int i = 0; i < 16; ++i) {
      const unsigned v = in_.u8() % 17;
      if (type == GL_UNSIGNED_SHORT) {
        const std::uint16_t s = static_cast<std::uint16_t>(v);
        std::memcpy(idx + 2 * i, &s, 2);
      } else if (type == GL_UNSIGNED_INT) {
        std::memcpy(idx + 4 * i, &v, 4);
      } else {
        idx[i] = static_cast<unsigned char>(v);
      }
    }
    switch (in_.u8() % 3) {
      case 0: glDrawElements(mode, count, type, idx); break;
      case 1: glDrawRangeElements(mode, in_.u8() % 17, in_.u8() % 17, count, type, idx); break;
      default: {
        const GLsizei counts[2] = {count, count};
        const void* lists[2] = {idx, idx};
        glMultiDrawElements(mode, counts, type, lists, static_cast<GLsizei>(in_.u8() % 4) - 1);
        break;
      }
    }
  }

  // Vertex and element data in buffer objects, with offsets and ranges past the
  // buffer's end (the GL knows its size: nothing outside it may be read). Both bindings
  // are undone before the operation ends.
  void buffer_scene() {
    const unsigned vb = 1 + in_.u8() % 8, eb = 1 + in_.u8() % 8;
    const GLsizeiptr bytes = static_cast<GLsizeiptr>(in_.u8()) * 16;
    const GLint size = 2 + in_.u8() % 3;
    const GLsizei stride = static_cast<GLsizei>(in_.u8() % 5) * 8;
    // Offsets past the end only where Mesa is not along: it reads whatever lies there.
    const std::uint8_t ob = in_.u8();
    const std::size_t offset = differential_ ? 0 : static_cast<std::size_t>(ob) * 16;
    const GLenum mode = mode_arg();
    const GLint first = static_cast<GLint>(in_.size(kSized));
    const GLsizei count = static_cast<GLsizei>(in_.size(kSized));
    const bool elements = in_.u8() & 1;
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glBufferData(GL_ARRAY_BUFFER, bytes, scratch_block(), GL_STATIC_DRAW);
    glVertexPointer(size, GL_FLOAT, stride, reinterpret_cast<const void*>(offset));
    glEnableClientState(GL_VERTEX_ARRAY);
    if (differential_ && bytes < (first + count) * std::max<GLsizei>(stride, size * 4)) {
      // Mesa reads past the buffer: stay inside it there.
    } else if (elements) {
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, eb);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, 64, scratch_block() + kScratchBytes - kFixedRegion, GL_STATIC_DRAW);
      if (!differential_) glDrawElements(mode, count, GL_UNSIGNED_BYTE, reinterpret_cast<const void*>(offset / 4));
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    } else {
      glDrawArrays(mode, first, count);
    }
    // Later arrays read client memory again (the pointer captures the binding).
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(4, GL_FLOAT, 0, scratch_block());
  }
};

}  // namespace

const char* op_name(std::uint16_t op) {
  return op < kCommandCount ? kCommands[op].name : kHandOpNames[op - kCommandCount];
}

void run(const std::uint8_t* data, std::size_t size, bool differential, Trace* trace) {
  std::memset(scratch_block(), 0, kScratchBytes);
  std::memset(output_block(), 0, kScratchBytes);
  Input in(data, size, differential);
  Stream s(in, differential);
  s.run(trace);
}

}  // namespace mgl::fuzz::MGL_SCENE_SIDE
