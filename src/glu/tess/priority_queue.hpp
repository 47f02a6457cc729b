// The sweep's event queue, as libtess builds it: the contour vertices are sorted once
// into an array (libtess's randomized quicksort, with its fixed seed, so that
// vertices at equal positions come out in libtess's order: that order decides the
// combine callback's arguments), and vertices created later by intersections go into
// a binary heap. Extraction takes the smaller of the two minima, the heap's on a tie.
#pragma once

#include "mesh.hpp"

#include <vector>

namespace mgl::glu::tess {

class VertexHeap {
 public:
  VertexHeap();
  void init();  // heapify what was inserted before
  long insert(Vertex* v);
  Vertex* extract_min();
  Vertex* minimum() const { return handles_[nodes_[1]].key; }
  bool empty() const { return size_ == 0; }
  void remove(long handle);

 private:
  struct Handle {
    Vertex* key;
    long node;
  };
  void float_down(long curr);
  void float_up(long curr);
  long size_ = 0, max_ = 32;  // before the vectors, which are sized from max_
  std::vector<long> nodes_;    // heap position -> handle
  std::vector<Handle> handles_;
  long free_list_ = 0;
  bool initialized_ = false;
};

class EventQueue {
 public:
  // Before init(): appended to the array to sort; returns a negative handle.
  // After: into the heap.
  long insert(Vertex* v);
  void init();
  Vertex* extract_min();
  Vertex* minimum() const;
  void remove(long handle);

 private:
  VertexHeap heap_;
  std::vector<Vertex*> keys_;    // the sorted part's keys; removed ones are null
  std::vector<Vertex**> order_;  // pointers into keys_, sorted by decreasing key
  long size_ = 0;
  bool initialized_ = false;
};

}  // namespace mgl::glu::tess
