#include "candela/core/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include "candela/core/tbb_loops.h"

namespace candela {

struct ThreadLimit::Impl {
  std::unique_ptr<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0)
    impl_->control = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
}
ThreadLimit::~ThreadLimit() = default;

void parallel_for(int n, const std::function<void(int)>& fn) {
  tbb_parallel_for(
      tbb::blocked_range<int>(0, n, 1),
      [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i != r.end(); ++i) fn(i);
      },
      tbb::simple_partitioner());
}

int hardware_threads() {
  return tbb::info::default_concurrency();
}

}  // namespace candela
