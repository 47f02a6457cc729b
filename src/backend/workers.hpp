// The worker threads that rasterize tiles. One pool serves every context of the
// process: a flush hands it a number of independent jobs (tiles) and the number of
// threads it may use, the calling thread included, and returns once every job is done.
// Which thread runs which job is left to chance; callers make jobs independent so the
// result does not depend on it.
#pragma once

namespace mgl::backend {

// The thread count a context starts with: MINIGL_THREADS if set to a positive number,
// else the number of cores; the process default set through the context API wins over
// both.
int default_thread_count();
void set_default_thread_count(int threads);  // threads <= 0: back to the environment/cores

// Runs job(data, i) for every i in [0, count) on up to `threads` threads (1 = only the
// calling thread). Calls from several threads at once are served one after another.
void run_parallel(int threads, int count, void (*job)(void* data, int index), void* data);

}  // namespace mgl::backend
