#pragma once
// Every check of a loaded scenario and its planner that a command makes before any work, in
// one function, so that `validate` and the commands that plan and fly (run, plan, figure,
// montecarlo) can never disagree on what is refused: the planner's name and parameters and its
// own checks (the registry's Validate), the memory of every table it and the command will
// precompute (sim::CheckMarginalTable, sim::CheckCoverageField, from sizes alone), and the
// uniform starts of the scenario's seed (sim::InitialPositions). The loader's checks
// (sim::CheckScenarioResources included) have run already.
#include <string>

#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

struct PreflightOptions {
  int threads = 1;  // of the precomputation (0: all cores)
  std::string threads_option = "--threads";
  // The command evaluates every plan at the world's steps, so it builds their marginals
  // whatever the planner (plan's FlyPlan, montecarlo's metrics; validate checks what plan does).
  bool world_steps = true;
};

// Throws sim::ScenarioError at the key to change, or sim::InputError naming threads_option when
// the threads are what would not fit in memory.
ParamValues CheckBeforeWork(const PlannerRegistry& registry, const sim::Scenario& scenario,
                            const PreflightOptions& options = {});

}  // namespace trackcover::planners
