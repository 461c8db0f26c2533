#pragma once
// Shared machinery of the static-deployment baselines (grid, random, greedy): choose n fixed
// sites once, assign them to vehicles by minimum total travel, then drive each vehicle to its
// site under its dynamics and control bounds, closing the loop on the observed state (so a
// vehicle pushed off by a contact still arrives).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sites/site_tracking.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/sim/planner.hpp"

namespace trackcover::planners {

// Computes n sites for a scenario given the vehicles' start positions.
using SiteChooser = std::function<std::vector<Eigen::Vector2d>(
    const sim::Scenario&, const std::vector<Eigen::Vector2d>& starts)>;

class SitePlanner : public sim::Planner {
 public:
  SitePlanner(std::string name, SiteChooser chooser, double control_weight);
  std::string Name() const override { return name_; }
  void Setup(const sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> initial_states) override;
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override;
  std::vector<Eigen::Vector2d> PlannedPath(int vehicle) const override;
  std::unique_ptr<sim::Planner> Clone() const override {
    return std::make_unique<SitePlanner>(*this);
  }
  const std::vector<Eigen::Vector2d>& AssignedSites() const { return assigned_sites_; }

 private:
  std::string name_;
  SiteChooser chooser_;
  double control_weight_;
  std::vector<SiteTracker> trackers_;
  std::vector<Eigen::Vector2d> assigned_sites_;        // per vehicle
  std::vector<std::vector<Eigen::Vector2d>> planned_;  // contact-free rollout, per vehicle
};

// The control-weight parameter every site planner declares.
ParamDecl ControlWeightParam();

}  // namespace trackcover::planners
