// oneTBB's parallel_for, in a form that ThreadSanitizer can check.
//
// Debian's libtbb.so is not built with -fsanitize=thread, so TSan does not see how oneTBB hands
// tasks between threads (atomics inside the library; google/sanitizers#1004,
// uxlfoundation/oneTBB#358): a TSan build of candela on it reports races on oneTBB's own task
// objects (start_for, tree_node: header code compiled into candela) and on all data written
// before a loop and read in its tasks, hundreds per test. oneTBB's answer is to rebuild it with
// TSan. Instead, in a TSan build these loops run on std::thread (pthread_create and join, which
// TSan intercepts): the same items (the range cut at its grain size, or every index), claimed
// from an atomic counter by at most oneTBB's max_allowed_parallelism threads (ThreadLimit), the
// first exception rethrown after the join. Results do not depend on the schedule (candela seeds
// per pixel or item), so the code TSan checks computes what the oneTBB build computes. Elsewhere
// these are tbb::parallel_for itself.
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <type_traits>
#include <utility>

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CANDELA_TSAN 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define CANDELA_TSAN 1
#endif

namespace candela {

#ifdef CANDELA_TSAN
namespace detail {
// task(k) for k in [0, count) on std::threads (core/tsan_loops.cpp).
void tsan_fork_join(size_t count, const std::function<void(size_t)>& task);
}  // namespace detail
#endif

// tbb::parallel_for(range, body[, partitioner]) for a tbb::blocked_range.
template <class Range, class Body, class... Partitioner>
requires(!std::is_integral_v<Range>) void tbb_parallel_for(const Range& range, const Body& body,
                                                           Partitioner&&... partitioner) {
#ifdef CANDELA_TSAN
  using Value = std::remove_cv_t<std::remove_reference_t<decltype(range.begin())>>;
  const size_t n = range.size(), grain = std::max<size_t>(1, range.grainsize());
  detail::tsan_fork_join((n + grain - 1) / grain, [&](size_t k) {
    const Value lo = static_cast<Value>(range.begin() + static_cast<Value>(k * grain));
    const Value hi =
        static_cast<Value>(range.begin() + static_cast<Value>(std::min(n, (k + 1) * grain)));
    body(Range(lo, hi, grain));
  });
  ((void)partitioner, ...);
#else
  tbb::parallel_for(range, body, std::forward<Partitioner>(partitioner)...);
#endif
}

// tbb::parallel_for(first, last, body): body(i) for every i in [first, last).
template <class Index, class Body>
void tbb_parallel_for(Index first, Index last, const Body& body) {
#ifdef CANDELA_TSAN
  if (!(first < last)) return;
  detail::tsan_fork_join(static_cast<size_t>(last - first), [&](size_t k) {
    body(static_cast<Index>(first + static_cast<Index>(k)));
  });
#else
  tbb::parallel_for(first, last, body);
#endif
}

}  // namespace candela
