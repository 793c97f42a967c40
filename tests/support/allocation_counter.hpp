#pragma once
// Counts calls of the global operator new while counting is on (test programs that link
// support/allocation_counter.cpp replace the global operator new and delete).

namespace wearplace::testing {

void start_counting_allocations();
// stops counting and returns the number of allocations since start
long stop_counting_allocations();

}  // namespace wearplace::testing
