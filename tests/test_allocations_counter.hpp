// The heap-allocation counter of the allocation-test executable
// (test_allocations_counter.cpp replaces malloc and operator new there).
#pragma once

namespace allocation_counter {

struct Counts {
  long allocations = 0;    // malloc, calloc, realloc, the aligned forms, operator new
  long deallocations = 0;  // free, operator delete
};

// Counts the calling thread's allocations from now on, from zero.
void start();
// Stops counting and returns what was counted since start().
Counts stop();
// What was counted so far, without stopping (allocates nothing).
Counts peek();

}  // namespace allocation_counter
