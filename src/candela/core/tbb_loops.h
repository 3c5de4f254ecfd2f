// oneTBB's parallel_for with its fork and join visible to ThreadSanitizer.
//
// Debian's libtbb.so is not built with -fsanitize=thread, so TSan does not see that the tasks of
// a loop start after the code before the loop and end before the code after it (oneTBB publishes
// tasks through atomics inside the library; google/sanitizers#1004, uxlfoundation/oneTBB#358).
// Without that, every read in a task of data written before the loop is reported as a race. In
// a TSan build these wrappers state the two edges with TSan's annotations
// (sanitizer/tsan_interface.h: __tsan_release before the loop and at the end of each task,
// __tsan_acquire at the start of each task and after the loop), which is what oneTBB's
// instrumented build would tell TSan. Elsewhere they are tbb::parallel_for itself.
#pragma once

#include <tbb/parallel_for.h>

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

#ifdef CANDELA_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace candela {

// One loop's fork (before it) and join (after it), as TSan happens-before edges.
#ifdef CANDELA_TSAN
class ForkJoin {
 public:
  ForkJoin() { __tsan_release(&fork_); }
  ~ForkJoin() { __tsan_acquire(&join_); }
  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;
  // The task body, run after the fork and before the join.
  template <class Body>
  auto wrap(const Body& body) const {
    return [this, body](auto&&... args) {
      __tsan_acquire(const_cast<char*>(&fork_));
      body(std::forward<decltype(args)>(args)...);
      __tsan_release(const_cast<char*>(&join_));
    };
  }

 private:
  char fork_ = 0, join_ = 0;  // addresses only: TSan's sync objects
};
#else
struct ForkJoin {
  template <class Body>
  const Body& wrap(const Body& body) const {
    return body;
  }
};
#endif

// tbb::parallel_for(range, body[, partitioner]) and tbb::parallel_for(first, last, body).
template <class Range, class Body, class... Partitioner>
requires(!std::is_integral_v<Range>) void tbb_parallel_for(const Range& range, const Body& body,
                                                           Partitioner&&... partitioner) {
  ForkJoin fork_join;
  tbb::parallel_for(range, fork_join.wrap(body), std::forward<Partitioner>(partitioner)...);
}
template <class Index, class Body>
void tbb_parallel_for(Index first, Index last, const Body& body) {
  ForkJoin fork_join;
  tbb::parallel_for(first, last, fork_join.wrap(body));
}

}  // namespace candela
