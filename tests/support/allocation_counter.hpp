#pragma once
// Counts heap allocations made by this thread while an AllocationCounter is alive (and not
// paused): calls of the global operator new (count()) and, separately, of the C allocator
// (malloc, calloc, realloc, posix_memalign, aligned_alloc, memalign; malloc_count()), which is
// what Eigen's dynamic matrices use. The replacement functions live in allocation_counter.cpp and
// count nothing otherwise, so they are harmless to every other test of the binary.
namespace cmpc::test {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// operator new calls since construction.
  long count() const;
  /// C allocator calls since construction (operator new's own malloc included); always 0 when
  /// counts_malloc() is false.
  long malloc_count() const;
  /// False under AddressSanitizer: its runtime owns malloc and friends (a second definition in
  /// the test binary would bypass its checks), so the C allocator is not wrapped there.
  static bool counts_malloc();
  /// Stop and resume counting (e.g. around the simulator's own work in a loop).
  void pause();
  void resume();
};

}  // namespace cmpc::test
