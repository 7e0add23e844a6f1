// SuiteSparse_config's allocation functions, 64-byte aligned, and OpenBLAS at
// one thread (reproducible.hpp says why).
#include "reproducible.hpp"

#include <SuiteSparse_config.h>

#include <dlfcn.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>

namespace tvsolve::suitesparse {
namespace {

constexpr std::size_t kAlignment = 64;  // a cache line; covers AVX-512 kernels too

bool aligned(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % kAlignment == 0; }

void* aligned_malloc(std::size_t size) {
  void* p = nullptr;
  // posix_memalign's blocks are released by plain free(), which free_func stays.
  return posix_memalign(&p, kAlignment, size == 0 ? 1 : size) == 0 ? p : nullptr;
}

void* aligned_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > std::numeric_limits<std::size_t>::max() / size) return nullptr;
  void* p = aligned_malloc(count * size);
  if (p) std::memset(p, 0, count * size);
  return p;
}

// realloc keeps the contents but not the alignment: a block that lands off a
// multiple of 64 is copied once more into an aligned one.
void* aligned_realloc(void* old, std::size_t size) {
  void* p = std::realloc(old, size == 0 ? 1 : size);
  if (!p || aligned(p)) return p;
  void* moved = aligned_malloc(size);
  if (!moved) return p;  // unaligned but correct: `old` is gone, so p must be returned
  std::memcpy(moved, p, size);
  std::free(p);
  return moved;
}

bool installed = false;

}  // namespace

void align_suitesparse_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config_struct& c = SuiteSparse_config;
    // Only over the defaults: a host program's own allocator (MATLAB's, say) is its choice.
    using Malloc = void* (*)(std::size_t);
    using Calloc = void* (*)(std::size_t, std::size_t);
    using Realloc = void* (*)(void*, std::size_t);
    using Free = void (*)(void*);
    if (c.malloc_func != static_cast<Malloc>(std::malloc) ||
        c.calloc_func != static_cast<Calloc>(std::calloc) ||
        c.realloc_func != static_cast<Realloc>(std::realloc) ||
        c.free_func != static_cast<Free>(std::free))
      return;
    c.malloc_func = aligned_malloc;
    c.calloc_func = aligned_calloc;
    c.realloc_func = aligned_realloc;
    installed = true;
  });
}

bool suitesparse_memory_aligned() {
  align_suitesparse_memory();
  return installed;
}

void make_suitesparse_reproducible() {
  align_suitesparse_memory();
  static std::once_flag once;
  std::call_once(once, [] {
    // Looked up, not linked: the BLAS is whichever libblas.so.3 the system chose.
    using SetThreads = void (*)(int);
    if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))
      reinterpret_cast<SetThreads>(f)(1);
  });
}

}  // namespace tvsolve::suitesparse
