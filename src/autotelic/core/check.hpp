#pragma once
// Invariant checks. AUTOTELIC_ASSERT guards an invariant and is on in debug builds only;
// bad user input never reaches an assert: it is reported as an error value (see experiment/config.hpp).

#include <cstdio>
#include <cstdlib>

#ifndef NDEBUG
#define AUTOTELIC_ASSERT(cond)                                                          \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (0)
#else
#define AUTOTELIC_ASSERT(cond) ((void)0)
#endif
