#include "greedy/greedy_planner.hpp"

#include <cmath>
#include <sstream>

#include "closed_loop/predictive.hpp"
#include "sites/assignment.hpp"
#include "sites/site_planner.hpp"
#include "trackcover/planners/evaluation.hpp"

namespace trackcover::planners {

GreedyPlanner::GreedyPlanner(const PlanningContext& context, GreedyOptions options, Transit transit,
                             LoopSettings loop)
    : context_(context), options_(options), transit_(transit), loop_(loop) {
  // Built when the planner is made, so a Setup's time is its own placement only.
  precomputation_ = SharedGreedyPrecomputation(context_, options_);
}

std::shared_ptr<const GreedyPrecomputation> SharedGreedyPrecomputation(
    const PlanningContext& context, const GreedyOptions& options) {
  // The key names every option the tables depend on, exactly (threads only sets how they are
  // built).
  std::ostringstream key;
  key << std::hexfloat << "greedy:" << static_cast<int>(options.value) << ':'
      << options.grid_spacing << ':' << options.comm_range << ':' << options.refine_tolerance << ':'
      << options.control_weight;
  return context.Shared<GreedyPrecomputation>(key.str(), [&] {
    return std::make_shared<const GreedyPrecomputation>(context.WorldStepCoverage(),
                                                        context.scenario(), options);
  });
}

void GreedyPlanner::Setup(const sim::Scenario& scenario,
                          std::span<const Eigen::VectorXd> initial_states) {
  scenario_ = scenario;
  report_ = {};
  std::function<void(int, double)> on_site;
  if (context_.WantsProgress()) {
    on_site = [this](int placed, double objective) {
      context_.ReportProgress({"placing sites", placed, objective, 0.0});
    };
  }
  Deploy(*precomputation_, 0, initial_states, on_site);
  report_.iterations = scenario.NumSensors();  // one placement per site
  report_.objective_history = placement_.objective;
  if (!loop_.closed) return;
  predictive_grid_ = PredictiveGrid(scenario, context_.Coverage().Grid());
  schedule_ = ReplanSchedule(loop_.PeriodSteps(scenario), loop_.SpacingSteps(scenario), 1, true);
}

void GreedyPlanner::Deploy(const GreedyPrecomputation& precomputation, int step,
                           std::span<const Eigen::VectorXd> states,
                           const std::function<void(int, double)>& on_site) {
  const sim::Scenario& scenario = scenario_;
  const int n = static_cast<int>(states.size());
  std::vector<Eigen::Vector2d> starts;
  for (const Eigen::VectorXd& s : states) starts.push_back(s.head<2>());
  placement_ = precomputation.Place(scenario, starts, on_site);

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
  if (transit_ == Transit::kSeparated || (transit_ == Transit::kAuto && n >= kKeepApartSensors)) {
    // The most valuable site's vehicle moves first; the others keep clear of it.
    std::vector<int> priority(n);
    for (int j = 0; j < n; ++j) {
      priority[j] = placement_.vehicles[j] >= 0 ? placement_.vehicles[j] : vehicle_of_site[j];
    }
    keeper_.emplace(dynamics, radii, std::move(priority));
  }
  // The path flown so far stays; the rest is the contact-free rollout of the same feedback that
  // Act applies.
  planned_.resize(n);
  std::vector<Eigen::VectorXd> rolled(states.begin(), states.end());
  std::vector<Eigen::Vector2d> controls(n);
  for (int i = 0; i < n; ++i) {
    planned_[i].resize(step);
    planned_[i].push_back(rolled[i].head<2>());
  }
  for (int k = step; k < scenario.NumSteps(); ++k) {
    Controls(rolled, controls);
    for (int i = 0; i < n; ++i) {
      rolled[i] = dynamics[i].ad * rolled[i] + dynamics[i].bd * controls[i];
      planned_[i].push_back(rolled[i].head<2>());
    }
  }
  report_.max_constraint_violation = MaxSeparationViolation(assigned_sites_, radii);
}

void GreedyPlanner::Controls(std::span<const Eigen::VectorXd> states,
                             std::span<Eigen::Vector2d> controls) const {
  for (std::size_t i = 0; i < trackers_.size(); ++i) controls[i] = trackers_[i].Control(states[i]);
  if (keeper_) keeper_->Filter(states, controls);
}

void GreedyPlanner::ReplanOnBelief(const sim::Observation& observation) {
  // The predictive at the middle of every column block of the remaining horizon, each standing
  // for its block's world steps.
  const int k = observation.step;
  const int block =
      std::max(1, static_cast<int>(std::lround(kGreedyBlockSeconds / scenario_.time_step)));
  const int times = (scenario_.NumSteps() - k + block - 1) / block;
  const sim::FastCoverage predictive = ObservedPredictive(
      observation, predictive_grid_, StepTimes(scenario_, k, block, times), scenario_.seed);
  Deploy(precomputation_->Revalued(predictive, block, kGreedyReplanSpacing * options_.grid_spacing),
         k, observation.vehicle_states);
}

void GreedyPlanner::Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) {
  if (loop_.closed && schedule_.Due(observation)) ReplanOnBelief(observation);
  Controls(observation.vehicle_states, controls);
}

std::vector<Eigen::Vector2d> GreedyPlanner::PlannedPath(int vehicle) const {
  return planned_.at(vehicle);
}

namespace {

GreedyPlanner::Transit TransitOf(const std::string& choice) {
  if (choice == "separated") return GreedyPlanner::Transit::kSeparated;
  if (choice == "direct") return GreedyPlanner::Transit::kDirect;
  return GreedyPlanner::Transit::kAuto;
}

}  // namespace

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
       {"auto", "separated", "direct"},
       "separated: on the way to their sites the vehicles keep their FoVs apart, the first "
       "placed moving first and the others giving way; direct: each drives straight to its "
       "site, through the others; auto: separated from " +
           std::to_string(kKeepApartSensors) + " sensors on, else direct (as before issue 21)"}};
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
    return std::make_unique<GreedyPlanner>(context, options, TransitOf(values.Choice("transit")),
                                           ReadLoopSettings(values));
  };
  DeclareClosedLoop(entry);
  return entry;
}

}  // namespace trackcover::planners
