// The loops of core/tbb_loops.h in a ThreadSanitizer build: items on std::threads, which TSan
// sees (that header says why). Empty in every other build.
#include "candela/core/tbb_loops.h"

#ifdef CANDELA_TSAN
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace candela {

namespace detail {

void tsan_fork_join(size_t count, const std::function<void(size_t)>& task) {
  const size_t threads = std::min(
      count, tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  const auto work = [&] {
    for (size_t k; (k = next.fetch_add(1)) < count;) {
      try {
        task(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = count;  // as oneTBB cancels the loop's other tasks
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace detail

}  // namespace candela
#endif
