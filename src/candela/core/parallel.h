// Parallel loops on oneTBB. Work is split into independent items (tiles); determinism comes from
// seeding per pixel, never from the schedule.
#pragma once

#include <functional>
#include <memory>

namespace candela {

// Limits oneTBB to `threads` worker threads while alive (0 = all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Calls fn(i) for i in [0, n), in parallel, one item per task.
void parallel_for(int n, const std::function<void(int)>& fn);

int hardware_threads();

}  // namespace candela
