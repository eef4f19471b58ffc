#pragma once
// Counts heap allocations, to prove that real-time paths never allocate. Linking
// allocation_counter.cpp into a test executable replaces the global operator new with
// one that counts while counting is on; use it in an executable of its own.
namespace exo::test {

void countAllocations(bool on) noexcept;
void resetAllocationCount() noexcept;
long allocationCount() noexcept;

}  // namespace exo::test
