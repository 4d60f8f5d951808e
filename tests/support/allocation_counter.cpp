// Interposed allocation functions (glibc): definitions in the executable take precedence
// over libc's for every library the process loads, including SUNDIALS and libstdc++.
#include "allocation_counter.hpp"

#include <cxxabi.h>
#include <execinfo.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {

constexpr int kStacks = 8;
constexpr int kFrames = 32;

std::atomic<bool> g_counting{false};
std::atomic<long> g_malloc{0}, g_new{0}, g_free{0};
// Stacks of the first kStacks allocations while counting; filled without allocating.
void* g_stack[kStacks][kFrames];
int g_depth[kStacks];
std::atomic<int> g_recorded{0};
thread_local bool t_inside = false;  // backtrace() must not count itself

void note(std::atomic<long>& counter) {
  if (!g_counting.load(std::memory_order_relaxed) || t_inside) return;
  counter.fetch_add(1, std::memory_order_relaxed);
  const int slot = g_recorded.fetch_add(1);
  if (slot < kStacks) {
    t_inside = true;
    g_depth[slot] = backtrace(g_stack[slot], kFrames);
    t_inside = false;
  }
}

void note_free(void* p) {
  if (p && g_counting.load(std::memory_order_relaxed) && !t_inside) g_free.fetch_add(1, std::memory_order_relaxed);
}

void* aligned(std::size_t alignment, std::size_t n) {
  return __libc_memalign(alignment < sizeof(void*) ? sizeof(void*) : alignment, n);
}

// backtrace() loads libgcc's unwinder on first use, which allocates: do it before counting.
const bool g_warm = [] {
  void* frames[4];
  backtrace(frames, 4);
  return true;
}();

}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  note(g_malloc);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  note(g_malloc);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  note(g_malloc);
  return __libc_realloc(p, n);
}
void free(void* p) {
  note_free(p);
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t n) {
  note(g_malloc);
  return aligned(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note(g_malloc);
  return aligned(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note(g_malloc);
  void* p = aligned(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(std::size_t n) {
  note(g_malloc);
  return aligned(4096, n);
}
}

namespace {
void* new_impl(std::size_t n) {
  note(g_new);
  void* p = __libc_malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void* new_aligned(std::size_t n, std::align_val_t a) {
  note(g_new);
  void* p = aligned(static_cast<std::size_t>(a), n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void delete_impl(void* p) noexcept {
  note_free(p);
  __libc_free(p);
}
}  // namespace

void* operator new(std::size_t n) { return new_impl(n); }
void* operator new[](std::size_t n) { return new_impl(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note(g_new);
  return __libc_malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  note(g_new);
  return __libc_malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t a) { return new_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return new_aligned(n, a); }
void operator delete(void* p) noexcept { delete_impl(p); }
void operator delete[](void* p) noexcept { delete_impl(p); }
void operator delete(void* p, std::size_t) noexcept { delete_impl(p); }
void operator delete[](void* p, std::size_t) noexcept { delete_impl(p); }
void operator delete(void* p, std::align_val_t) noexcept { delete_impl(p); }
void operator delete[](void* p, std::align_val_t) noexcept { delete_impl(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { delete_impl(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { delete_impl(p); }

namespace bikedyn::test {

void start_counting() {
  (void)g_warm;
  g_malloc = 0;
  g_new = 0;
  g_free = 0;
  g_recorded = 0;
  g_counting = true;
}

AllocationCounts stop_counting() {
  g_counting = false;
  AllocationCounts c;
  c.malloc = g_malloc;
  c.new_ = g_new;
  c.free = g_free;
  return c;
}

std::string allocation_sites() {
  std::string out;
  const int n = std::min(g_recorded.load(), kStacks);
  for (int s = 0; s < n; ++s) {
    out += "allocation " + std::to_string(s + 1) + ":\n";
    char** names = backtrace_symbols(g_stack[s], g_depth[s]);
    for (int f = 1; f < g_depth[s] && names; ++f) {  // frame 0 is note()
      std::string line = names[f];
      // "binary(mangled+0x12) [0x...]": demangle the part between '(' and '+'.
      const auto open = line.find('('), plus = line.find('+', open == std::string::npos ? 0 : open);
      if (open != std::string::npos && plus != std::string::npos && plus > open + 1) {
        int status = 0;
        char* d = abi::__cxa_demangle(line.substr(open + 1, plus - open - 1).c_str(), nullptr, nullptr, &status);
        if (status == 0 && d) line = line.substr(0, open + 1) + d + line.substr(plus);
        std::free(d);
      }
      out += "    " + line + "\n";
    }
    std::free(names);
  }
  return out;
}

}  // namespace bikedyn::test
