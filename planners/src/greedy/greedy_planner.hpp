#pragma once
// `greedy` (paper ref. [24], Howard, Mataric & Sukhatme 2002): n fixed sites placed one at a
// time by greedy_placement.hpp, then reached from the initial positions under the dynamics by
// the same saturated LQR as grid and random (site_tracking.hpp).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "greedy/greedy_placement.hpp"
#include "sites/separation_keeper.hpp"
#include "sites/site_tracking.hpp"
#include "trackcover/planners/planner_entry.hpp"
#include "trackcover/sim/planner.hpp"

namespace trackcover::planners {

class GreedyPlanner : public sim::Planner {
 public:
  // The candidates' coverage is precomputed once per context (which outlives the planner) and
  // shared by every greedy planner of it, e.g. other initial conditions and vim's initial guess;
  // each Setup only places.
  // separated_transit: the vehicles keep their FoVs apart on the way (SeparationKeeper), the
  // first placed moving first; otherwise each drives straight to its site.
  GreedyPlanner(const PlanningContext& context, GreedyOptions options,
                bool separated_transit = true);
  std::string Name() const override { return "greedy"; }
  void Setup(const sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> initial_states) override;
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override;
  std::vector<Eigen::Vector2d> PlannedPath(int vehicle) const override;
  sim::PlanReport Report() const override { return report_; }

  const GreedyPlacement& Placement() const { return placement_; }
  const std::vector<Eigen::Vector2d>& AssignedSites() const { return assigned_sites_; }

 private:
  // The trackers' controls from `states`, kept apart by the keeper when there is one.
  void Controls(std::span<const Eigen::VectorXd> states, std::span<Eigen::Vector2d> controls) const;

  const PlanningContext& context_;
  GreedyOptions options_;
  bool separated_transit_;
  std::shared_ptr<const GreedyPrecomputation> precomputation_;
  GreedyPlacement placement_;
  std::vector<SiteTracker> trackers_;
  std::optional<SeparationKeeper> keeper_;
  std::vector<Eigen::Vector2d> assigned_sites_;        // per vehicle
  std::vector<std::vector<Eigen::Vector2d>> planned_;  // contact-free rollout, per vehicle
  sim::PlanReport report_;
};

// `default_transit`: the transit parameter's default, "separated" or "direct" (the optimal-control
// planners' start: straight drives arrive soonest, and the optimiser does the separating).
PlannerEntry GreedyPlannerEntry(const std::string& default_transit = "separated");

}  // namespace trackcover::planners
