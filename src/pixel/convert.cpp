#include "pixel/convert.hpp"

#include <cmath>
#include <cstring>
#include <emmintrin.h>

namespace mgl::pixel {

namespace {

// A value of one element: integers exactly, floats as floats.
struct Value {
  bool is_float = false;
  std::int64_t i = 0;
  float f = 0.0f;
};

int elem_bits(Elem e) { return 8 * elem_bytes(e); }
bool elem_signed(Elem e) { return e == Elem::s8 || e == Elem::s16 || e == Elem::s32; }

std::uint64_t uint_max(unsigned bits) { return bits >= 64 ? ~0ull : (1ull << bits) - 1; }
std::int64_t int_max(unsigned bits) { return std::int64_t((1ull << (bits - 1)) - 1); }

// Mesa's rounding helpers (util/rounding.h: cvtss2si, which gives INT64_MIN for NaN and
// out-of-range values).
std::int64_t round_even(float x) { return _mm_cvtss_si64(_mm_set_ss(x)); }

// format_utils.h's conversions, with its integer widths.
std::uint64_t unorm_to_unorm(std::uint64_t x, unsigned src_bits, unsigned dst_bits) {
  if (src_bits < dst_bits) {
    // EXTEND_NORMALIZED_INT: multiply by the whole ratio, then replicate the top bits.
    const std::uint64_t ratio = std::uint64_t(int(uint_max(dst_bits) / uint_max(src_bits)));
    const std::uint64_t rest = (dst_bits % src_bits) ? (x >> (src_bits - dst_bits % src_bits)) : 0;
    return std::uint32_t(x * ratio + rest);
  }
  if (src_bits > dst_bits) {
    const std::uint64_t half = (1ull << (src_bits - 1)) - 1;
    if (src_bits + dst_bits > 32) return (x * uint_max(dst_bits) + half) / uint_max(src_bits);
    return std::uint32_t(std::uint32_t(x) * std::uint32_t(uint_max(dst_bits)) + std::uint32_t(half)) /
           std::uint32_t(uint_max(src_bits));
  }
  return x;
}
std::uint64_t snorm_to_unorm(std::int64_t x, unsigned src_bits, unsigned dst_bits) {
  return x < 0 ? 0 : unorm_to_unorm(std::uint64_t(x), src_bits - 1, dst_bits);
}
std::int64_t unorm_to_snorm(std::uint64_t x, unsigned src_bits, unsigned dst_bits) {
  return std::int64_t(unorm_to_unorm(x, src_bits, dst_bits - 1));
}
std::int64_t snorm_to_snorm(std::int64_t x, unsigned src_bits, unsigned dst_bits) {
  if (x < -int_max(src_bits)) return -int_max(dst_bits);
  if (src_bits < dst_bits) {
    const std::int64_t ratio = int(uint_max(dst_bits - 1) / uint_max(src_bits - 1));
    const std::int64_t rest = ((dst_bits - 1) % (src_bits - 1)) ? (x >> ((src_bits - 1) - (dst_bits - 1) % (src_bits - 1))) : 0;
    return x * ratio + rest;
  }
  return x >> (src_bits - dst_bits);
}
float unorm_to_float(std::uint64_t x, unsigned bits) { return float(x) * (1.0f / float(uint_max(bits))); }
float snorm_to_float(std::int64_t x, unsigned bits) {
  if (x <= -int_max(bits)) return -1.0f;
  return float(x) * (1.0f / float(int_max(bits)));
}
std::uint64_t float_to_unorm(float x, unsigned bits) {
  if (x < 0.0f) return 0;
  if (x > 1.0f) return uint_max(bits);
  // The product in float, the result truncated to Mesa's 32-bit unsigned return type.
  return std::uint32_t(round_even(x * float(uint_max(bits))));
}
std::int64_t float_to_snorm(float x, unsigned bits) {
  if (x < -1.0f) return -int_max(bits);
  if (x > 1.0f) return int_max(bits);
  return std::int32_t(round_even(x * float(int_max(bits))));
}

// _mesa_swizzle_and_convert's normalized conversion of one element.
Value convert(const Value& v, Elem from, Elem to) {
  Value r;
  if (from == to) return v;
  if (to == Elem::f32) {
    r.is_float = true;
    r.f = v.is_float ? v.f
          : elem_signed(from) ? snorm_to_float(v.i, unsigned(elem_bits(from)))
                              : unorm_to_float(std::uint64_t(v.i), unsigned(elem_bits(from)));
    return r;
  }
  const unsigned db = unsigned(elem_bits(to));
  if (v.is_float) {
    r.i = elem_signed(to) ? float_to_snorm(v.f, db) : std::int64_t(float_to_unorm(v.f, db));
    return r;
  }
  const unsigned sb = unsigned(elem_bits(from));
  if (elem_signed(from))
    r.i = elem_signed(to) ? snorm_to_snorm(v.i, sb, db) : std::int64_t(snorm_to_unorm(v.i, sb, db));
  else
    r.i = elem_signed(to) ? unorm_to_snorm(std::uint64_t(v.i), sb, db) : std::int64_t(unorm_to_unorm(std::uint64_t(v.i), sb, db));
  return r;
}

Value one(Elem e) {
  Value r;
  if (e == Elem::f32) {
    r.is_float = true;
    r.f = 1.0f;
  } else {
    r.i = elem_signed(e) ? int_max(unsigned(elem_bits(e))) : std::int64_t(uint_max(unsigned(elem_bits(e))));
  }
  return r;
}
Value zero(Elem e) {
  Value r;
  r.is_float = e == Elem::f32;
  return r;
}

Value read(Elem e, const std::uint8_t* p) {
  Value v;
  switch (e) {
    case Elem::u8: v.i = *p; break;
    case Elem::s8: v.i = std::int8_t(*p); break;
    case Elem::u16: { std::uint16_t x; std::memcpy(&x, p, 2); v.i = x; break; }
    case Elem::s16: { std::int16_t x; std::memcpy(&x, p, 2); v.i = x; break; }
    case Elem::u32: { std::uint32_t x; std::memcpy(&x, p, 4); v.i = x; break; }
    case Elem::s32: { std::int32_t x; std::memcpy(&x, p, 4); v.i = x; break; }
    case Elem::f32: v.is_float = true; std::memcpy(&v.f, p, 4); break;
  }
  return v;
}

void write(Elem e, std::uint8_t* p, const Value& v) {
  switch (e) {
    case Elem::u8:
    case Elem::s8: *p = std::uint8_t(v.i); break;
    case Elem::u16:
    case Elem::s16: { const std::uint16_t x = std::uint16_t(v.i); std::memcpy(p, &x, 2); break; }
    case Elem::u32:
    case Elem::s32: { const std::uint32_t x = std::uint32_t(v.i); std::memcpy(p, &x, 4); break; }
    case Elem::f32: std::memcpy(p, &v.f, 4); break;
  }
}

std::uint32_t read_word(Elem e, const std::uint8_t* p) { return std::uint32_t(read(e, p).i); }

// The value RGBA component `c` of a pixel reads through swizzle `s` (element or
// constant), as `as` (the intermediate or destination element type).
template <typename Get>
Value component(std::uint8_t s, Elem as, Get get) {
  if (s == kZero) return zero(as);
  if (s == kOne) return one(as);
  if (s > 3) return zero(as);
  return get(s);
}

std::uint8_t rebased(const std::array<std::uint8_t, 4>* rebase, std::uint8_t c) { return rebase ? (*rebase)[c] : c; }

// util_format's float to 8-bit conversion (util/u_math.h float_to_ubyte): the low
// mantissa byte of f * 255/256 + 2^15.
std::uint8_t float_to_ubyte(float f) {
  if (!(f > 0.0f)) return 0;
  if (f >= 1.0f) return 255;
  const float t = f * (255.0f / 256.0f) + 32768.0f;
  std::uint32_t i;
  std::memcpy(&i, &t, 4);
  return std::uint8_t(i);
}
// util_format's float to n-bit conversion: clamped, then (int)(x * max + 0.5f); NaN
// survives the clamp and converts to INT_MIN, 0 once masked.
std::uint64_t util_float_to_unorm(float f, unsigned bits) {
  if (bits == 8) return float_to_ubyte(f);
  const float c = f < 0.0f ? 0.0f : (f > 1.0f ? 1.0f : f);
  return c == c ? std::uint64_t(int(c * float(uint_max(bits)) + 0.5f)) & uint_max(bits) : 0;
}

// Unsigned bytes into unsigned bytes, unpacked on both sides (and not the same layout,
// which is copied with its padding bytes): every path of convert_row gives
// each destination byte a source byte, 0 or 255 unchanged (unorm8 to unorm8 converts
// nothing; the 8-bit intermediate is the bytes themselves), so the row is a byte
// shuffle, done here without the per-element conversions (glTexImage's RGB and
// luminance uploads into RGBX8: 20 times fewer instructions). False when it does not
// apply.
bool shuffle_bytes(const PixelDesc& from, const std::uint8_t* src, const PixelDesc& to, std::uint8_t* dst, std::size_t n,
                   const std::array<std::uint8_t, 4>* rebase) {
  if (rebase || from.packed || to.packed || from.elem != Elem::u8 || to.elem != Elem::u8 || from.depth || to.depth)
    return false;
  constexpr std::uint8_t kByteZero = 0xFE, kByteOne = 0xFF;
  const auto holds = to.holds();
  std::array<std::uint8_t, 4> pick{};
  for (std::uint8_t j = 0; j < to.count; ++j) {
    const std::uint8_t c = holds[j];
    const std::uint8_t s = c == kNone ? kZero : from.swizzle[c];
    pick[j] = s == kOne ? kByteOne : s > 3 ? kByteZero : s;
  }
  const std::size_t sb = from.count, db = to.count;
  const auto byte = [&](const std::uint8_t* p, std::uint8_t k) -> std::uint8_t {
    return k == kByteOne ? 255 : k == kByteZero ? 0 : p[k];
  };
  if (sb == 3 && db == 4 && pick == std::array<std::uint8_t, 4>{0, 1, 2, pick[3]} && pick[3] >= kByteZero) {
    // RGB into RGBX / RGBA.
    const std::uint32_t x = pick[3] == kByteOne ? 0xFF000000u : 0u;
    for (std::size_t i = 0; i < n; ++i, src += 3, dst += 4) {
      const std::uint32_t v = std::uint32_t(src[0]) | std::uint32_t(src[1]) << 8 | std::uint32_t(src[2]) << 16 | x;
      std::memcpy(dst, &v, 4);
    }
    return true;
  }
  if (sb == 4 && db == 4 && pick == std::array<std::uint8_t, 4>{0, 1, 2, pick[3]} && pick[3] >= kByteZero) {
    // RGBA into RGBX (glTexImage's RGBA uploads into RGB formats: FXT1 RGB, DXT1 RGB).
    const std::uint32_t x = pick[3] == kByteOne ? 0xFF000000u : 0u;
    for (std::size_t i = 0; i < n; ++i, src += 4, dst += 4) {
      std::uint32_t v;
      std::memcpy(&v, src, 4);
      v = (v & 0x00FFFFFFu) | x;
      std::memcpy(dst, &v, 4);
    }
    return true;
  }
  if (sb == 1 && db == 4 && pick[0] == 0 && pick[1] == 0 && pick[2] == 0 && (pick[3] == 0 || pick[3] >= kByteZero)) {
    // Luminance or intensity into RGBX / RGBA.
    const std::uint32_t x = pick[3] == kByteOne ? 0xFF000000u : 0u, l_alpha = pick[3] == 0 ? 0x01010101u : 0x010101u;
    for (std::size_t i = 0; i < n; ++i, dst += 4) {
      const std::uint32_t v = std::uint32_t(src[i]) * l_alpha | x;
      std::memcpy(dst, &v, 4);
    }
    return true;
  }
  for (std::size_t i = 0; i < n; ++i, src += sb, dst += db)
    for (std::size_t j = 0; j < db; ++j) dst[j] = byte(src, pick[j]);
  return true;
}

}  // namespace

void convert_row(const PixelDesc& from, const std::uint8_t* src, const PixelDesc& to, std::uint8_t* dst, std::size_t n,
                 const std::array<std::uint8_t, 4>* rebase) {
  const std::size_t sb = std::size_t(from.bytes()), db = std::size_t(to.bytes());
  // The same layout on both sides: a copy (Mesa's memcpy paths give the same bytes).
  if (!rebase && from.packed == to.packed && from.elem == to.elem && from.count == to.count &&
      from.swizzle == to.swizzle && from.depth == to.depth && (!from.packed || (from.shift == to.shift && from.bits == to.bits))) {
    std::memcpy(dst, src, n * sb);
    return;
  }
  if (shuffle_bytes(from, src, to, dst, n, rebase)) return;
  const int se = elem_bytes(from.elem), de = elem_bytes(to.elem);
  const auto holds = to.holds();
  // _mesa_format_convert's fast paths into a mesa_format: from RGBA8 through util_format's
  // 8-bit packing, from RGBA float through its float packing.
  const bool fast_u8 = !rebase && to.mesa_format && !to.depth && from.is_rgba(Elem::u8);
  const bool fast_float = !rebase && to.mesa_format && !to.depth && from.is_rgba(Elem::f32);
  if (!from.packed && !to.packed && !fast_u8 && !fast_float) {
    for (std::size_t i = 0; i < n; ++i, src += sb, dst += db) {
      for (std::uint8_t j = 0; j < to.count; ++j) {
        Value v = zero(to.elem);
        if (holds[j] != kNone) {
          const std::uint8_t c = rebased(rebase, holds[j]);
          const std::uint8_t s = c > 3 ? c : from.swizzle[c];
          v = component(s, to.elem, [&](std::uint8_t e) { return convert(read(from.elem, src + e * se), from.elem, to.elem); });
        }
        write(to.elem, dst + j * de, v);
      }
    }
    return;
  }
  const Elem inter = fast_u8 ? Elem::u8 : fast_float || to.signed_or_float() || to.max_bits() > 8 ? Elem::f32 : Elem::u8;
  for (std::size_t i = 0; i < n; ++i, src += sb, dst += db) {
    Value rgba[4];
    if (!from.packed) {
      for (std::uint8_t c = 0; c < 4; ++c) {
        const std::uint8_t r = rebased(rebase, c);
        const std::uint8_t s = r > 3 ? r : from.swizzle[r];
        rgba[c] = component(s, inter, [&](std::uint8_t e) { return convert(read(from.elem, src + e * se), from.elem, inter); });
      }
    } else {
      const std::uint32_t word = read_word(from.elem, src);
      Value raw[4];
      for (std::uint8_t c = 0; c < 4; ++c) {
        raw[c] = component(from.swizzle[c], inter, [&](std::uint8_t f) {
          const unsigned bits = from.bits[f];
          const std::uint64_t x = (word >> from.shift[f]) & uint_max(bits);
          Value v;
          if (inter == Elem::f32) {
            v.is_float = true;
            v.f = float(x) * (1.0f / float(uint_max(bits)));
          } else {
            v.i = std::int64_t(unorm_to_unorm(x, bits, 8));
          }
          return v;
        });
      }
      for (std::uint8_t c = 0; c < 4; ++c) {
        const std::uint8_t r = rebased(rebase, c);
        rgba[c] = r == kZero ? zero(inter) : r == kOne ? one(inter) : raw[r > 3 ? 0 : r];
      }
    }
    if (!to.packed) {
      for (std::uint8_t j = 0; j < to.count; ++j) {
        Value v = zero(to.elem);
        if (holds[j] != kNone) {
          if (fast_float && to.elem != Elem::f32)
            v.i = std::int64_t(util_float_to_unorm(rgba[holds[j]].f, unsigned(elem_bits(to.elem))));
          else
            v = convert(rgba[holds[j]], inter, to.elem);
        }
        write(to.elem, dst + j * de, v);
      }
    } else {
      std::uint32_t word = 0;
      for (std::uint8_t f = 0; f < to.count; ++f) {
        if (holds[f] == kNone) continue;
        const unsigned bits = to.bits[f];
        const Value& v = rgba[holds[f]];
        std::uint64_t x;
        if (v.is_float) {
          x = util_float_to_unorm(v.f, bits);
        } else {
          x = unorm_to_unorm(std::uint64_t(v.i), 8, bits);
        }
        word |= std::uint32_t((x & uint_max(bits)) << to.shift[f]);
      }
      write(to.elem, dst, Value{false, word, 0.0f});
    }
  }
}

}  // namespace mgl::pixel
