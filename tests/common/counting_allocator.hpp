#pragma once
// The one counting allocator of the tests (counting_allocator.cpp replaces
// the global operator new of every test binary). It counts C++ heap
// allocations only: ODE's dAlloc and MuJoCo's mju_malloc go to C malloc and
// are not seen.
namespace quadevo::test {

// C++ heap allocations made by this process so far.
long heap_allocations();

// Allocations made since construction, e.g. around a control loop.
class AllocationCounter {
 public:
  AllocationCounter() : start_(heap_allocations()) {}
  long count() const { return heap_allocations() - start_; }

 private:
  long start_;
};

}  // namespace quadevo::test
