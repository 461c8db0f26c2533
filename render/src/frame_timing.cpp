#include "trackcover/render/frame_timing.hpp"

#include <algorithm>
#include <cmath>

namespace trackcover::render {

namespace {
int StepAt(double t0, double tf, double dt, double t) {
  const int last = static_cast<int>(std::lround((tf - t0) / dt));
  return std::clamp(static_cast<int>(std::lround((t - t0) / dt)), 0, last);
}
}  // namespace

std::vector<int> FrameSteps(double t0, double tf, double dt, double fps) {
  // The small tolerance keeps 50 s at 30 fps at 1500 frames despite rounding in tf - t0.
  const long n = static_cast<long>(std::floor((tf - t0) * fps + 1e-9));
  std::vector<int> steps;
  steps.reserve(std::max(n, 0L));
  for (long f = 1; f <= n; ++f) steps.push_back(StepAt(t0, tf, dt, t0 + f / fps));
  return steps;
}

int StepAtFraction(double t0, double tf, double dt, double fraction) {
  return StepAt(t0, tf, dt, t0 + fraction * (tf - t0));
}

}  // namespace trackcover::render
