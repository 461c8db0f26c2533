#include "potential/potential_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "closed_loop/predictive.hpp"

namespace trackcover::planners {
namespace {

// Below this gap (m) the repulsion stops growing: it already saturates the control thousands of
// times over, and a floor keeps it finite when disks start overlapping (FoV gap).
constexpr double kGapFloor = 0.01;
// Largest share of the hull gap to another vehicle one step may close (see the header).
constexpr double kApproachShare = 1.0 / 3.0;

std::vector<PdfSummary> SummarisePdf(const sim::FastCoverage& coverage, double time_step) {
  const int count = coverage.NumTimes();
  std::vector<PdfSummary> pdf(count);
  for (int k = 0; k < count; ++k) {
    const sim::DensityGrid density = coverage.Density(k);
    if (density.values.empty() || density.Mass() <= 0.0) continue;
    pdf[k].mean = density.Mean();
    pdf[k].spread = std::max(std::sqrt(0.5 * density.Covariance().trace()), density.grid.cell);
    pdf[k].peak = *std::max_element(density.values.begin(), density.values.end());
  }
  for (int k = 0; k < count; ++k) {
    const int lo = std::max(k - 1, 0);
    const int hi = std::min(k + 1, count - 1);
    if (hi > lo) pdf[k].velocity = (pdf[hi].mean - pdf[lo].mean) / ((hi - lo) * time_step);
  }
  return pdf;
}

// Scales v down so that no component exceeds 1 (the control bound), keeping its direction.
Eigen::Vector2d Saturate(const Eigen::Vector2d& v) {
  const double largest = v.cwiseAbs().maxCoeff();
  return largest > 1.0 ? Eigen::Vector2d(v / largest) : v;
}

// Speed of the position after 10 s from rest at full control along x: b for a single
// integrator, the near-terminal speed for a damped double integrator.
double TopSpeed(const sim::VehicleDynamics& dynamics) {
  const sim::DiscreteDynamics ten_seconds = sim::Discretize(dynamics, 10.0);
  const Eigen::Vector2d u(1.0, 0.0);
  const Eigen::VectorXd s = ten_seconds.bd * u;
  const Eigen::VectorXd rate = dynamics.a * s + dynamics.b * u;
  return std::max(rate.head<2>().norm(), 1e-9);
}

// sqrt of the smaller eigenvalue of M^T M, in closed form for 2 x 2.
double SmallestSingularValue(const Eigen::Matrix2d& m) {
  const Eigen::Matrix2d g = m.transpose() * m;
  const double half_trace = 0.5 * g.trace();
  const double det = g(0, 0) * g(1, 1) - g(0, 1) * g(1, 0);
  const double root = std::sqrt(std::max(half_trace * half_trace - det, 0.0));
  return std::sqrt(std::max(half_trace - root, 0.0));
}

}  // namespace

PotentialPlanner::PotentialPlanner(const PlanningContext& context, PotentialGains gains,
                                   LoopSettings loop)
    : context_(context), gains_(gains), loop_(loop) {}

void PotentialPlanner::Setup(const sim::Scenario& scenario,
                             std::span<const Eigen::VectorXd> /*initial_states*/) {
  if (pdf_.empty()) {
    pdf_ = SummarisePdf(context_.WorldStepCoverage(), context_.scenario().time_step);
  }
  lookahead_steps_ = static_cast<int>(std::lround(gains_.lookahead / scenario.time_step));
  region_ = scenario.region;
  fov_radii_.clear();
  hull_radii_.clear();
  position_rate_.clear();
  dynamics_.clear();
  braking_.clear();
  top_speed_.clear();
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    fov_radii_.push_back(sensor.fov_radius);
    hull_radii_.push_back(sensor.hull_radius);
    position_rate_.push_back(sensor.dynamics.a.topRows(2));
    dynamics_.push_back(sim::Discretize(sensor.dynamics, scenario.time_step));
    top_speed_.push_back(TopSpeed(sensor.dynamics));
    // Acceleration of the position per unit control, C A B: zero for single integrators.
    const Eigen::Matrix2d accel = sensor.dynamics.a.topRows(2) * sensor.dynamics.b;
    const double weakest = SmallestSingularValue(accel);
    braking_.push_back(weakest > 1e-12 ? weakest : 0.0);
  }
  predictive_.reset();
  if (!loop_.closed) return;
  scenario_ = scenario;
  predictive_grid_ = PredictiveGrid(scenario, context_.Coverage().Grid());
  period_steps_ = loop_.PeriodSteps(scenario);
  schedule_ = ReplanSchedule(period_steps_, loop_.SpacingSteps(scenario), 1, true);
}

