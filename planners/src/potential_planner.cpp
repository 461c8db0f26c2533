#include "potential_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

}  // namespace

PotentialPlanner::PotentialPlanner(const PlanningContext& context, PotentialGains gains)
    : context_(context), gains_(gains) {}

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
  top_speed_.clear();
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    fov_radii_.push_back(sensor.fov_radius);
    hull_radii_.push_back(sensor.hull_radius);
    position_rate_.push_back(sensor.dynamics.a.topRows(2));
    dynamics_.push_back(sim::Discretize(sensor.dynamics, scenario.time_step));
    top_speed_.push_back(TopSpeed(sensor.dynamics));
  }
}

Eigen::Vector2d PotentialPlanner::Attraction(int vehicle, int time_index,
                                             const Eigen::VectorXd& state) const {
  const PdfSummary& pdf = pdf_[time_index];
  if (pdf.peak <= 0.0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d s = state.head<2>();
  const Eigen::Vector2d to_goal = pdf.mean - s;
  const double reach = std::max(to_goal.norm(), gains_.goal_range * pdf.spread);
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  if (reach > 0.0) force += gains_.goal_gain * to_goal / reach;

  const double r = fov_radii_[vehicle];
  Eigen::Vector2d grad;
  context_.WorldStepCoverage().Pd(time_index, s, r, &grad);
  force += gains_.pd_gain * pdf.spread * grad / (pdf.peak * std::numbers::pi * r * r);

  const Eigen::Vector2d own_velocity = position_rate_[vehicle] * state;
  force += gains_.velocity_gain * (pdf.velocity - own_velocity) / top_speed_[vehicle];
  return Saturate(force);
}

Eigen::Vector2d PotentialPlanner::Repulsion(int vehicle,
                                            std::span<const Eigen::VectorXd> states) const {
  const Eigen::Vector2d s = states[vehicle].head<2>();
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
    const double gap = std::max(distance - body(vehicle) - body(l), kGapFloor);
    force += c_r / (gap * gap) * direction;
  }
  // The walls repel the hull with the same law, so no vehicle is pressed into them.
  const double h = hull_radii_[vehicle];
  auto wall = [&](double gap) {
    gap = std::max(gap - h, kGapFloor);
    return c_r / (gap * gap);
  };
  force.x() += wall(s.x() - region_.x_min) - wall(region_.x_max - s.x());
  force.y() += wall(s.y() - region_.y_min) - wall(region_.y_max - s.y());
  return force;
}

Eigen::Vector2d PotentialPlanner::LimitApproach(int vehicle,
                                                std::span<const Eigen::VectorXd> states,
                                                const Eigen::Vector2d& control) const {
  // The step's displacement is affine in the control: drift + C Bd u. Scale u by the largest
  // alpha in [0, 1] that keeps the approach to every other hull within its share of the gap.
  const sim::DiscreteDynamics& d = dynamics_[vehicle];
  const Eigen::VectorXd& state = states[vehicle];
  const Eigen::Vector2d s = state.head<2>();
  const Eigen::Vector2d drift = (d.ad * state).head<2>() - s;
  const Eigen::Vector2d push = (d.bd * control).head<2>();
  const double h = hull_radii_[vehicle];
  double alpha = 1.0;
  auto limit = [&](const Eigen::Vector2d& unit, double allowed) {
    const double pushed = push.dot(unit);
    if (pushed > 0.0) alpha = std::min(alpha, std::max(allowed - drift.dot(unit), 0.0) / pushed);
  };
  for (int l = 0; l < static_cast<int>(states.size()); ++l) {
    if (l == vehicle) continue;
    const Eigen::Vector2d toward = states[l].head<2>() - s;
    const double distance = toward.norm();
    if (distance <= 0.0) continue;
    limit(toward / distance, kApproachShare * std::max(distance - h - hull_radii_[l], 0.0));
  }
  // Walls do not move: up to half the gap to each.
  limit({-1.0, 0.0}, 0.5 * std::max(s.x() - region_.x_min - h, 0.0));
  limit({1.0, 0.0}, 0.5 * std::max(region_.x_max - s.x() - h, 0.0));
  limit({0.0, -1.0}, 0.5 * std::max(s.y() - region_.y_min - h, 0.0));
  limit({0.0, 1.0}, 0.5 * std::max(region_.y_max - s.y() - h, 0.0));
  return alpha * control;
}

void PotentialPlanner::Act(const sim::Observation& observation,
                           std::span<Eigen::Vector2d> controls) {
  // World-step coverage index j holds t_{j+1}; f_X(t_step + lookahead) is index step+L-1.
  const int last = static_cast<int>(pdf_.size()) - 1;
  const int time_index = std::clamp(observation.step + lookahead_steps_ - 1, 0, last);
  const auto& states = observation.vehicle_states;
  for (int i = 0; i < static_cast<int>(controls.size()); ++i) {
    const Eigen::Vector2d force = Attraction(i, time_index, states[i]) + Repulsion(i, states);
    controls[i] = LimitApproach(i, states, Saturate(force));
  }
}

PlannerEntry PotentialPlannerEntry() {
  PlannerEntry entry;
  entry.name = "potential";
  entry.summary =
      "reactive potential field (Ge & Cui 2002): pulled by the target pdf ahead of time, "
      "repelled by the other vehicles (c_r / gap^2)";
  // Defaults: the best mean J of FlyPlan on paper_fig5 over a gain grid on tuning seeds
  // 101-105 (docs/baselines.md gives the grid and the numbers).
  entry.params = {
      {"lookahead",
       ParamType::kDouble,
       "4",
       0.0,
       30.0,
       {},
       "s: the attraction uses f_X(t + lookahead), rounded to whole world steps"},
      {"goal_gain",
       ParamType::kDouble,
       "1",
       0.0,
       10.0,
       {},
       "long-range pull toward the pdf mean, in units of full control"},
      {"goal_range",
       ParamType::kDouble,
       "1",
       0.0,
       20.0,
       {},
       "within this many pdf spreads (sigma) of the mean the pull fades linearly to 0"},
      {"pd_gain",
       ParamType::kDouble,
       "1",
       0.0,
       100.0,
       {},
       "short-range pull up the gradient of P_d, normalised by the pdf's peak and spread"},
      {"velocity_gain",
       ParamType::kDouble,
       "1",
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
  entry.make = [](const PlanningContext& context, const ParamValues& values) {
    PotentialGains gains;
    gains.lookahead = values.Double("lookahead");
    gains.goal_gain = values.Double("goal_gain");
    gains.goal_range = values.Double("goal_range");
    gains.pd_gain = values.Double("pd_gain");
    gains.velocity_gain = values.Double("velocity_gain");
    gains.repulsion = values.Double("repulsion");
    gains.gap = values.Choice("repulsion_gap") == "fov" ? RepulsionGap::kFov : RepulsionGap::kHull;
    return std::make_unique<PotentialPlanner>(context, gains);
  };
  return entry;
}

}  // namespace trackcover::planners
