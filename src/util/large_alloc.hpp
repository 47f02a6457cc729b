// Memory for large buffers (framebuffer planes, vertex and bin storage): straight from
// the kernel, 2 MiB-aligned and advised onto transparent huge pages.
//
// Why: on the VMs miniGL is measured on, the first touch of each 4 KiB page costs 9-23
// microseconds (docs/performance.md, "First frame"), so a fresh process spends much of
// its first frame in page faults. One huge page replaces 512 of them: 0.1 ms to a few
// ms per 2 MiB (more when the hypervisor must back the memory anew), against 5-12 ms.
// THP is usually in "madvise" mode, hence the advice.
//
// Policy (one place for it): a request of at least kLargeBytes gets its own mapping,
// aligned to a huge page. Its length is rounded up to whole huge pages when that adds at
// most kLargeBytes (so a 1 MiB depth buffer takes one huge page: one fault instead of
// 256, for 1 MiB more resident memory); otherwise the whole huge pages inside it are
// huge and the tail has small pages. ZeroedArray also puts medium requests (from
// kMediumBytes up to kLargeBytes: the bins' arenas) side by side in shared huge pages,
// so the two arenas of a context's bins cost one fault, not 256. Smaller requests go to
// the heap. Mapped memory reads as zeros and costs nothing until touched, so ZeroedArray
// needs no memset and pages that a frame does not use (a stencil buffer nobody clears)
// are never faulted.
//
// Header-only on purpose: the benchmarks use it on both sides (miniGL's and Mesa's)
// without linking miniGL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include <sys/mman.h>

namespace mgl::util {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
inline constexpr std::size_t kLargeBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMediumBytes = std::size_t{256} << 10;

// The mapping's length for a large request.
constexpr std::size_t large_mapping_length(std::size_t bytes) {
  const std::size_t huge = (bytes + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  return huge - bytes <= kLargeBytes ? huge : (bytes + 4095) & ~std::size_t{4095};
}

// Zero-filled, untouched, huge-page-aligned memory of at least `bytes` (>= kLargeBytes);
// null if the kernel refuses. Release with unmap_large(p, bytes).
inline void* map_large(std::size_t bytes) noexcept {
  const std::size_t length = large_mapping_length(bytes);
  if (length < bytes || length > (std::size_t{1} << 46)) return nullptr;  // overflow, or no such memory
  // Over-map by a huge page less a small page, then cut both ends to alignment.
  const std::size_t slack = kHugePageBytes - 4096;
  void* raw = mmap(nullptr, length + slack, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePageBytes - 1) & ~std::uintptr_t{kHugePageBytes - 1};
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t end = start + length + slack;
  if (end > aligned + length) munmap(reinterpret_cast<void*>(aligned + length), end - (aligned + length));
#ifdef MADV_HUGEPAGE
  madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
  return reinterpret_cast<void*>(aligned);
}

inline void unmap_large(void* p, std::size_t bytes) noexcept {
  if (p) munmap(p, large_mapping_length(bytes));
}

// Medium blocks, carved in order from huge-page slabs of kHugePageBytes. Space is never
// reused within a slab, so every block is fresh zeros; a slab is unmapped when its last
// block is freed. The waste is bounded: a slab holds at least two blocks.
class MediumSlabs {
 public:
  // Never destroyed: arrays in objects destroyed at exit, after any function-local
  // static made later, may still free into it.
  static MediumSlabs& instance() {
    static MediumSlabs* const slabs = new MediumSlabs;
    return *slabs;
  }

  void* allocate(std::size_t bytes) noexcept {
    bytes = (bytes + 4095) & ~std::size_t{4095};
    std::lock_guard lock(mutex_);
    if (slabs_.empty() || kHugePageBytes - slabs_.back().used < bytes) {
      void* base = map_large(kHugePageBytes);
      if (!base) return nullptr;
      try {
        slabs_.push_back(Slab{static_cast<char*>(base), 0, 0});
      } catch (...) {
        unmap_large(base, kHugePageBytes);
        return nullptr;
      }
    }
    Slab& slab = slabs_.back();
    void* p = slab.base + slab.used;
    slab.used += bytes;
    ++slab.live;
    return p;
  }

  void free(void* p) noexcept {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < slabs_.size(); ++i) {
      Slab& slab = slabs_[i];
      if (static_cast<char*>(p) < slab.base || static_cast<char*>(p) >= slab.base + kHugePageBytes) continue;
      if (--slab.live == 0) {
        unmap_large(slab.base, kHugePageBytes);
        slabs_.erase(slabs_.begin() + static_cast<std::ptrdiff_t>(i));
      }
      return;
    }
  }

 private:
  struct Slab {
    char* base;
    std::size_t used, live;
  };
  std::mutex mutex_;
  std::vector<Slab> slabs_;
};

// A std::allocator for std::vector and friends: large requests through map_large.
template <class T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() noexcept = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBytes) return static_cast<T*>(::operator new(bytes, std::align_val_t{alignof(T)}));
    void* p = map_large(bytes);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBytes) ::operator delete(p, std::align_val_t{alignof(T)});
    else unmap_large(p, bytes);
  }
  template <class U>
  bool operator==(const LargeAllocator<U>&) const noexcept { return true; }
};

// A fixed-size array of trivially copyable T that starts as all zero bytes without being
// written: large ones are fresh mappings, medium ones fresh slab space, small ones come
// from calloc. get() and the bool test are unique_ptr<T[]>'s, for holders of one.
template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T> && alignof(T) <= alignof(std::max_align_t));

 public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n) { reset(n); }
  ZeroedArray(ZeroedArray&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  ZeroedArray& operator=(ZeroedArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  ~ZeroedArray() { release(); }

  // Replaces the contents with n zero elements (fresh storage). Throws std::bad_alloc.
  void reset(std::size_t n) {
    release();
    if (n == 0) return;
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    void* p = bytes >= kLargeBytes    ? map_large(bytes)
              : bytes >= kMediumBytes ? MediumSlabs::instance().allocate(bytes)
                                      : std::calloc(n, sizeof(T));
    if (!p) throw std::bad_alloc();
    data_ = static_cast<T*>(p);
    size_ = n;
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  T* get() const { return data_; }
  explicit operator bool() const { return data_ != nullptr; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  void release() noexcept {
    if (!data_) return;
    const std::size_t bytes = size_ * sizeof(T);
    if (bytes >= kLargeBytes) unmap_large(data_, bytes);
    else if (bytes >= kMediumBytes) MediumSlabs::instance().free(data_);
    else std::free(data_);
    data_ = nullptr;
    size_ = 0;
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace mgl::util
