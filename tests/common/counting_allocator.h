// Counting of heap allocations for tests that prove a hot path allocation-free. Link
// tests/common/counting_allocator.cpp into the test executable (it replaces the global
// operator new and delete, so it must be that executable's only replacement).
#pragma once

namespace viscon::testing {

/// Starts counting calls of the global operator new (every form), from any thread.
void startCountingAllocations();
/// Stops counting and returns the number of calls since startCountingAllocations().
long stopCountingAllocations();

/// The number of allocations made by one call of `f`, after one uncounted warm-up call.
template <class F>
long countAllocations(F&& f) {
  f();
  startCountingAllocations();
  f();
  return stopCountingAllocations();
}

}  // namespace viscon::testing
