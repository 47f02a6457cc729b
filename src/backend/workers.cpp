#include "backend/workers.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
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

// Workers sleep on a condition variable between flushes; a flush publishes its job
// under the mutex with a new generation number, and each worker it wants claims jobs
// through one atomic counter until none is left.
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
    {
      std::lock_guard lock(mutex_);
      while (static_cast<int>(threads_.size()) < threads - 1) {
        const int index = static_cast<int>(threads_.size());
        threads_.emplace_back([this, index] { work(index); });
      }
      job_ = job;
      data_ = data;
      count_ = count;
      next_.store(0, std::memory_order_relaxed);
      wanted_ = threads - 1;
      busy_ = threads - 1;
      ++generation_;
    }
    wake_.notify_all();
    claim();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
  }

 private:
  void claim() {
    for (int i = next_.fetch_add(1, std::memory_order_relaxed); i < count_;
         i = next_.fetch_add(1, std::memory_order_relaxed))
      job_(data_, i);
  }

  void work(int index) {
    unsigned long seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || (generation_ != seen && index < wanted_); });
      if (stop_) return;
      seen = generation_;
      lock.unlock();
      claim();
      lock.lock();
      if (--busy_ == 0) done_.notify_one();
    }
  }

  std::mutex run_mutex_;  // one flush at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  bool stop_ = false;
  unsigned long generation_ = 0;
  int wanted_ = 0, busy_ = 0;
  void (*job_)(void*, int) = nullptr;
  void* data_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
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
