// Asking the cache for data a loop will read a few iterations later: the
// contact passes take pairs in an order the hardware prefetcher cannot
// follow (each pair's slot, history and world shapes lie apart in memory).
#pragma once
#include <cstddef>

namespace ice {

// Requests every cache line of [p, p + bytes) (a hint: no effect on results).
// On x86-64 as volatile assembly: GCC's interprocedural analysis finds a
// function that only calls __builtin_prefetch free of side effects and
// deletes its calls (the contact passes' look-ahead lost every prefetch).
inline void prefetch_bytes(const void* p, std::size_t bytes) {
  const char* c = static_cast<const char*>(p);
  for (std::size_t offset = 0; offset < bytes; offset += 64) {
#if defined(__x86_64__)
    asm volatile("prefetcht0 %0" : : "m"(*(c + offset)));
#else
    __builtin_prefetch(c + offset);
#endif
  }
}

}  // namespace ice
