// Counts heap allocations for tests/test_allocations.cpp: replaces the C
// allocator (Eigen allocates with malloc) and the C++ operator new/delete
// family in the allocation-test executable only, and counts the calls made
// by the counting thread while counting is on. The real work is glibc's
// (__libc_malloc and friends), so nothing else changes.
//
// To find an allocation, run the failing case under a debugger with
// TVSOLVE_ALLOCATION_TRAP=1: the first counted allocation raises SIGTRAP (a
// run that stops early, formatting its reason, traps there too).
#include "test_allocations_counter.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstddef>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}

namespace {

// Thread-local: a test counts its own thread, not Catch2's or a pool's.
thread_local bool counting = false;
thread_local long allocations = 0;
thread_local long deallocations = 0;
thread_local bool trap = false;

void* counted(void* pointer) {
  if (counting) {
    ++allocations;
    if (trap) std::raise(SIGTRAP);
  }
  return pointer;
}

void released(void* pointer) {
  if (counting && pointer != nullptr) ++deallocations;
  __libc_free(pointer);
}

void* new_or_throw(std::size_t size, std::size_t alignment) {
  void* p = alignment == 0 ? __libc_malloc(size == 0 ? 1 : size)
                           : __libc_memalign(alignment, size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return counted(p);
}

}  // namespace

namespace allocation_counter {

void start() {
  allocations = 0;
  deallocations = 0;
  trap = std::getenv("TVSOLVE_ALLOCATION_TRAP") != nullptr;
  counting = true;
}

Counts stop() {
  counting = false;
  return Counts{allocations, deallocations};
}

Counts peek() { return Counts{allocations, deallocations}; }

}  // namespace allocation_counter

extern "C" {

void* malloc(std::size_t size) { return counted(__libc_malloc(size)); }
void* calloc(std::size_t count, std::size_t size) { return counted(__libc_calloc(count, size)); }
void* realloc(void* pointer, std::size_t size) { return counted(__libc_realloc(pointer, size)); }
void free(void* pointer) { released(pointer); }
void* memalign(std::size_t alignment, std::size_t size) {
  return counted(__libc_memalign(alignment, size));
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  return counted(__libc_memalign(alignment, size));
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = counted(p);
  return 0;
}

}  // extern "C"

void* operator new(std::size_t size) { return new_or_throw(size, 0); }
void* operator new[](std::size_t size) { return new_or_throw(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) {
  return new_or_throw(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return new_or_throw(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted(__libc_malloc(size == 0 ? 1 : size));
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted(__libc_malloc(size == 0 ? 1 : size));
}
void operator delete(void* p) noexcept { released(p); }
void operator delete[](void* p) noexcept { released(p); }
void operator delete(void* p, std::size_t) noexcept { released(p); }
void operator delete[](void* p, std::size_t) noexcept { released(p); }
void operator delete(void* p, std::align_val_t) noexcept { released(p); }
void operator delete[](void* p, std::align_val_t) noexcept { released(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { released(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { released(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { released(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { released(p); }
