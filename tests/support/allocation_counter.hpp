#pragma once
// Counts heap allocations (global operator new) made by this thread while an AllocationCounter
// is alive; the replacement operators live in allocation_counter.cpp and count nothing
// otherwise, so they are harmless to every other test of the binary.
namespace cmpc::test {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Allocations since construction.
  long count() const;
  /// Stop and resume counting (e.g. around the simulator's own work in a loop).
  void pause();
  void resume();
};

}  // namespace cmpc::test
