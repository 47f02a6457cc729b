// Occlusion query objects (GL 1.5 § 4.1.7, table 6.37): names, the one active
// GL_SAMPLES_PASSED query, and each object's counter.
//
// The counter is what the back end adds to: a draw binned while a query is active
// carries the address of the query's counter in its RasterState, and the walks add
// the fragments that passed every test of § 4.1 (one atomic add per primitive and tile;
// integer sums, so the total is the same whatever the order or the thread count). The
// counter lives on the heap beside its object and is only freed, or reset by a new
// glBeginQuery, after the draws that may still add to it have run (api/queries.cpp).
#pragma once

#include <GL/gl.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>

namespace mgl {

struct QueryObject {
  std::unique_ptr<std::atomic<std::uint64_t>> samples = std::make_unique<std::atomic<std::uint64_t>>(0);
  bool ever_bound = false;  // by glBeginQuery: only then is the name a query (glIsQuery)
  bool active = false;
  bool pending = false;  // ended with draws that may not have run yet
};

struct QueryState {
  std::map<GLuint, QueryObject> objects;
  GLuint max_name = 0;       // names are handed out after the highest ever used, as Mesa's
  GLuint samples_passed = 0; // the active GL_SAMPLES_PASSED query, 0 for none
  // The active query's counter, for the RasterState of the draws made meanwhile.
  std::atomic<std::uint64_t>* counter = nullptr;
};

}  // namespace mgl
