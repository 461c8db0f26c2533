#pragma once
// When a planner re-plans: every `period` world steps since its last re-plan, and, in closed
// loop, at each new detection (a detection report after a step with none) once `spacing` world
// steps have passed since the last re-plan, so that a target held in view, or flickering at a
// FoV's edge, does not force a re-plan every step. Re-plans fall only on steps that are
// multiples of `grid` (vim: its planner grid, where the remaining horizon keeps its intervals);
// a detection between them is served at the next one. The clock restarts at every re-plan.
#include "trackcover/sim/planner.hpp"

namespace trackcover::planners {

class ReplanSchedule {
 public:
  ReplanSchedule() = default;  // never re-plans
  // period 0: never on the clock; on_detection false: never for detections.
  ReplanSchedule(int period, int spacing, int grid, bool on_detection);

  // Called once per step, in step order, before the planner acts; true: re-plan now. Step 0
  // starts a new mission (the plan made in Setup serves it).
  bool Due(const sim::Observation& observation);

 private:
  int period_ = 0;
  int spacing_ = 0;
  int grid_ = 1;
  bool on_detection_ = false;
  static constexpr int kNever = -(1 << 30);
  int last_ = 0;              // where the clock runs from: the last re-plan, or Setup's plan
  int last_replan_ = kNever;  // the last re-plan (Setup's plan is none: a detection at 0.3 s
                              // re-plans at once)
  bool pending_ = false;      // a new detection not served yet
  bool reported_ = false;     // the previous step ended with a detection report
};

}  // namespace trackcover::planners
