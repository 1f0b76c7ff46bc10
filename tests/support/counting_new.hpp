// Replaces the global operator new of the one test binary that includes this header with one
// that counts calls, so that a test can assert that a code path allocates nothing. Include it
// in exactly one source file of a binary.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

// GCC 12 reports the free() of a replaced operator delete as mismatched with the replaced
// operator new once both are inlined into one caller; the pair is matched (malloc/free).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace rcmsim::test {
/// Calls of the global operator new (and new[]) so far.
inline std::atomic<long> g_allocations{0};
}  // namespace rcmsim::test

void* operator new(std::size_t n) {
  rcmsim::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
