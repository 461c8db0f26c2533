#include "greedy/greedy_planner.hpp"

#include <cstdlib>
#include <sstream>

#include "sites/assignment.hpp"
#include "sites/site_planner.hpp"
#include "trackcover/planners/evaluation.hpp"

namespace trackcover::planners {

GreedyPlanner::GreedyPlanner(const PlanningContext& context, GreedyOptions options,
                             bool separated_transit)
    : context_(context), options_(options), separated_transit_(separated_transit) {
  // The per-scenario tables are shared precomputation: built when the planner is made, so a
  // Setup's time is its own placement only. The key names every option the tables depend on,
  // exactly (threads only sets how they are built).
  std::ostringstream key;
  key << std::hexfloat << "greedy:" << static_cast<int>(options_.value) << ':'
      << options_.grid_spacing << ':' << options_.comm_range << ':' << options_.refine_tolerance
      << ':' << options_.control_weight;
  precomputation_ = context_.Shared<GreedyPrecomputation>(key.str(), [&] {
    return std::make_shared<const GreedyPrecomputation>(context_.WorldStepCoverage(),
                                                        context_.scenario(), options_);
  });
}

void GreedyPlanner::Setup(const sim::Scenario& scenario,
                          std::span<const Eigen::VectorXd> initial_states) {
  const int n = scenario.NumSensors();
  std::vector<Eigen::Vector2d> starts;
  for (const Eigen::VectorXd& s : initial_states) starts.push_back(s.head<2>());
  std::function<void(int, double)> on_site;
  if (context_.WantsProgress()) {
    on_site = [this](int placed, double objective) {
      context_.ReportProgress({"placing sites", placed, objective, 0.0});
    };
  }
  placement_ = precomputation_->Place(scenario, starts, on_site);

  // kArrival keeps the vehicle each site was chosen for (its value assumed that vehicle's
  // arrival); kHorizon sites belong to nobody and go by minimum total travel, as grid/random.
  assigned_sites_.assign(n, Eigen::Vector2d::Zero());
  std::vector<int> vehicle_of_site(n, -1);
  if (options_.value == GreedyValue::kArrival) {
    for (int j = 0; j < n; ++j) assigned_sites_[placement_.vehicles[j]] = placement_.sites[j];
  } else {
    const std::vector<int> site_of_vehicle = AssignSites(starts, placement_.sites);
    for (int i = 0; i < n; ++i) {
      assigned_sites_[i] = placement_.sites[site_of_vehicle[i]];
      vehicle_of_site[site_of_vehicle[i]] = i;
    }
  }

  if (separated_transit_ && std::getenv("H4SQ")) {
    Eigen::MatrixXd cost(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) cost(i, j) = (starts[i] - placement_.sites[j]).squaredNorm();
    const std::vector<int> site_of_vehicle = MinCostAssignment(cost);
    for (int i = 0; i < n; ++i) {
      assigned_sites_[i] = placement_.sites[site_of_vehicle[i]];
      vehicle_of_site[site_of_vehicle[i]] = i;
      placement_.vehicles[site_of_vehicle[i]] = -1;
    }
  }
  trackers_.clear();
  std::vector<sim::DiscreteDynamics> dynamics;
  std::vector<double> radii;
  for (int i = 0; i < n; ++i) {
    dynamics.push_back(sim::Discretize(scenario.sensors[i].dynamics, scenario.time_step));
    radii.push_back(scenario.sensors[i].fov_radius);
    trackers_.emplace_back(dynamics.back(), options_.control_weight);
    trackers_.back().SetSite(assigned_sites_[i]);
  }
  keeper_.reset();
  if (separated_transit_) {
    // The most valuable site's vehicle moves first; the others keep clear of it.
    std::vector<int> priority(n);
    for (int j = 0; j < n; ++j) {
      priority[j] = placement_.vehicles[j] >= 0 ? placement_.vehicles[j] : vehicle_of_site[j];
    }
    keeper_.emplace(dynamics, radii, std::move(priority));
  }
  // The contact-free rollout of the same feedback that Act applies.
  planned_.assign(n, {});
  std::vector<Eigen::VectorXd> states(initial_states.begin(), initial_states.end());
  std::vector<Eigen::Vector2d> controls(n);
  for (int i = 0; i < n; ++i) planned_[i].push_back(states[i].head<2>());
  for (int k = 0; k < scenario.NumSteps(); ++k) {
    Controls(states, controls);
    for (int i = 0; i < n; ++i) {
      states[i] = dynamics[i].ad * states[i] + dynamics[i].bd * controls[i];
      planned_[i].push_back(states[i].head<2>());
    }
  }

  report_ = {};
  report_.iterations = n;  // one placement per site
  report_.objective_history = placement_.objective;
  report_.max_constraint_violation = MaxSeparationViolation(assigned_sites_, radii);
}

void GreedyPlanner::Controls(std::span<const Eigen::VectorXd> states,
                             std::span<Eigen::Vector2d> controls) const {
  for (std::size_t i = 0; i < trackers_.size(); ++i) controls[i] = trackers_[i].Control(states[i]);
  if (keeper_) keeper_->Filter(states, controls);
}

void GreedyPlanner::Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) {
  Controls(observation.vehicle_states, controls);
}

