// Counts heap allocations made by this process between start_counting() and
// stop_counting(): malloc, calloc, realloc, the aligned allocators and every form of
// operator new are interposed (support/allocation_counter.cpp, linked into the test
// executable, forwards to glibc's __libc_* functions). The call stacks of the first few
// allocations are kept so that a failure says where they came from.
#pragma once

#include <string>

namespace bikedyn::test {

struct AllocationCounts {
  long malloc = 0;   // malloc, calloc, realloc, memalign, posix_memalign, aligned_alloc, valloc
  long new_ = 0;     // operator new, new[] (all forms)
  long free = 0;     // free, operator delete (all forms), of non-null pointers
  long allocations() const { return malloc + new_; }
};

void start_counting();
AllocationCounts stop_counting();
// The recorded call stacks of the allocations of the last counted section, symbolised.
std::string allocation_sites();

// Counts allocations during `f()`.
template <class F>
AllocationCounts count_allocations(F&& f) {
  start_counting();
  f();
  return stop_counting();
}

}  // namespace bikedyn::test
