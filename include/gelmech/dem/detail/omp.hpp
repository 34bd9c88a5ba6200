// OpenMP helpers: pragmas that vanish without -fopenmp (no -Wunknown-pragmas noise), thread queries.
#pragma once

#if defined(_OPENMP)
#include <omp.h>
#define GELMECH_OMP(x) _Pragma(#x)
#else
#define GELMECH_OMP(x)
#endif

namespace gelmech::dem::detail {

inline int max_threads() noexcept {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

inline int thread_id() noexcept {
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}

inline int num_threads() noexcept {
#if defined(_OPENMP)
  return omp_get_num_threads();
#else
  return 1;
#endif
}

}  // namespace gelmech::dem::detail
