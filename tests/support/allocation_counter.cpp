#include "allocation_counter.hpp"

// The replacement operator delete frees what the replacement operator new mallocs; GCC 12 does
// not see through the replacement and warns at inlined call sites.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <cstdlib>
#include <new>

namespace {
thread_local bool g_count_allocations = false;
thread_local long g_allocations = 0;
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

namespace cmpc::test {

AllocationCounter::AllocationCounter() {
  g_allocations = 0;
  g_count_allocations = true;
}
AllocationCounter::~AllocationCounter() { g_count_allocations = false; }
long AllocationCounter::count() const { return g_allocations; }
void AllocationCounter::pause() { g_count_allocations = false; }
void AllocationCounter::resume() { g_count_allocations = true; }

}  // namespace cmpc::test
