// SPDX-License-Identifier: MIT
// parallel.hpp: parallelFor, a loop of a time step spread over OpenMP threads, and the thread
// count it uses. Each index writes only outputs of its own, so results do not depend on the
// number of threads.
#pragma once

#include <omp.h>

#include <cstddef>
#include <exception>

#include "core/errors.hpp"

namespace capnmm {

/// Threads a parallelFor uses: OpenMP's (OMP_NUM_THREADS, else the cores), or setThreads's.
inline int threads() { return omp_get_max_threads(); }

/// Sets the threads of later parallel loops; throws InputError naming `threads` if n < 1.
inline void setThreads(int n) {
  if (n < 1) throw inputError("threads: must be an integer >= 1 (got ", n, ")");
  omp_set_num_threads(n);
}

/// Calls fn(i) for every i in [0, n), on several threads when n >= minimum (fewer items are not
/// worth waking them). fn(i) must write only its own outputs. If calls throw, the exception of
/// the lowest index is rethrown after the loop.
template <class Fn>
void parallelFor(std::size_t n, Fn&& fn, std::size_t minimum = 16) {
  std::exception_ptr error;
  std::ptrdiff_t errorIndex = -1;
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(dynamic, 4) if (n >= minimum)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    try {
      fn(static_cast<std::size_t>(i));
    } catch (...) {
#pragma omp critical(capnmm_parallel_for_error)
      if (errorIndex < 0 || i < errorIndex) error = std::current_exception(), errorIndex = i;
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace capnmm
