// The planners that ship with trackcover, registered in one place: the families never include
// the registry, and the optimal-control planners are handed the baselines they may start from.
#include "greedy/greedy_planner.hpp"
#include "optimal_control/direct_planner.hpp"
#include "optimal_control/vim_planner.hpp"
#include "potential/potential_planner.hpp"
#include "sites/grid_planner.hpp"
#include "sites/random_planner.hpp"
#include "trackcover/planners/registry.hpp"

namespace trackcover::planners {

PlannerRegistry BuiltinPlanners() {
  PlannerEntry grid = GridPlannerEntry();
  PlannerEntry random = RandomPlannerEntry();
  PlannerEntry potential = PotentialPlannerEntry();
  PlannerEntry greedy = GreedyPlannerEntry();
  // `init` choices in this order, greedy (the default) first. The optimal-control planners start
  // from greedy's sites driven to straight (transit=direct): they arrive soonest, and the
  // optimiser keeps the FoVs apart.
  const std::vector<PlannerEntry> init_planners = {GreedyPlannerEntry("direct"), grid, random,
                                                   potential};
  PlannerRegistry registry;
  registry.Add(std::move(grid));
  registry.Add(std::move(random));
  registry.Add(std::move(potential));
  registry.Add(std::move(greedy));
  // ... and greedy with its FoVs kept apart on the way is the fallback (from kKeepApartSensors).
  registry.Add(VimPlannerEntry(init_planners, GreedyPlannerEntry("separated")));
  registry.Add(DirectPlannerEntry(init_planners, GreedyPlannerEntry("separated")));
  return registry;
}

}  // namespace trackcover::planners
