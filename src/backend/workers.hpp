// The worker threads that rasterize tiles. One pool serves every context of the
// process: a flush hands it a number of independent jobs (tiles) and the number of
// threads it may use, the calling thread included, and returns once every job is done.
// Which thread runs which job is left to chance; callers make jobs independent so the
// result does not depend on it.
#pragma once

#include <cstdint>

namespace mgl::backend {

// The thread count a context starts with: MINIGL_THREADS if set to a positive number,
// else the number of cores; the process default set through the context API wins over
// both.
int default_thread_count();
void set_default_thread_count(int threads);  // threads <= 0: back to the environment/cores

// Runs job(data, i) for every i in [0, count) on up to `threads` threads (1 = only the
// calling thread). Calls from several threads at once are served one after another.
void run_parallel(int threads, int count, void (*job)(void* data, int index), void* data);

// The same without waiting: the jobs run on up to threads - 1 worker threads while the
// caller goes on (with threads == 1 they run before the call returns). The caller must
// call wait_parallel(ticket) before it touches what the jobs touch; the wait runs the
// jobs not yet taken on the calling thread. Starting any later work completes this one.
std::uint64_t start_parallel(int threads, int count, void (*job)(void* data, int index), void* data);
void wait_parallel(std::uint64_t ticket);

}  // namespace mgl::backend
