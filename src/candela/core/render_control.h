// What a render is allowed to do and how far it got: the sample budget, an optional time budget,
// cancellation (Ctrl-C) and progress counters that the progress reporter reads from another thread.
//
// Stopping: `cancel` is set by Ctrl-C (or a caller); the render passes check it per tile and the
// time budget per pass. The long phases before the passes (photon tracing, kd-trees, the
// irradiance cache, form factors, hierarchical linking, the dipole's samples) take no
// RenderControl: they poll current_stop_flag(), which a StopWatch running around the render
// (job/render_job.cpp) raises within 50 ms of a Ctrl-C or of the end of the time budget. A phase
// reads the flag on the thread that calls it and checks it once per chunk of work (a few thousand
// photons or rows: one atomic load), so any phase ends within a second.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace candela {

struct RenderControl {
  int spp = 0;                          // samples per pixel to reach (0: scene or default)
  std::optional<double> time_budget_s;  // stop after this many seconds of prepare + render
  int threads = 0;                      // 0 = all cores

  std::atomic<bool> cancel{false};  // set by a signal handler or a caller; checked per tile
  std::atomic<bool> stop{false};    // cancel or the time is up: the long phases poll this
  std::atomic<uint64_t> samples_done{0};
  std::atomic<uint64_t> rays_traced{0};
  uint64_t samples_total = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  // Failures of side outputs (e.g. radiosity.export) that must not lose the render: reported
  // by the caller after the image is written (record_output_failure). Calling thread only.
  std::vector<std::string> output_failures;

  double elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  bool out_of_time() const { return time_budget_s && elapsed_s() >= *time_budget_s; }
};

// The stop flag of the render this thread runs (between StopWatch's construction and
// destruction), or a flag that is never raised. Read it on the calling thread of a phase (a
// thread_local), then poll the atomic from its tasks.
const std::atomic<bool>* current_stop_flag();

// Records the failure of a side output of the render this thread runs (its RenderControl's
// output_failures); without one, rethrows as InputError(message).
void record_output_failure(const std::string& message);

// While alive: `control` is this thread's current render (current_stop_flag) and a thread
// raises control.stop when control.cancel is set or the time budget ends.
class StopWatch {
 public:
  explicit StopWatch(RenderControl& control);
  ~StopWatch();
  StopWatch(const StopWatch&) = delete;
  StopWatch& operator=(const StopWatch&) = delete;

 private:
  RenderControl& control_;
  RenderControl* previous_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace candela
