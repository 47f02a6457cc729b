#include "backend/workers.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace mgl::backend {

namespace {

constexpr int kMaxThreads = 64;

// How long a thread that waits for work (a worker for the next job, a caller for the
// last tasks of its job) polls before it sleeps on a condition variable. Waking a
// sleeping thread costs tens of microseconds in a VM (a futex, the scheduler, an
// interrupt), and the next set of bins usually arrives sooner than that.
constexpr auto kSpin = std::chrono::microseconds(100);

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// Polls done() for up to kSpin; returns whether it became true.
template <class Done>
bool spin_until(Done&& done) {
  const auto deadline = std::chrono::steady_clock::now() + kSpin;
  for (;;) {
    for (int i = 0; i < 16; ++i) {
      if (done()) return true;
      relax();
    }
    if (std::chrono::steady_clock::now() >= deadline) return done();
    // On a loaded machine the poller gives way to whatever else can run, the
    // application's thread of this process among them.
    std::this_thread::yield();
  }
}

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

// Workers sleep on a condition variable between jobs. A job (a count of independent
// tasks) is published under the mutex and wakes them; tasks are claimed through one
// atomic word holding the job's generation (high half) and the next task index (low
// half), so a worker that wakes late, after its job has ended, can never claim a task of
// a later job. There is one job at a time: publishing the next one first completes the
// previous one, claiming its remaining tasks on the publishing thread. Whoever waits
// for a job claims its remaining tasks too and then waits only for tasks still running,
// not for workers that have not woken yet (on a loaded machine that may take
// milliseconds). Waiting threads poll for a while before they sleep (kSpin), and
// notifications are only sent when someone sleeps.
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

  // Publishes a job for `workers` worker threads and returns its ticket at once.
  std::uint64_t start(int workers, int count, void (*job)(void*, int), void* data) {
    std::lock_guard serial(start_mutex_);
    wait(current());
    std::uint64_t generation;
    {
      std::lock_guard lock(mutex_);
      while (static_cast<int>(threads_.size()) < workers) {
        const int index = static_cast<int>(threads_.size());
        threads_.emplace_back([this, index] { work(index); });
      }
      job_ = job;
      data_ = data;
      count_ = count;
      done_count_.store(0, std::memory_order_relaxed);
      wanted_ = workers;
      generation = ++generation_;
      next_.store(generation << 32, std::memory_order_release);
      published_.store(generation, std::memory_order_release);
      if (sleepers_ == 0) return generation;
    }
    wake_.notify_all();
    return generation;
  }

  // Returns once job `ticket` is complete, running its unclaimed tasks meanwhile.
  void wait(std::uint64_t ticket) {
    void (*job)(void*, int);
    void* data;
    int count;
    {
      std::lock_guard lock(mutex_);
      if (ticket == 0 || generation_ != ticket) return;  // none, or complete before a later start
      job = job_;
      data = data_;
      count = count_;
    }
    claim(ticket, job, data, count);
    // A count reached under a later generation is fine too: a job starts only once the
    // previous one is complete.
    if (spin_until([&] { return done_count_.load(std::memory_order_acquire) == count; })) return;
    std::unique_lock lock(mutex_);
    ++waiters_;
    done_.wait(lock, [&] { return generation_ != ticket || done_count_.load(std::memory_order_acquire) == count; });
    --waiters_;
  }

 private:
  std::uint64_t current() {
    std::lock_guard lock(mutex_);
    return generation_;
  }

  // Runs tasks of job `generation` (whose parameters the caller read under the mutex)
  // until none is left.
  void claim(std::uint64_t generation, void (*job)(void*, int), void* data, int count) {
    std::uint64_t word = next_.load(std::memory_order_acquire);
    for (;;) {
      if ((word >> 32) != generation || static_cast<int>(word & 0xFFFFFFFFu) >= count) return;
      if (!next_.compare_exchange_weak(word, word + 1, std::memory_order_acq_rel)) continue;
      job(data, static_cast<int>(word & 0xFFFFFFFFu));
      if (done_count_.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
        std::lock_guard lock(mutex_);
        if (waiters_ > 0) done_.notify_all();
      }
      word = next_.load(std::memory_order_acquire);
    }
  }

  void work(int index) {
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
      const auto ready = [&] { return stop_ || (generation_ != seen && index < wanted_); };
      if (!ready()) {
        lock.unlock();
        spin_until([&] { return published_.load(std::memory_order_acquire) != seen; });
        lock.lock();
        if (!ready()) {
          ++sleepers_;
          wake_.wait(lock, ready);
          --sleepers_;
        }
      }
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

  std::mutex start_mutex_;  // one start at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  bool stop_ = false;
  std::uint64_t generation_ = 0;  // of the current (or last) job; 0 before the first
  int wanted_ = 0;
  int sleepers_ = 0, waiters_ = 0;  // threads asleep on wake_ and on done_
  std::atomic<std::uint64_t> published_{0};  // generation_, for polling without the mutex
  // The current job, written and read under mutex_.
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
  threads = std::clamp(threads, 1, std::min(count, kMaxThreads));
  if (threads == 1) {
    for (int i = 0; i < count; ++i) job(data, i);
    return;
  }
  pool().wait(pool().start(threads - 1, count, job, data));
}

std::uint64_t start_parallel(int threads, int count, void (*job)(void*, int), void* data) {
  threads = std::clamp(threads, 1, kMaxThreads);
  if (count <= 0) return 0;
  if (threads == 1) {
    for (int i = 0; i < count; ++i) job(data, i);
    return 0;
  }
  return pool().start(std::min(threads - 1, count), count, job, data);
}

void wait_parallel(std::uint64_t ticket) {
  if (ticket != 0) pool().wait(ticket);
}

}  // namespace mgl::backend
