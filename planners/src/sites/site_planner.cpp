#include "sites/site_planner.hpp"

#include <stdexcept>

#include "sites/assignment.hpp"

namespace trackcover::planners {

ParamDecl ControlWeightParam() {
  return {"control_weight",
          ParamType::kDouble,
          "0.001",
          Exclusive(0.0),
          1e6,
          {},
          "LQR control weight of the drive-to-site feedback (smaller = more aggressive)"};
}

SitePlanner::SitePlanner(std::string name, SiteChooser chooser, double control_weight)
    : name_(std::move(name)), chooser_(std::move(chooser)), control_weight_(control_weight) {}

void SitePlanner::Setup(const sim::Scenario& scenario,
                        std::span<const Eigen::VectorXd> initial_states) {
  const int n = scenario.NumSensors();
  std::vector<Eigen::Vector2d> starts;
  for (const Eigen::VectorXd& s : initial_states) starts.push_back(s.head<2>());
  const std::vector<Eigen::Vector2d> sites = chooser_(scenario, starts);
  if (static_cast<int>(sites.size()) != n) {
    throw std::logic_error(name_ + ": site chooser returned the wrong number of sites");
  }
  const std::vector<int> site_of_vehicle = AssignSites(starts, sites);

  trackers_.clear();
  assigned_sites_.clear();
  planned_.assign(n, {});
  const int steps = scenario.NumSteps();
  for (int i = 0; i < n; ++i) {
    const sim::DiscreteDynamics dynamics =
        sim::Discretize(scenario.sensors[i].dynamics, scenario.time_step);
    SiteTracker tracker(dynamics, control_weight_);
    tracker.SetSite(sites[site_of_vehicle[i]]);
    assigned_sites_.push_back(sites[site_of_vehicle[i]]);
    Eigen::VectorXd s = initial_states[i];
    planned_[i].push_back(s.head<2>());
    for (int k = 0; k < steps; ++k) {
      s = dynamics.ad * s + dynamics.bd * tracker.Control(s);
      planned_[i].push_back(s.head<2>());
    }
    trackers_.push_back(std::move(tracker));
  }
}

void SitePlanner::Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) {
  for (std::size_t i = 0; i < trackers_.size(); ++i) {
    controls[i] = trackers_[i].Control(observation.vehicle_states[i]);
  }
}

std::vector<Eigen::Vector2d> SitePlanner::PlannedPath(int vehicle) const {
  return planned_.at(vehicle);
}

}  // namespace trackcover::planners
