// Functions whose arithmetic calls fma (or floor) get a second clone for CPUs with FMA
// (and so AVX), chosen at load time: built for the baseline x86-64 every fma is a call
// into libm through the PLT. Both clones compute the same bits, since fma, floor, sqrt
// and division are exactly rounded either way.
#pragma once

// Not under ThreadSanitizer: the loader runs the clones' ifunc resolvers before TSan's
// runtime is up, and the instrumented resolver crashes (tools/setup.sh reliability).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define MGL_FMA_CLONES __attribute__((target_clones("fma", "default")))
#else
#define MGL_FMA_CLONES
#endif
