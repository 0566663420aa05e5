#include "allocation_counter.hpp"

// The replacement operator delete frees what the replacement operator new mallocs; GCC 12 does
// not see through the replacement and warns at inlined call sites.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define CMPC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CMPC_TEST_ASAN 1
#endif
#endif

namespace {
thread_local bool g_count_allocations = false;
thread_local long g_allocations = 0;
thread_local long g_mallocs = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_count_allocations) ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#ifndef CMPC_TEST_ASAN
// The C allocator, wrapped: the executable's definitions interpose on glibc's for the whole
// process (shared libraries included) and forward to glibc's own entry points (__libc_*), so the
// heap is the same one. free needs no wrapper: __libc_* memory is glibc's.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  if (g_count_allocations) ++g_mallocs;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  if (g_count_allocations) ++g_mallocs;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  if (g_count_allocations) ++g_mallocs;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  if (g_count_allocations) ++g_mallocs;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  if (g_count_allocations) ++g_mallocs;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return 22;  // EINVAL
  if (g_count_allocations) ++g_mallocs;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}
#endif

namespace cmpc::test {

AllocationCounter::AllocationCounter() {
  g_allocations = 0;
  g_mallocs = 0;
  g_count_allocations = true;
}
AllocationCounter::~AllocationCounter() { g_count_allocations = false; }
long AllocationCounter::count() const { return g_allocations; }
long AllocationCounter::malloc_count() const { return g_mallocs; }
bool AllocationCounter::counts_malloc() {
#ifdef CMPC_TEST_ASAN
  return false;
#else
  return true;
#endif
}
void AllocationCounter::pause() { g_count_allocations = false; }
void AllocationCounter::resume() { g_count_allocations = true; }

}  // namespace cmpc::test
