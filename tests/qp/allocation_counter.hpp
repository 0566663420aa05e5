#pragma once
// Counts global operator new calls on this thread while an AllocationCounter is alive (the
// replacement operators are defined once for the test binary in qp_warm_start_alloc_test.cpp).
namespace cmpc::test {

void begin_counting_allocations();
long end_counting_allocations();  ///< allocations since begin_counting_allocations()

class AllocationCounter {
 public:
  AllocationCounter() { begin_counting_allocations(); }
  ~AllocationCounter() { end_counting_allocations(); }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;
};

}  // namespace cmpc::test
