#pragma once
// `greedy` (paper ref. [24], Howard, Mataric & Sukhatme 2002): n fixed sites placed one at a
// time by greedy_placement.hpp, then reached from the initial positions under the dynamics by
// the same saturated LQR as grid and random (site_tracking.hpp). With loop=closed the sites are
// placed again, from where the vehicles are, on the belief's predictive over the remaining
// horizon at every re-plan (closed_loop/, docs/closed-loop.md).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "closed_loop/loop_params.hpp"
#include "closed_loop/replan_schedule.hpp"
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
  // kSeparated: the vehicles keep their FoVs apart on the way (SeparationKeeper), the first
  // placed moving first; kDirect: each drives straight to its site; kAuto: kSeparated from
  // kKeepApartSensors sensors on, else kDirect.
  enum class Transit { kAuto, kSeparated, kDirect };
  GreedyPlanner(const PlanningContext& context, GreedyOptions options,
                Transit transit = Transit::kAuto, LoopSettings loop = {});
  std::string Name() const override { return "greedy"; }
  void Setup(const sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> initial_states) override;
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override;
  std::vector<Eigen::Vector2d> PlannedPath(int vehicle) const override;
  sim::PlanReport Report() const override { return report_; }
  bool UsesBelief() const override { return loop_.closed; }
  std::unique_ptr<sim::Planner> Clone() const override {
    return std::make_unique<GreedyPlanner>(*this);
  }

  const GreedyPlacement& Placement() const { return placement_; }
  const std::vector<Eigen::Vector2d>& AssignedSites() const { return assigned_sites_; }

 private:
  // The trackers' controls from `states`, kept apart by the keeper when there is one.
  void Controls(std::span<const Eigen::VectorXd> states, std::span<Eigen::Vector2d> controls) const;
  // Places the sites from `states` at world step `step` with `precomputation`, assigns them and
  // rolls the planned paths out from there; on_site (when given) hears of every placement.
  void Deploy(const GreedyPrecomputation& precomputation, int step,
              std::span<const Eigen::VectorXd> states,
              const std::function<void(int, double)>& on_site = {});
  // A closed-loop re-plan: the sites placed again on the belief's predictive.
  void ReplanOnBelief(const sim::Observation& observation);
  const PlanningContext& context_;
  GreedyOptions options_;
  Transit transit_;
  LoopSettings loop_;
  ReplanSchedule schedule_;
  sim::Scenario scenario_;             // Setup's
  sim::GridGeometry predictive_grid_;  // closed loop
  std::shared_ptr<const GreedyPrecomputation> precomputation_;
  GreedyPlacement placement_;
  std::vector<SiteTracker> trackers_;
  std::optional<SeparationKeeper> keeper_;
  std::vector<Eigen::Vector2d> assigned_sites_;        // per vehicle
  std::vector<std::vector<Eigen::Vector2d>> planned_;  // contact-free rollout, per vehicle
  sim::PlanReport report_;
};

// The per-scenario tables of greedy with `options`, shared by every planner of `context` (greedy
// itself, vim's initial guess and its closed-loop search start).
std::shared_ptr<const GreedyPrecomputation> SharedGreedyPrecomputation(
    const PlanningContext& context, const GreedyOptions& options);

// A closed-loop re-plan's candidates are this many times sparser than Setup's (each is refined
// by the same compass search): a ninth of the columns and of the placement's scan, which are
// most of a re-plan's time on paper_fig5 (docs/closed-loop.md, "Defaults, and why").
inline constexpr double kGreedyReplanSpacing = 3.0;

// `default_transit`: the transit parameter's default, "auto", "separated" (the optimal-control
// planners' fallback) or "direct" (their start: straight drives arrive soonest, and the
// optimiser does the separating).
PlannerEntry GreedyPlannerEntry(const std::string& default_transit = "auto");

}  // namespace trackcover::planners
