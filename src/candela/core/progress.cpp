#include "candela/core/progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace candela {

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--:--";
  const auto s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{:02}:{:02}", s / 60, s % 60);
}

ProgressReporter::ProgressReporter(const RenderControl& control, std::string label, bool terminal)
    : control_(control), label_(std::move(label)), terminal_(terminal) {
  thread_ = std::thread([this] { run(); });
}

double progress_fraction(const RenderControl& control) {
  const double total = static_cast<double>(control.samples_total);
  double fraction = total > 0 ? std::min(1.0, control.samples_done.load() / total) : 0.0;
  if (control.time_budget_s && *control.time_budget_s > 0)
    fraction = std::max(fraction, std::min(1.0, control.elapsed_s() / *control.time_budget_s));
  return fraction;
}

ProgressReporter::~ProgressReporter() {
  finish();
}

std::string ProgressReporter::line(bool final) const {
  const double elapsed = control_.elapsed_s();
  const double done = static_cast<double>(control_.samples_done.load());
  const double frac = progress_fraction(control_);
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : -1.0;
  const double rays = static_cast<double>(control_.rays_traced.load());
  const std::string rate = elapsed > 0 ? fmt::format("{:.2f} Msamples/s, {:.2f} Mrays/s",
                                                     done / elapsed * 1e-6, rays / elapsed * 1e-6)
                                       : "";
  if (!terminal_)
    return fmt::format("{}: {:5.1f}% elapsed {} ETA {} {}", label_, 100.0 * frac,
                       format_duration(elapsed), final ? "00:00" : format_duration(eta), rate);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth);
  return fmt::format("{} [{}{}] {:5.1f}% {} ETA {} {}", label_, std::string(filled, '#'),
                     std::string(kWidth - filled, ' '), 100.0 * frac, format_duration(elapsed),
                     final ? "00:00" : format_duration(eta), rate);
}

void ProgressReporter::run() {
  using namespace std::chrono_literals;
  int last_decile = 0;
  auto last_print = std::chrono::steady_clock::now();
  while (!stop_) {
    std::this_thread::sleep_for(50ms);
    if (stop_) break;
    if (terminal_) {
      std::fprintf(stderr, "\r%s\033[K", line(false).c_str());
      std::fflush(stderr);
      std::this_thread::sleep_for(150ms);
      continue;
    }
    const int decile = static_cast<int>(10.0 * progress_fraction(control_));
    const auto now = std::chrono::steady_clock::now();
    if ((decile > last_decile && decile < 10) || now - last_print > 10s) {
      std::fprintf(stderr, "%s\n", line(false).c_str());
      last_decile = decile;
      last_print = now;
    }
  }
}

void ProgressReporter::finish() {
  if (finished_) return;
  finished_ = true;
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (terminal_)
    std::fprintf(stderr, "\r%s\033[K\n", line(true).c_str());
  else
    std::fprintf(stderr, "%s\n", line(true).c_str());
}

}  // namespace candela
