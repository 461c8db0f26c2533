#include "optimal_control/search_start.hpp"

#include <utility>
#include <vector>

#include "greedy/greedy_planner.hpp"
#include "sites/site_tracking.hpp"

namespace trackcover::planners {

SearchStart GreedySearchStart(const PlanningContext& context) {
  const GreedyOptions options;
  return [precomputation = SharedGreedyPrecomputation(context, options),
          grid_spacing = options.grid_spacing, control_weight = options.control_weight](
             const sim::Scenario& scenario, std::span<const Eigen::VectorXd> states,
             const sim::FastCoverage& predictive, int steps_per_interval, int intervals) {
    const int n = static_cast<int>(states.size());
    std::vector<Eigen::Vector2d> starts;
    for (const Eigen::VectorXd& s : states) starts.push_back(s.head<2>());
    const GreedyPlacement placement =
        precomputation
            ->Revalued(predictive, steps_per_interval, kGreedyReplanSpacing * grid_spacing)
            .Place(scenario, starts);
    ControlPlan plan(intervals, std::vector<Eigen::Vector2d>(n, Eigen::Vector2d::Zero()));
    for (std::size_t j = 0; j < placement.sites.size(); ++j) {
      const int i = placement.vehicles[j];  // value arrival: every site has its vehicle
      const sim::DiscreteDynamics dynamics =
          sim::Discretize(scenario.sensors[i].dynamics, scenario.time_step);
      SiteTracker tracker(dynamics, control_weight);
      tracker.SetSite(placement.sites[j]);
      Eigen::VectorXd s = states[i];
      for (int k = 0; k < intervals * steps_per_interval; ++k) {
        const Eigen::Vector2d u = tracker.Control(s);
        plan[k / steps_per_interval][i] += u / steps_per_interval;
        s = dynamics.ad * s + dynamics.bd * u;
      }
    }
    return plan;
  };
}

}  // namespace trackcover::planners
