#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

// The replacements pair malloc with free; GCC cannot see that once they are inlined, hence the pragma.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace autotelic::testing_support {

long allocations() { return g_allocations; }

}  // namespace autotelic::testing_support