PotentialPlanner::Pdf PotentialPlanner::PdfAt(int step) const {
  if (predictive_) {
    // Stored until the next re-plan on the clock (or Tf).
    const int last = predictive_->NumTimes() - 1;
    const int j = std::clamp(step - predictive_from_, 0, last);
    return {&*predictive_, &predictive_pdf_[j], j};
  }
  // World-step coverage index j holds t_{j+1}; f_X(t_step + lookahead) is index step+L-1.
  const int last = static_cast<int>(pdf_.size()) - 1;
  const int j = std::clamp(step + lookahead_steps_ - 1, 0, last);
  return {&context_.WorldStepCoverage(), &pdf_[j], j};
}

void PotentialPlanner::ReplanOnBelief(const sim::Observation& observation) {
  // f_X(t_j + lookahead) for j = k .. the next re-plan on the clock (or Tf), none past Tf.
  const int k = observation.step;
  const int remaining = scenario_.NumSteps() - k;
  const int count = std::min(period_steps_, remaining);
  predictive_ =
      ObservedPredictive(observation, predictive_grid_,
                         StepTimes(scenario_, k + lookahead_steps_ - 1, 1, count), scenario_.seed);
  predictive_pdf_ = SummarisePdf(*predictive_, scenario_.time_step);
  predictive_from_ = k;
}

