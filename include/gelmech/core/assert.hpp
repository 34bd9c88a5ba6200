// GELMECH_ASSERT: invariant checks for hot, noexcept kernels. Active in debug builds (no NDEBUG) or when
// GELMECH_ENABLE_ASSERTS is defined; compiled out otherwise, so release kernels pay nothing.
#pragma once

#include <cstdio>
#include <cstdlib>

#if !defined(NDEBUG) || defined(GELMECH_ENABLE_ASSERTS)
#define GELMECH_ASSERT(cond)                                                                       \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      std::fprintf(stderr, "gelmech: assertion failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                                \
    }                                                                                              \
  } while (false)
#else
#define GELMECH_ASSERT(cond) ((void)0)
#endif
