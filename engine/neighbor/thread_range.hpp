// The OpenMP work split of every particle and pair loop, written once: thread t of nt takes the
// contiguous share [n t / nt, n (t + 1) / nt) of n items. Contiguous shares keep each thread's
// writes together and make the split, and so every per-thread partial sum, depend only on n and
// the thread count.
#pragma once

#include <cstddef>

#include <omp.h>

namespace mdsph {

struct IndexRange {
  std::size_t begin, end;
};

inline IndexRange thread_range(std::size_t n, int t, int nt) {
  return {n * t / nt, n * (t + 1) / nt};
}

// body(t, begin, end) once on each of `threads` OpenMP threads, with the thread's share of n.
template <class Body>
void parallel_ranges(std::size_t n, int threads, Body&& body) {
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const IndexRange r = thread_range(n, t, omp_get_num_threads());
    body(t, r.begin, r.end);
  }
}

}  // namespace mdsph
