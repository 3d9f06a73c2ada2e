#pragma once
// Counts heap allocations of the whole process (operator new is replaced in
// AllocationCounter.cpp), so a benchmark can report allocations per transition.
#include <atomic>
#include <cstdint>

namespace scc::bench {

std::uint64_t allocationCount();

}  // namespace scc::bench
