#include "backend/workers.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

namespace mgl::backend {

namespace {

constexpr int kMaxThreads = 64;

std::atomic<int> g_default_threads{0};

int environment_threads() {
  static const int threads = [] {
    if (const char* v = std::getenv("MINIGL_THREADS")) {
      const long n = std::strtol(v, nullptr, 10);
      if (n > 0) return static_cast<int>(std::min<long>(n, kMaxThreads));
    }
    const unsigned cores = std::thread::hardware_concurrency();
    return static_cast<int>(std::clamp<unsigned>(cores, 1u, kMaxThreads));
  }();
  return threads;
}

// Workers sleep on a condition variable between flushes. A flush publishes its job
// under the mutex and wakes them; jobs are claimed through one atomic word holding the
// flush's generation (high half) and the next job index (low half), so a worker that
// wakes late, after its flush has ended, can never claim a job of a later flush. The
// caller claims jobs too and waits only for jobs still running, not for workers that
// have not woken yet (on a loaded machine that may take milliseconds).
class Pool {
 public:
  ~Pool() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  void run(int threads, int count, void (*job)(void*, int), void* data) {
    threads = std::clamp(threads, 1, std::min(count, kMaxThreads));
    if (threads <= 1) {
      for (int i = 0; i < count; ++i) job(data, i);
      return;
    }
    std::lock_guard serial(run_mutex_);
    std::uint64_t generation;
    {
      std::lock_guard lock(mutex_);
      while (static_cast<int>(threads_.size()) < threads - 1) {
        const int index = static_cast<int>(threads_.size());
        threads_.emplace_back([this, index] { work(index); });
      }
      job_ = job;
      data_ = data;
      count_ = count;
      done_count_.store(0, std::memory_order_relaxed);
      wanted_ = threads - 1;
      generation = ++generation_;
      next_.store(generation << 32, std::memory_order_release);
    }
    wake_.notify_all();
    claim(generation, job, data, count);
    if (done_count_.load(std::memory_order_acquire) == count) return;
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return done_count_.load(std::memory_order_acquire) == count; });
  }

 private:
  // Runs jobs of flush `generation` (whose parameters the caller read under the
  // mutex) until none is left.
  void claim(std::uint64_t generation, void (*job)(void*, int), void* data, int count) {
    std::uint64_t word = next_.load(std::memory_order_acquire);
    for (;;) {
      if ((word >> 32) != generation || static_cast<int>(word & 0xFFFFFFFFu) >= count) return;
      if (!next_.compare_exchange_weak(word, word + 1, std::memory_order_acq_rel)) continue;
      job(data, static_cast<int>(word & 0xFFFFFFFFu));
      if (done_count_.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
        std::lock_guard lock(mutex_);
        done_.notify_one();
      }
      word = next_.load(std::memory_order_acquire);
    }
  }

  void work(int index) {
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || (generation_ != seen && index < wanted_); });
      if (stop_) return;
      seen = generation_;
      void (*job)(void*, int) = job_;
      void* data = data_;
      const int count = count_;
      lock.unlock();
      claim(seen, job, data, count);
      lock.lock();
    }
  }

  std::mutex run_mutex_;  // one flush at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  bool stop_ = false;
  std::uint64_t generation_ = 0;
  int wanted_ = 0;
  // The current flush, written and read under mutex_.
  void (*job_)(void*, int) = nullptr;
  void* data_ = nullptr;
  int count_ = 0;
  std::atomic<std::uint64_t> next_{0};
  std::atomic<int> done_count_{0};
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

int default_thread_count() {
  const int set = g_default_threads.load(std::memory_order_relaxed);
  return set > 0 ? set : environment_threads();
}

void set_default_thread_count(int threads) {
  g_default_threads.store(threads > 0 ? std::min(threads, kMaxThreads) : 0, std::memory_order_relaxed);
}

void run_parallel(int threads, int count, void (*job)(void*, int), void* data) {
  if (count <= 0) return;
  pool().run(threads, count, job, data);
}

}  // namespace mgl::backend
