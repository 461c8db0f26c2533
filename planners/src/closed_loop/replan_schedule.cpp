#include "closed_loop/replan_schedule.hpp"

#include <algorithm>

namespace trackcover::planners {

ReplanSchedule::ReplanSchedule(int period, int spacing, int grid, bool on_detection)
    : period_(period), spacing_(spacing), grid_(std::max(grid, 1)), on_detection_(on_detection) {}

bool ReplanSchedule::Due(const sim::Observation& observation) {
  const int k = observation.step;
  if (k == 0) {
    last_ = 0;
    last_replan_ = kNever;
    pending_ = false;
    reported_ = false;
  }
  if (on_detection_ && observation.new_detection && !reported_) pending_ = true;
  reported_ = observation.new_detection;
  if (k == 0 || k % grid_ != 0) return false;
  const bool clock = period_ > 0 && k - last_ >= period_;
  const bool detection = pending_ && k - last_replan_ >= spacing_;
  if (!clock && !detection) return false;
  last_ = k;
  last_replan_ = k;
  pending_ = false;
  return true;
}

}  // namespace trackcover::planners