Eigen::Vector2d PotentialPlanner::Attraction(int vehicle, const Pdf& at,
                                             const Eigen::VectorXd& state) const {
  const PdfSummary& pdf = *at.summary;
  if (pdf.peak <= 0.0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d s = state.head<2>();
  const Eigen::Vector2d to_goal = pdf.mean - s;
  const double reach = std::max(to_goal.norm(), gains_.goal_range * pdf.spread);
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  if (reach > 0.0) force += gains_.goal_gain * to_goal / reach;

  const double r = fov_radii_[vehicle];
  Eigen::Vector2d grad;
  at.coverage->Pd(at.index, s, r, &grad);
  force += gains_.pd_gain * pdf.spread * grad / (pdf.peak * std::numbers::pi * r * r);

  const Eigen::Vector2d own_velocity = position_rate_[vehicle] * state;
  force += gains_.velocity_gain * (pdf.velocity - own_velocity) / top_speed_[vehicle];
  return Saturate(force);
}

double PotentialPlanner::StoppingDistance(int vehicle, const Eigen::VectorXd& state,
                                          const Eigen::Vector2d& unit) const {
  if (braking_[vehicle] <= 0.0) return 0.0;
  const double approach = (position_rate_[vehicle] * state).dot(unit);
  return approach > 0.0 ? approach * approach / (2.0 * braking_[vehicle]) : 0.0;
}

Eigen::Vector2d PotentialPlanner::Repulsion(int vehicle,
                                            std::span<const Eigen::VectorXd> states) const {
  const Eigen::VectorXd& state = states[vehicle];
  const Eigen::Vector2d s = state.head<2>();
  const double c_r = gains_.repulsion;
  auto body = [&](int i) {
    return gains_.gap == RepulsionGap::kFov ? std::max(fov_radii_[i], hull_radii_[i])
                                            : hull_radii_[i];
  };
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (int l = 0; l < static_cast<int>(states.size()); ++l) {
    if (l == vehicle) continue;
    const Eigen::Vector2d away = s - states[l].head<2>();
    const double distance = away.norm();
    // Coincident vehicles: split them along x by index, deterministically.
    const Eigen::Vector2d direction = distance > 0.0
                                          ? Eigen::Vector2d(away / distance)
                                          : Eigen::Vector2d(vehicle < l ? -1.0 : 1.0, 0.0);
    // Both momenta: each vehicle must stop its own part of the approach.
    const double stop =
        StoppingDistance(vehicle, state, -direction) + StoppingDistance(l, states[l], direction);
    const double gap = std::max(distance - body(vehicle) - body(l) - stop, kGapFloor);
    force += c_r / (gap * gap) * direction;
  }
  // The walls repel the hull with the same law, so no vehicle is pressed into them.
  const double h = hull_radii_[vehicle];
  auto wall = [&](double gap, const Eigen::Vector2d& toward) {
    gap = std::max(gap - h - StoppingDistance(vehicle, state, toward), kGapFloor);
    return c_r / (gap * gap);
  };
  force.x() += wall(s.x() - region_.x_min, {-1.0, 0.0}) - wall(region_.x_max - s.x(), {1.0, 0.0});
  force.y() += wall(s.y() - region_.y_min, {0.0, -1.0}) - wall(region_.y_max - s.y(), {0.0, 1.0});
  return force;
}

Eigen::Vector2d PotentialPlanner::LimitApproach(int vehicle,
                                                std::span<const Eigen::VectorXd> states,
                                                const Eigen::Vector2d& control) const {
  // The step's displacement is affine in the control: drift + C Bd u. Scale u by the largest
  // alpha in [0, 1] that keeps the approach to every other hull within its share of the gap.
  // Where the drift alone (a vehicle's momentum) already approaches too far, brake instead:
  // full control away from those neighbours (never for single integrators, which have none).
  const sim::DiscreteDynamics& d = dynamics_[vehicle];
  const Eigen::VectorXd& state = states[vehicle];
  const Eigen::Vector2d s = state.head<2>();
  const Eigen::Vector2d drift = (d.ad * state).head<2>() - s;
  const Eigen::Vector2d push = (d.bd * control).head<2>();
  const double h = hull_radii_[vehicle];
  double alpha = 1.0;
  Eigen::Vector2d brake = Eigen::Vector2d::Zero();
  auto limit = [&](const Eigen::Vector2d& unit, double allowed) {
    const double excess = drift.dot(unit) - allowed;
    if (excess > 0.0) brake -= excess * unit;
    const double pushed = push.dot(unit);
    if (pushed > 0.0) alpha = std::min(alpha, std::max(allowed - drift.dot(unit), 0.0) / pushed);
  };
  for (int l = 0; l < static_cast<int>(states.size()); ++l) {
    if (l == vehicle) continue;
    const Eigen::Vector2d toward = states[l].head<2>() - s;
    const double distance = toward.norm();
    if (distance <= 0.0) continue;
    const Eigen::Vector2d unit = toward / distance;
    const double gap = distance - h - hull_radii_[l] - StoppingDistance(vehicle, state, unit) -
                       StoppingDistance(l, states[l], -unit);
    limit(unit, kApproachShare * std::max(gap, 0.0));
  }
  // Walls do not move: up to half the gap to each.
  auto wall = [&](double gap, const Eigen::Vector2d& unit) {
    limit(unit, 0.5 * std::max(gap - h - StoppingDistance(vehicle, state, unit), 0.0));
  };
  wall(s.x() - region_.x_min, {-1.0, 0.0});
  wall(region_.x_max - s.x(), {1.0, 0.0});
  wall(s.y() - region_.y_min, {0.0, -1.0});
  wall(region_.y_max - s.y(), {0.0, 1.0});
  if (brake.squaredNorm() > 0.0) return Saturate(brake / brake.cwiseAbs().maxCoeff());
  return alpha * control;
}

void PotentialPlanner::Act(const sim::Observation& observation,
                           std::span<Eigen::Vector2d> controls) {
  if (loop_.closed && schedule_.Due(observation)) ReplanOnBelief(observation);
  const Pdf pdf = PdfAt(observation.step);
  const auto& states = observation.vehicle_states;
  for (int i = 0; i < static_cast<int>(controls.size()); ++i) {
    const Eigen::Vector2d force = Attraction(i, pdf, states[i]) + Repulsion(i, states);
    controls[i] = LimitApproach(i, states, Saturate(force));
  }
}

PlannerEntry PotentialPlannerEntry() {
  PlannerEntry entry;
  entry.name = "potential";
  entry.summary =
      "reactive potential field (Ge & Cui 2002): pulled by the target pdf ahead of time, "
      "repelled by the other vehicles (c_r / gap^2)";
  // Gain defaults: the best mean J of FlyPlan on paper_fig5 (repulsion_gap hull) in a
  // three-stage search on tuning seeds 101-120, disjoint from the reported seeds 1-20; the
  // optimum is flat (docs/baselines.md, `bench_baseline_table --tuning`).
  entry.params = {
      {"lookahead",
       ParamType::kDouble,
       "0.5",
       0.0,
       30.0,
       {},
       "s: the attraction uses f_X(t + lookahead), rounded to whole world steps"},
      {"goal_gain",
       ParamType::kDouble,
       "4",
       0.0,
       10.0,
       {},
       "pull toward the pdf mean: goal_gain min(1, distance / (goal_range sigma)) in units of "
       "full control (the attraction is capped at full control)"},
      {"goal_range",
       ParamType::kDouble,
       "2.66667",
       0.0,
       20.0,
       {},
       "within this many pdf spreads (sigma) of the mean the pull fades linearly to 0"},
      {"pd_gain",
       ParamType::kDouble,
       "4.5",
       0.0,
       100.0,
       {},
       "short-range pull up the gradient of P_d, normalised by the pdf's peak and spread"},
      {"velocity_gain",
       ParamType::kDouble,
       "1.5",
       0.0,
       10.0,
       {},
       "Ge & Cui's relative-velocity term: matches the pdf mean's velocity (0: off)"},
      {"repulsion",
       ParamType::kDouble,
       "1",
       0.0,
       1e6,
       {},
       "c_r of f_r = -c_r / gap^2 between vehicles and from the walls (the paper's value: 1)"},
      {"repulsion_gap",
       ParamType::kChoice,
       "hull",
       std::nullopt,
       std::nullopt,
       {"hull", "fov"},
       "gap the repulsion measures: between hull surfaces, or between FoV disks (keeps FoVs "
       "apart, a soft FoV-separation constraint)"}};
  entry.needs = [](const sim::Scenario& scenario, const ParamValues&) {
    return PrecomputationNeeds{{scenario.NumSteps()}, {}};  // the world's marginals
  };
  entry.make = [](const PlanningContext& context, const ParamValues& values) {
    context.WorldStepCoverage();  // shared precomputation: built here, not in Setup's time
    PotentialGains gains;
    gains.lookahead = values.Double("lookahead");
    gains.goal_gain = values.Double("goal_gain");
    gains.goal_range = values.Double("goal_range");
    gains.pd_gain = values.Double("pd_gain");
    gains.velocity_gain = values.Double("velocity_gain");
    gains.repulsion = values.Double("repulsion");
    gains.gap = values.Choice("repulsion_gap") == "fov" ? RepulsionGap::kFov : RepulsionGap::kHull;
    return std::make_unique<PotentialPlanner>(context, gains, ReadLoopSettings(values));
  };
  DeclareClosedLoop(entry);
  return entry;
}

}  // namespace trackcover::planners
