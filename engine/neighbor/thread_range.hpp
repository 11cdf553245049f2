// The OpenMP work split of every particle and pair loop, written once: thread t of nt takes the
// contiguous share [n t / nt, n (t + 1) / nt) of n items. Contiguous shares keep each thread's
// writes together and make the split, and so every per-thread partial sum, depend only on n and
// the thread count.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <vector>

#include <omp.h>

namespace mdsph {

struct IndexRange {
  std::size_t begin, end;
};

inline IndexRange thread_range(std::size_t n, int t, int nt) {
  return {n * t / nt, n * (t + 1) / nt};
}

// An exception may not leave an OpenMP region (the runtime would call std::terminate): each
// thread's body runs under capture(), and the first exception is rethrown after the region
// (a std::bad_alloc in a list build becomes the out-of-memory exit status, not a crash).
class ThreadExceptions {
 public:
  template <class Fn>
  void capture(Fn&& fn) noexcept {
    try {
      fn();
    } catch (...) {
#pragma omp critical(mdsph_thread_exceptions)
      if (!first_) first_ = std::current_exception();
    }
  }
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::exception_ptr first_;
};

// body(t, begin, end) once on each of `threads` OpenMP threads, with the thread's share of n.
template <class Body>
void parallel_ranges(std::size_t n, int threads, Body&& body) {
  ThreadExceptions errors;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const IndexRange r = thread_range(n, t, omp_get_num_threads());
    errors.capture([&] { body(t, r.begin, r.end); });
  }
  errors.rethrow();
}

// The same over the rows of a pair list (row i holds entries row[i] .. row[i + 1]): each thread
// gets a contiguous range of rows holding about 1/threads of the entries, so a list whose rows
// differ in length (atoms among SPH particles whose SPH pairs are left out) is shared evenly.
// The split depends only on the row offsets and the thread count.
template <class Body>
void parallel_row_ranges(const std::size_t* row, std::size_t n, int threads, Body&& body) {
  ThreadExceptions errors;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::size_t total = row[n] - row[0];
    auto boundary = [&](int k) -> std::size_t {
      if (k == 0) return 0;
      if (k == nt) return n;
      const std::size_t target = row[0] + total * std::size_t(k) / std::size_t(nt);
      return std::size_t(std::lower_bound(row, row + n, target) - row);
    };
    errors.capture([&] { body(t, boundary(t), boundary(t + 1)); });
  }
  errors.rethrow();
}

// body(i) for every i < n: a loop over particles, each thread its contiguous share.
template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body) {
  parallel_ranges(n, threads, [&](int, std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) body(i);
  });
}
template <class Body>
void parallel_for(std::size_t n, Body&& body) {
  parallel_for(n, omp_get_max_threads(), body);
}

// combine(term(0), term(1), ...) over i < n in a fixed order: each thread combines its share in
// index order, the shares are combined in thread order. The same result run to run (an OpenMP
// reduction combines in the order the threads finish); it depends on the thread count only.
template <class T, class Term, class Combine>
T parallel_reduce(std::size_t n, int threads, T zero, Term&& term, Combine&& combine) {
  threads = std::max(threads, 1);
  constexpr int kStack = 64;
  T stack[kStack];
  std::vector<T> heap;
  T* part = stack;
  if (threads > kStack) {
    heap.assign(std::size_t(threads), zero);
    part = heap.data();
  }
  for (int t = 0; t < std::min(threads, kStack); ++t) part[t] = zero;
  int used = 1;
  parallel_ranges(n, threads, [&](int t, std::size_t i0, std::size_t i1) {
    T acc = zero;
    for (std::size_t i = i0; i < i1; ++i) acc = combine(acc, term(i));
    part[t] = acc;
    if (t == 0) used = omp_get_num_threads();
  });
  T total = part[0];
  for (int t = 1; t < used; ++t) total = combine(total, part[t]);
  return total;
}

template <class T, class Term>
T parallel_sum(std::size_t n, int threads, T zero, Term&& term) {
  return parallel_reduce(n, threads, zero, term, [](const T& a, const T& b) -> T { return a + b; });
}
template <class T, class Term>
T parallel_sum(std::size_t n, T zero, Term&& term) {
  return parallel_sum(n, omp_get_max_threads(), zero, term);
}

}  // namespace mdsph
