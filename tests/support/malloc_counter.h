#pragma once
// Counts heap allocations at the malloc level for a whole test executable. Eigen allocates with
// malloc, not operator new, so replacing operator new would miss it: these definitions interpose
// glibc's (Linux/glibc only) and forward to its __libc_* entry points. Include this header in
// exactly ONE source file of a test executable of its own.
#include <atomic>
#include <cstddef>

namespace standoff::test {
inline std::atomic<long> g_allocations{0};
// Allocations so far, in this process.
inline long allocationCount() { return g_allocations.load(); }
}  // namespace standoff::test

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  ++standoff::test::g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++standoff::test::g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++standoff::test::g_allocations;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++standoff::test::g_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++standoff::test::g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++standoff::test::g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}
