#include "priority_queue.hpp"

#include "geom.hpp"

#include <utility>

namespace mgl::glu::tess {

VertexHeap::VertexHeap() : nodes_(max_ + 1, 0), handles_(max_ + 1, Handle{nullptr, 0}) {
  nodes_[1] = 1;  // so that minimum() of an empty heap is null
  handles_[1].key = nullptr;
}

void VertexHeap::float_down(long curr) {
  const long h_curr = nodes_[curr];
  for (;;) {
    long child = curr << 1;
    if (child < size_ && vert_leq(handles_[nodes_[child + 1]].key, handles_[nodes_[child]].key)) ++child;
    const long h_child = nodes_[child];
    if (child > size_ || vert_leq(handles_[h_curr].key, handles_[h_child].key)) {
      nodes_[curr] = h_curr;
      handles_[h_curr].node = curr;
      break;
    }
    nodes_[curr] = h_child;
    handles_[h_child].node = curr;
    curr = child;
  }
}

void VertexHeap::float_up(long curr) {
  const long h_curr = nodes_[curr];
  for (;;) {
    const long parent = curr >> 1;
    const long h_parent = nodes_[parent];
    if (parent == 0 || vert_leq(handles_[h_parent].key, handles_[h_curr].key)) {
      nodes_[curr] = h_curr;
      handles_[h_curr].node = curr;
      break;
    }
    nodes_[curr] = h_parent;
    handles_[h_parent].node = curr;
    curr = parent;
  }
}

void VertexHeap::init() {
  for (long i = size_; i >= 1; --i) float_down(i);
  initialized_ = true;
}

long VertexHeap::insert(Vertex* v) {
  const long curr = ++size_;
  if (curr * 2 > max_) {
    max_ <<= 1;
    nodes_.resize(static_cast<std::size_t>(max_ + 1), 0);
    handles_.resize(static_cast<std::size_t>(max_ + 1), Handle{nullptr, 0});
  }
  long handle;
  if (free_list_ == 0) {
    handle = curr;
  } else {
    handle = free_list_;
    free_list_ = handles_[handle].node;
  }
  nodes_[curr] = handle;
  handles_[handle].node = curr;
  handles_[handle].key = v;
  if (initialized_) float_up(curr);
  return handle;
}

Vertex* VertexHeap::extract_min() {
  const long h_min = nodes_[1];
  Vertex* min = handles_[h_min].key;
  if (size_ > 0) {
    nodes_[1] = nodes_[size_];
    handles_[nodes_[1]].node = 1;
    handles_[h_min].key = nullptr;
    handles_[h_min].node = free_list_;
    free_list_ = h_min;
    if (--size_ > 0) float_down(1);
  }
  return min;
}

void VertexHeap::remove(long h_curr) {
  const long curr = handles_[h_curr].node;
  nodes_[curr] = nodes_[size_];
  handles_[nodes_[curr]].node = curr;
  if (curr <= --size_) {
    if (curr <= 1 || vert_leq(handles_[nodes_[curr >> 1]].key, handles_[nodes_[curr]].key))
      float_down(curr);
    else
      float_up(curr);
  }
  handles_[h_curr].key = nullptr;
  handles_[h_curr].node = free_list_;
  free_list_ = h_curr;
}

long EventQueue::insert(Vertex* v) {
  if (initialized_) return heap_.insert(v);
  const long curr = size_++;
  keys_.push_back(v);
  return -(curr + 1);  // negative handles index the sorted array
}

void EventQueue::init() {
  order_.resize(static_cast<std::size_t>(size_));
  for (long i = 0; i < size_; ++i) order_[static_cast<std::size_t>(i)] = &keys_[static_cast<std::size_t>(i)];
  // Sorted into decreasing order by libtess's randomized quicksort (its seed, its
  // partition, insertion sort below 11 elements): ties keep libtess's order.
  auto gt = [](Vertex** a, Vertex* b) { return !vert_leq(*a, b); };
  auto lt = [](Vertex** a, Vertex* b) { return !vert_leq(b, *a); };
  struct Range {
    Vertex*** p;
    Vertex*** r;
  };
  Range stack[50];
  Range* top = stack;
  unsigned long seed = 2016473283;
  if (size_ > 0) {
    top->p = order_.data();
    top->r = order_.data() + size_ - 1;
    ++top;
  }
  while (--top >= stack) {
    Vertex*** p = top->p;
    Vertex*** r = top->r;
    while (r > p + 10) {
      seed = seed * 1539415821 + 1;
      Vertex*** i = p + seed % static_cast<unsigned long>(r - p + 1);
      Vertex** piv = *i;
      *i = *p;
      *p = piv;
      i = p - 1;
      Vertex*** j = r + 1;
      do {
        do ++i;
        while (gt(*i, *piv));
        do --j;
        while (lt(*j, *piv));
        std::swap(*i, *j);
      } while (i < j);
      std::swap(*i, *j);  // undo the last swap
      if (i - p < r - j) {
        top->p = j + 1;
        top->r = r;
        ++top;
        r = i - 1;
      } else {
        top->p = p;
        top->r = i - 1;
        ++top;
        p = j + 1;
      }
    }
    for (Vertex*** i = p + 1; i <= r; ++i) {
      Vertex** piv = *i;
      Vertex*** j = i;
      for (; j > p && lt(*(j - 1), *piv); --j) *j = *(j - 1);
      *j = piv;
    }
  }
  initialized_ = true;
  heap_.init();
}

Vertex* EventQueue::extract_min() {
  if (size_ == 0) return heap_.extract_min();
  Vertex* sort_min = *order_[static_cast<std::size_t>(size_ - 1)];
  if (!heap_.empty()) {
    Vertex* heap_min = heap_.minimum();
    if (vert_leq(heap_min, sort_min)) return heap_.extract_min();
  }
  do --size_;
  while (size_ > 0 && *order_[static_cast<std::size_t>(size_ - 1)] == nullptr);
  return sort_min;
}

Vertex* EventQueue::minimum() const {
  if (size_ == 0) return heap_.minimum();
  Vertex* sort_min = *order_[static_cast<std::size_t>(size_ - 1)];
  if (!heap_.empty()) {
    Vertex* heap_min = heap_.minimum();
    if (vert_leq(heap_min, sort_min)) return heap_min;
  }
  return sort_min;
}

void EventQueue::remove(long handle) {
  if (handle >= 0) return heap_.remove(handle);
  const long curr = -(handle + 1);
  keys_[static_cast<std::size_t>(curr)] = nullptr;
  while (size_ > 0 && *order_[static_cast<std::size_t>(size_ - 1)] == nullptr) --size_;
}

}  // namespace mgl::glu::tess
