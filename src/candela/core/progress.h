// Progress reporting for renders: on a terminal a bar redrawn in place (percent, elapsed, ETA,
// rate); otherwise plain lines every 10 % (or 10 s), so logs stay readable.
#pragma once

#include <atomic>
#include <string>
#include <thread>

#include "candela/core/render_control.h"

namespace candela {

class ProgressReporter {
 public:
  // Starts a reporting thread that reads control.samples_done / samples_total / rays_traced.
  ProgressReporter(const RenderControl& control, std::string label, bool terminal);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;
  // Stops the thread and prints the final line.
  void finish();

 private:
  void run();
  std::string line(bool final) const;
  const RenderControl& control_;
  std::string label_;
  bool terminal_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  bool finished_ = false;
};

std::string format_duration(double seconds);

// How far a render is, from 0 to 1: samples done over samples to do, or under a time budget the
// time used over the budget when that is further (the render ends when the time does, if not
// before). 0 before the passes start (samples_total is 0 while the integrator prepares).
double progress_fraction(const RenderControl& control);

}  // namespace candela
