// Wall-clock helpers of the solvers' time loops: elapsed seconds, and the progress line a long
// run shows on a terminal (step, simulated time, ETA), at most four times a second.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace sb {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class ProgressLine {
public:
  /// `label` starts the line ("lattice", "continuum"); `on` false makes every call a no-op.
  ProgressLine(std::string label, bool on, double end_time)
      : label_(std::move(label)), on_(on), end_(end_time), t0_(Clock::now()) {}
  /// After `step` steps the run is at simulated time t (s).
  void update(long step, double t) {
    if (!on_) return;
    const double wall = seconds_since(t0_);
    if (wall - last_ < 0.25) return;
    last_ = wall;
    const double eta = t > 0 ? wall * (end_ - t) / t : 0.0;
    std::fprintf(stderr, "\r%s: step %8ld  t = %8.4f us / %.4g us  ETA %6.1f s ", label_.c_str(),
                 step, t * 1e6, end_ * 1e6, eta);
  }
  void finish() {
    if (on_) std::fprintf(stderr, "\n");
  }

private:
  std::string label_;
  bool on_;
  double end_;
  Clock::time_point t0_;
  double last_ = -1;
};

} // namespace sb
