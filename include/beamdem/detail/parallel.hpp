// beamdem/detail/parallel.hpp: OpenMP loops and reductions whose results do not depend
// on the number of threads (docs/design.md, "Performance shape").
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace beamdem::detail {

/// Number of items summed sequentially per chunk in ordered reductions: fixed, so the
/// rounding of a sum is the same for any thread count.
inline constexpr std::int64_t reduction_chunk = 2048;

/// Loops shorter than this run on the calling thread: forking a team costs more than the
/// work of a few thousand items (and small scenes are common in tests and calibration).
inline constexpr std::int64_t parallel_threshold = 4096;

/// body(k) for k in [0, n), statically scheduled over the threads; serial below
/// `threshold` items (lower it when one item is a batch of several).
template <class Body>
inline void parallel_for(std::int64_t n, Body&& body, std::int64_t threshold = parallel_threshold) {
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n >= threshold)
  for (std::int64_t k = 0; k < n; ++k) body(k);
#else
  (void)threshold;  // serial build (no -fopenmp, or beamdem::beamdem without beamdem::openmp)
  for (std::int64_t k = 0; k < n; ++k) body(k);
#endif
}

/// Sum of term(k) for k in [0, n): chunks of reduction_chunk items are summed in order,
/// in parallel, then the chunk sums in order; bit-identical for any thread count.
template <class T, class Term>
inline T ordered_sum(std::int64_t n, T zero, Term&& term) {
  const std::int64_t chunks = (n + reduction_chunk - 1) / reduction_chunk;
  std::vector<T> partial(static_cast<std::size_t>(chunks), zero);
  // forked on the item count, not the chunk count (which stays below the threshold up
  // to millions of items)
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
#endif
  for (std::int64_t c = 0; c < chunks; ++c) {
    T acc = zero;
    const std::int64_t end = std::min(n, (c + 1) * reduction_chunk);
    for (std::int64_t k = c * reduction_chunk; k < end; ++k) acc += term(k);
    partial[static_cast<std::size_t>(c)] = acc;
  }
  T total = zero;
  for (const T& v : partial) total += v;
  return total;
}

/// Maximum of term(k) (order-independent, hence deterministic).
template <class T, class Term>
inline T parallel_max(std::int64_t n, T lowest, Term&& term) {
  T best = lowest;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) reduction(max : best) if (n >= parallel_threshold)
#endif
  for (std::int64_t k = 0; k < n; ++k) best = std::max(best, term(k));
  return best;
}

/// True if pred(k) holds for some k; pred is evaluated for every k (it may have effects).
template <class Pred>
inline bool parallel_any(std::int64_t n, Pred&& pred) {
  bool any = false;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) reduction(|| : any) if (n >= parallel_threshold)
#endif
  for (std::int64_t k = 0; k < n; ++k) {
    const bool hit = pred(k);
    any = any || hit;
  }
  return any;
}

inline int max_threads() {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace beamdem::detail
