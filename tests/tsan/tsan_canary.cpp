// The ThreadSanitizer run's self-check (scripts/sanitize.sh tsan): a deliberate data race in a
// candela::parallel_for and in a tbb_parallel_for, which TSan must report (exit status 66). It
// shows that the loops of the TSan build (core/tbb_loops.h) run their items on several threads
// that TSan watches, so that the clean runs of the render tests mean something.
#include <chrono>
#include <cstdio>
#include <thread>

#include "candela/core/parallel.h"
#include "candela/core/tbb_loops.h"

int main() {
  candela::ThreadLimit limit(2);
  long unguarded = 0;  // incremented from every item without synchronisation: the race
  // Items that last (1 ms), so that every thread of the loop takes some before they run out.
  const auto item = [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ++unguarded;
  };
  candela::parallel_for(64, [&](int) { item(); });
  candela::tbb_parallel_for(size_t(0), size_t(64), [&](size_t) { item(); });
  std::printf("tsan_canary: %ld increments\n", unguarded);
  return 0;
}
