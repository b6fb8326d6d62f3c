// A counting replacement of every global operator new/delete, for tests that check code does not
// allocate. Include it in exactly ONE translation unit of a test executable (replacements are
// program-wide), then read stuntman::test::allocationCount() before and after the code under test.
//
// Every form is replaced — plain, array, aligned, nothrow — so that each allocation and its
// release go through the same malloc/free pair (AddressSanitizer checks the pairing: a nothrow
// new left to the runtime but freed here would be an alloc-dealloc mismatch).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

// GCC's pairing analysis does not see that these replacements are a matched malloc/free pair.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace stuntman::test {
inline std::atomic<long> gAllocations{0};
inline long allocationCount() { return gAllocations.load(std::memory_order_relaxed); }
}  // namespace stuntman::test

void* operator new(std::size_t size) {
  stuntman::test::gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  stuntman::test::gAllocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