std::vector<Eigen::Vector2d> GreedyPlanner::PlannedPath(int vehicle) const {
  return planned_.at(vehicle);
}

PlannerEntry GreedyPlannerEntry(const std::string& default_transit) {
  PlannerEntry entry;
  entry.name = "greedy";
  entry.summary =
      "incremental deployment (Howard et al. 2002): fixed sites placed one at a time to "
      "maximise time-integrated coverage, reached under the dynamics";
  entry.params = {
      ControlWeightParam(),
      {"value",
       ParamType::kChoice,
       "arrival",
       std::nullopt,
       std::nullopt,
       {"arrival", "horizon"},
       "arrival: each placement is a (vehicle, site) pair worth the coverage after that vehicle "
       "can arrive, and the vehicle keeps it; horizon: the paper's greedy, sites worth their "
       "coverage over all of (T0, Tf], assigned by minimum total travel"},
      {"grid_spacing",
       ParamType::kDouble,
       "2.5",
       0.5,
       1000.0,
       {},
       "m, spacing of the candidate grid over the region (refined locally)"},
      {"comm_range",
       ParamType::kDouble,
       "0",
       0.0,
       1e9,
       {},
       "m, each new site within this range of an already placed one (line of sight is free in "
       "an empty region); 0: unlimited"},
      {"refine_tolerance",
       ParamType::kDouble,
       "0.1",
       1e-3,
       100.0,
       {},
       "m, final step of the local compass search around the best candidate"},
      {"transit",
       ParamType::kChoice,
       default_transit,
       std::nullopt,
       std::nullopt,
       {"separated", "direct"},
       "separated: on the way to their sites the vehicles keep their FoVs apart, the first "
       "placed moving first and the others giving way; direct: each drives straight to its "
       "site, through the others"}};
  entry.needs = [](const sim::Scenario& scenario, const ParamValues&) {
    return PrecomputationNeeds{{scenario.NumSteps()}, {}};  // the world's marginals
  };
  entry.make = [](const PlanningContext& context, const ParamValues& values) {
    GreedyOptions options;
    options.value =
        values.Choice("value") == "horizon" ? GreedyValue::kHorizon : GreedyValue::kArrival;
    options.grid_spacing = values.Double("grid_spacing");
    options.comm_range = values.Double("comm_range");
    options.refine_tolerance = values.Double("refine_tolerance");
    options.control_weight = values.Double("control_weight");
    options.threads = context.threads() > 0 ? context.threads() : 1;
    return std::make_unique<GreedyPlanner>(context, options,
                                           values.Choice("transit") == "separated");
  };
  return entry;
}

}  // namespace trackcover::planners
