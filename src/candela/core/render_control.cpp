#include "candela/core/render_control.h"

#include "candela/core/error.h"

namespace candela {

namespace {

thread_local RenderControl* t_current = nullptr;
const std::atomic<bool> kNeverStop{false};

}  // namespace

const std::atomic<bool>* current_stop_flag() {
  return t_current ? &t_current->stop : &kNeverStop;
}

void record_output_failure(const std::string& message) {
  if (!t_current) throw InputError(message);
  t_current->output_failures.push_back(message);
}

StopWatch::StopWatch(RenderControl& control) : control_(control), previous_(t_current) {
  t_current = &control;
  thread_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    // 50 ms: well within the second a phase may take to stop, and no measurable cost.
    while (!done_) {
      if (control_.cancel || control_.out_of_time()) {
        control_.stop = true;
        return;
      }
      wake_.wait_for(lock, std::chrono::milliseconds(50));
    }
  });
}

StopWatch::~StopWatch() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  t_current = previous_;
}

}  // namespace candela
