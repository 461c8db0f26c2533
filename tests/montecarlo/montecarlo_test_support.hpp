#pragma once
// Shared set-up for the Monte-Carlo tests: the paper's Fig. 5 scenario, coarsened in time so
// that tens of thousands of tracks fit in memory, and its planning context built once.
#include "support/paper_fig5.hpp"
#include "trackcover/planners/context.hpp"

namespace trackcover::testing {

inline sim::Scenario PaperFig5(double time_step = 0.1) {
  sim::Scenario scenario = PaperFig5Scenario();
  scenario.time_step = time_step;  // 50 s / 0.5 s = 100 steps: K x M positions stay small
  return scenario;
}

// One context per time step for the whole test binary: its precomputation takes seconds.
inline const planners::PlanningContext& PaperFig5Context(double time_step) {
  if (time_step == 0.1) {
    static const planners::PlanningContext fine(PaperFig5(0.1), 2);
    return fine;
  }
  static const planners::PlanningContext coarse(PaperFig5(0.5), 2);
  return coarse;
}

}  // namespace trackcover::testing
