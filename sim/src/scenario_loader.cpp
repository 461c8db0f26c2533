#include "trackcover/sim/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

#include "trackcover/sim/input_files.hpp"
#include "trackcover/sim/resources.hpp"
#include "yaml_reader.hpp"

namespace trackcover::sim {
namespace {

// Times in the file are decimal literals, so interval boundaries and tf - t0 = K dt only hold
// up to rounding; these tolerances absorb that and nothing more.
constexpr double kTimeTolerance = 1e-9;       // absolute, on interval boundaries
constexpr double kStepTolerance = 1e-9;       // relative, on (tf - t0) / time_step
constexpr double kSymmetryTolerance = 1e-12;  // relative, on the covariance
constexpr const char* kTargetLimitReason =
    "each target is a track flown through every step and, in closed loop, a belief updated "
    "with every look";

std::string Fmt(double value) {
  return DescribeNumber(value);
}

std::string Point(const Eigen::Vector2d& p) {
  return "(" + Fmt(p.x()) + ", " + Fmt(p.y()) + ")";
}

double Positive(const YamlValue& value) {
  const double x = value.AsNumber();
  if (!(x > 0.0)) value.Fail("must be > 0, got " + Fmt(x));
  return x;
}

double NonNegative(const YamlValue& value) {
  const double x = value.AsNumber();
  if (!(x >= 0.0)) value.Fail("must be >= 0, got " + Fmt(x));
  return x;
}

std::string Choice(const YamlValue& value, const std::vector<std::string>& choices) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  if (!value.IsScalar()) value.Fail("expected one of " + list + ", got " + value.Describe());
  const std::string text = value.AsString();
  if (std::find(choices.begin(), choices.end(), text) == choices.end()) {
    value.Fail("expected one of " + list + ", got " + value.Describe());
  }
  return text;
}

Region ReadRegion(const YamlValue& value) {
  YamlMap map(value, {"x_min", "x_max", "y_min", "y_max"});
  Region region;
  region.x_min = map.Required("x_min").AsNumber();
  const YamlValue x_max = map.Required("x_max");
  region.x_max = x_max.AsNumber();
  if (!(region.x_max > region.x_min)) {
    x_max.Fail("must be greater than x_min = " + Fmt(region.x_min) + ", got " + Fmt(region.x_max));
  }
  region.y_min = map.Required("y_min").AsNumber();
  const YamlValue y_max = map.Required("y_max");
  region.y_max = y_max.AsNumber();
  if (!(region.y_max > region.y_min)) {
    y_max.Fail("must be greater than y_min = " + Fmt(region.y_min) + ", got " + Fmt(region.y_max));
  }
  map.Finish();
  return region;
}

void ReadHorizon(const YamlValue& value, Scenario& scenario) {
  YamlMap map(value, {"t0", "tf"});
  scenario.t0 = map.Required("t0").AsNumber();
  const YamlValue tf = map.Required("tf");
  scenario.tf = tf.AsNumber();
  if (!(scenario.tf > scenario.t0)) {
    tf.Fail("must be greater than t0 = " + Fmt(scenario.t0) + ", got " + Fmt(scenario.tf));
  }
  map.Finish();
}

void ReadTimeStep(const YamlValue& value, Scenario& scenario) {
  scenario.time_step = Positive(value);
  const double span = scenario.tf - scenario.t0;
  const double steps = span / scenario.time_step;
  const double rounded = std::round(steps);
  if (steps < 1.0 - kStepTolerance) {
    value.Fail("is longer than the horizon tf - t0 = " + Fmt(span));
  }
  if (std::abs(steps - rounded) > kStepTolerance * steps) {
    value.Fail("the horizon tf - t0 = " + Fmt(span) + " is not an integer number of time steps (" +
               Fmt(span) + " / " + Fmt(scenario.time_step) + " = " + Fmt(steps) + ")");
  }
  if (rounded > limits::kMaxSteps) {
    value.Fail("gives " + Fmt(rounded) + " steps over the horizon, more than " +
               Fmt(limits::kMaxSteps));
  }
}

enum class Quantity { kHeading, kSpeed };

ScalarDistribution ReadDistribution(const YamlValue& value, Quantity quantity) {
  YamlMap map = YamlMap::AnyKeys(value);  // keys depend on `distribution`
  const std::string kind = Choice(map.Required("distribution"), {"uniform", "truncated_normal"});
  const bool is_angle = quantity == Quantity::kHeading;
  auto read = [&](const char* key) {
    const YamlValue v = map.Required(key);
    return std::pair<YamlValue, double>(v, is_angle ? v.AsAngle() : v.AsNumber());
  };
  double mean = 0.0;
  double sd = 1.0;
  if (kind == "uniform") {
    map.Restrict({"distribution", "low", "high"}, "for distribution: uniform");
  } else {
    map.Restrict({"distribution", "mean", "sd", "low", "high"},
                 "for distribution: truncated_normal");
    mean = read("mean").second;
    const auto [sd_value, sd_number] = read("sd");
    sd = sd_number;
    if (!(sd > 0.0)) sd_value.Fail("must be > 0, got " + Fmt(sd));
  }
  const auto [low_value, low] = read("low");
  if (quantity == Quantity::kSpeed && !(low >= 0.0)) {
    low_value.Fail("a speed must be >= 0, got " + Fmt(low));
  }
  const auto [high_value, high] = read("high");
  if (!(high >= low)) high_value.Fail("must be >= low = " + Fmt(low) + ", got " + Fmt(high));
  if (is_angle && high - low > 2.0 * std::numbers::pi) {
    high_value.Fail("the heading support [" + Fmt(low) + ", " + Fmt(high) + "] is wider than 2 pi");
  }
  if (kind == "truncated_normal" &&
      !(std::isfinite((low - mean) / sd) && std::isfinite((high - mean) / sd))) {
    // Any finite distance in sd is computed (normal_tail.hpp); an infinite one is not a pdf.
    map.Required("sd").Fail(
        "is too small for the support: (low - mean) / sd or (high - mean) "
        "/ sd overflows, got sd = " +
        Fmt(sd));
  }
  map.Finish();
  return kind == "uniform" ? ScalarDistribution::Uniform(low, high)
                           : ScalarDistribution::TruncatedNormal(mean, sd, low, high);
}

Eigen::Matrix2d ReadCovariance(const YamlValue& value) {
  Eigen::Matrix2d c = value.AsMatrix(2, 2);
  const double scale = c.cwiseAbs().maxCoeff();
  if (std::abs(c(0, 1) - c(1, 0)) > kSymmetryTolerance * scale) {
    value.Fail("must be symmetric, got [0][1] = " + Fmt(c(0, 1)) + " and [1][0] = " + Fmt(c(1, 0)));
  }
  // Make it exactly symmetric so the Cholesky factor downstream sees what was meant.
  c(0, 1) = c(1, 0) = 0.5 * (c(0, 1) + c(1, 0));
  const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  if (!(c(0, 0) > 0.0) || !(det > 0.0)) {
    value.Fail("must be positive definite, got [[" + Fmt(c(0, 0)) + ", " + Fmt(c(0, 1)) + "], [" +
               Fmt(c(1, 0)) + ", " + Fmt(c(1, 1)) + "]] (determinant " + Fmt(det) + ")");
  }
  return c;
}

// `locations` gets each interval's place, for checks after loading. An item of `targets:` may
// also say how many iid copies of the model it stands for (`count`).
TargetGroup ReadTarget(const YamlValue& value, bool in_list, double t0, double tf,
                       std::map<std::string, SourceLocation>& locations) {
  YamlMap map(value, in_list ? std::vector<std::string>{"count", "initial_position", "intervals"}
                             : std::vector<std::string>{"initial_position", "intervals"});
  TargetGroup group;
  group.key_path = value.Path();
  locations[value.Path()] = value.Where();
  if (in_list) {
    if (const auto count = map.Optional("count")) {
      const std::uint64_t c = count->AsUnsigned();
      if (c < 1) count->Fail("must be at least 1, got 0");
      if (!(static_cast<double>(c) <= limits::kMaxTargets)) {
        count->Fail("must be at most " + Fmt(limits::kMaxTargets) + ", got " +
                    Fmt(static_cast<double>(c)) + " (" + kTargetLimitReason + ")");
      }
      group.count = static_cast<int>(c);
      locations[count->Path()] = count->Where();
    }
  }
  TargetModel& target = group.model;
  {
    YamlMap initial(map.Required("initial_position"), {"mean", "covariance"});
    target.initial_mean = initial.Required("mean").AsVector2();
    const YamlValue covariance = initial.Required("covariance");
    locations[covariance.Path()] = covariance.Where();
    target.initial_covariance = ReadCovariance(covariance);
    initial.Finish();
  }
  const YamlValue intervals = map.Required("intervals");
  const auto items = intervals.AsList();
  if (items.empty()) intervals.Fail("expected a non-empty list of maneuvering intervals");
  double expected_start = t0;
  for (std::size_t k = 0; k < items.size(); ++k) {
    YamlMap interval_map(items[k], {"start", "end", "heading", "speed"});
    locations[items[k].Path()] = items[k].Where();
    const YamlValue start_value = interval_map.Required("start");
    const double start = start_value.AsNumber();
    if (std::abs(start - expected_start) > kTimeTolerance) {
      if (k == 0) {
        start_value.Fail("the first interval must start at t0 = " + Fmt(t0) + ", got " +
                         Fmt(start));
      }
      start_value.Fail(std::string(start > expected_start ? "gap" : "overlap") +
                       ": this interval starts at " + Fmt(start) +
                       " but the previous one ends at " + Fmt(expected_start) +
                       " (intervals must be an exact cover of (t0, tf])");
    }
    const YamlValue end_value = interval_map.Required("end");
    const double end = end_value.AsNumber();
    if (!(end - expected_start > kTimeTolerance)) {
      end_value.Fail("must be greater than start = " + Fmt(start) + ", got " + Fmt(end));
    }
    const bool last = k + 1 == items.size();
    if (!last && end > tf + kTimeTolerance) {
      end_value.Fail("ends after tf = " + Fmt(tf) + ", got " + Fmt(end));
    }
    if (last && std::abs(end - tf) > kTimeTolerance) {
      end_value.Fail("the last interval must end at tf = " + Fmt(tf) + ", got " + Fmt(end));
    }
    ManeuverInterval interval;
    // Snap to the neighbours so the cover is exact in floating point, not just within 1e-9.
    interval.start = expected_start;
    interval.end = last ? tf : end;
    interval.heading = ReadDistribution(interval_map.Required("heading"), Quantity::kHeading);
    interval.speed = ReadDistribution(interval_map.Required("speed"), Quantity::kSpeed);
    interval_map.Finish();
    target.intervals.push_back(interval);
    expected_start = interval.end;
  }
  map.Finish();
  return group;
}

// `target:` (one model) or `targets:` (a non-empty list of them, each with an optional count),
// exactly one of the two.
std::vector<TargetGroup> ReadTargets(YamlMap& root, Scenario& scenario) {
  const std::optional<YamlValue> one = root.Optional("target");
  const std::optional<YamlValue> list = root.Optional("targets");
  if (one && list) {
    list->Fail("give either target (one model) or targets (a list of models), not both");
  }
  if (!one && !list) {
    root.Self().Fail("missing required key 'target' (one target model) or 'targets' (a list)");
  }
  const YamlValue& value = one ? *one : *list;
  scenario.locations[one ? "target" : "targets"] = value.Where();
  std::vector<TargetGroup> groups;
  if (one) {
    groups.push_back(ReadTarget(*one, false, scenario.t0, scenario.tf, scenario.locations));
    return groups;
  }
  if (!list->IsList() || list->AsList().empty()) {
    list->Fail("expected a non-empty list of target models, got " + list->Describe());
  }
  double total = 0.0;
  for (const YamlValue& item : list->AsList()) {
    groups.push_back(ReadTarget(item, true, scenario.t0, scenario.tf, scenario.locations));
    total += groups.back().count;
    if (total > limits::kMaxTargets) {
      item.Fail("brings the targets to " + Fmt(total) + ", more than the limit of " +
                Fmt(limits::kMaxTargets) + " (" + kTargetLimitReason + ")");
    }
  }
  return groups;
}

// The particle belief a run keeps of each target when its planner or its rendering asks.
BeliefSettings ReadBelief(const YamlValue& value,
                          std::map<std::string, SourceLocation>& locations) {
  YamlMap map(value, {"particles", "resample_threshold"});
  BeliefSettings belief;
  if (const auto particles = map.Optional("particles")) {
    const std::uint64_t n = particles->AsUnsigned();
    if (n < 1) particles->Fail("must be at least 1, got 0");
    if (!(static_cast<double>(n) <= limits::kMaxBeliefParticles)) {
      particles->Fail("must be at most " + Fmt(limits::kMaxBeliefParticles) + " per target, got " +
                      Fmt(static_cast<double>(n)));
    }
    belief.particles = static_cast<int>(n);
    locations[particles->Path()] = particles->Where();
  }
  if (const auto threshold = map.Optional("resample_threshold")) {
    const double f = threshold->AsNumber();
    if (!(f > 0.0 && f <= 1.0)) {
      threshold->Fail(
          "must be in (0, 1] (resample when the effective sample size falls below "
          "this fraction of the particles), got " +
          Fmt(f));
    }
    belief.resample_threshold = f;
  }
  map.Finish();
  return belief;
}

// What a vehicle model is checked against: the scenario's horizon, step and region, and the
// group's hull (resources.hpp, "Vehicles").
struct VehicleLimits {
  double horizon = 0.0;  // tf - t0
  double time_step = 0.0;
  double start_radius = 0.0;  // the largest |p| of a start in the region
  double hull_radius = 0.0;
};

// Refuses a model whose state could grow beyond what the horizon tolerates, that no feedback
// can stabilise, or that would move too far per world step for Box2D; `a_value` is null for
// the integrator models (their A is stable by construction), `speed_value` the key that sets
// the top speed (max_speed, max_accel or B).
void CheckVehicle(const VehicleDynamics& dynamics, const VehicleLimits& vehicle,
                  const YamlValue* a_value, const YamlValue& speed_value) {
  if (a_value) {
    const double rate = GrowthRate(dynamics);
    const double growth = std::exp(std::max(rate, 0.0) * vehicle.horizon);
    if (!(growth <= limits::kMaxStateGrowth)) {
      a_value->Fail("has an eigenvalue with real part " + DescribeCount(rate) +
                    " 1/s: the state could grow by exp(" + DescribeCount(rate) + " x " +
                    Fmt(vehicle.horizon) + " s) = " + DescribeCount(growth) +
                    " over the horizon, more than the limit of " +
                    DescribeCount(limits::kMaxStateGrowth) +
                    " (an unstable vehicle runs away from its plan and out of Box2D's reach); "
                    "make A stable, or shorten the horizon");
    }
    if (const auto mode = UnsteerableUnstableMode(dynamics)) {
      a_value->Fail(
          "its unstable eigenvalue " + DescribeCount(mode->real()) +
          (mode->imag() != 0.0 ? " + " + DescribeCount(mode->imag()) + "i" : std::string()) +
          " is out of B's reach (rank [A - lambda I, B] < nx): no input holds the vehicle "
          "against it, and the Riccati recursion of the planners' LQR diverges along it");
    }
    const DiscreteDynamics discrete = Discretize(dynamics, vehicle.time_step);
    if (!discrete.ad.allFinite() || !discrete.bd.allFinite()) {
      a_value->Fail("its discretisation over time_step = " + Fmt(vehicle.time_step) +
                    " s, exp([[A, B], [0, 0]] dt), is not finite");
    }
  }
  // Box2D sub-steps per world step: one moves a hull at most min(its diameter, 1 m).
  const double speed = TopSpeedBound(dynamics, vehicle.horizon, vehicle.start_radius);
  const double per_substep = std::min(2.0 * vehicle.hull_radius, 1.0);
  const double substeps = std::ceil(speed * vehicle.time_step / per_substep);
  if (!(substeps <= limits::kMaxSubStepsPerStep)) {
    speed_value.Fail("gives the vehicle a top speed of up to " + DescribeCount(speed) + " m/s, " +
                     DescribeCount(speed * vehicle.time_step) + " m per time step of " +
                     Fmt(vehicle.time_step) + " s: " + DescribeCount(substeps) +
                     " Box2D sub-steps of at most " + Fmt(per_substep) +
                     " m (min(hull diameter, 1 m)) per step, more than the limit of " +
                     DescribeCount(limits::kMaxSubStepsPerStep) +
                     "; make the vehicle slower, or use a shorter time_step");
  }
}

VehicleDynamics ReadDynamics(const YamlValue& value, const VehicleLimits& vehicle) {
  YamlMap map = YamlMap::AnyKeys(value);  // keys depend on `model`
  const std::string model =
      Choice(map.Required("model"), {"single_integrator", "double_integrator", "lti"});
  VehicleDynamics dynamics;
  if (model == "single_integrator") {
    map.Restrict({"model", "max_speed"}, "for model: single_integrator");
    const YamlValue max_speed = map.Required("max_speed");
    dynamics = VehicleDynamics::SingleIntegrator(Positive(max_speed));
    CheckVehicle(dynamics, vehicle, nullptr, max_speed);
  } else if (model == "double_integrator") {
    map.Restrict({"model", "max_accel", "damping"}, "for model: double_integrator");
    const YamlValue max_accel_value = map.Required("max_accel");
    const double max_accel = Positive(max_accel_value);
    const double damping = NonNegative(map.Required("damping"));
    dynamics = VehicleDynamics::DoubleIntegrator(max_accel, damping);
    CheckVehicle(dynamics, vehicle, nullptr, max_accel_value);
  } else {
    map.Restrict({"model", "A", "B"}, "for model: lti");
    const YamlValue a_value = map.Required("A");
    if (!a_value.IsList() || a_value.Raw().size() < 2) {
      a_value.Fail(
          "expected a square nx x nx matrix with nx >= 2 (a list of nx lists of nx "
          "numbers), got " +
          a_value.Describe());
    }
    // Checked before the rows are read: the checks below and the planners cost nx^3.
    if (a_value.Raw().size() > static_cast<std::size_t>(limits::kMaxStateDim)) {
      a_value.Fail("has " + std::to_string(a_value.Raw().size()) + " rows: a state of more than " +
                   std::to_string(limits::kMaxStateDim) +
                   " dimensions is beyond the limit (eigenvalues, matrix exponentials and the "
                   "planners' Riccati recursion cost nx^3 per vehicle)");
    }
    const int nx = static_cast<int>(a_value.Raw().size());
    Eigen::MatrixXd a = a_value.AsMatrix(nx, nx);
    const YamlValue b_value = map.Required("B");
    Eigen::MatrixXd b = b_value.AsMatrix(nx, 2);
    dynamics = VehicleDynamics::General(std::move(a), std::move(b));
    CheckVehicle(dynamics, vehicle, &a_value, b_value);
  }
  map.Finish();
  return dynamics;
}

// An explicit start already accepted, kept to reject later ones whose hulls would overlap.
struct PlacedHull {
  Eigen::Vector2d position;
  double radius;
  std::string path;
};

void CheckExplicitPosition(const YamlValue& value, const Eigen::Vector2d& p, double hull,
                           const Region& region, const std::vector<PlacedHull>& placed) {
  if (!region.Contains(p)) {
    value.Fail("position " + Point(p) + " is outside the region x in [" + Fmt(region.x_min) + ", " +
               Fmt(region.x_max) + "], y in [" + Fmt(region.y_min) + ", " + Fmt(region.y_max) +
               "]");
  }
  // Box2D would push a hull that crosses a wall or another hull at the first step, so the
  // start would not be the one asked for.
  if (p.x() - hull < region.x_min || p.x() + hull > region.x_max || p.y() - hull < region.y_min ||
      p.y() + hull > region.y_max) {
    value.Fail("the hull (radius " + Fmt(hull) + ") at " + Point(p) +
               " crosses the region's boundary; keep it at least hull_radius inside");
  }
  for (const auto& other : placed) {
    if ((p - other.position).norm() < hull + other.radius) {
      value.Fail("the hull at " + Point(p) + " overlaps the hull at " + Point(other.position) +
                 " (" + other.path + ")");
    }
  }
}

std::vector<SensorSpec> ReadSensors(const YamlValue& value, const Scenario& scenario) {
  const Region& region = scenario.region;
  const auto groups = value.AsList();
  if (groups.empty()) value.Fail("expected a non-empty list of sensor groups");
  std::vector<SensorSpec> sensors;
  std::vector<PlacedHull> placed;
  for (const auto& group : groups) {
    YamlMap map(group, {"count", "fov_radius", "detection_probability", "false_alarm_rate",
                        "hull_radius", "dynamics", "initial_positions"});
    const YamlValue count_value = map.Required("count");
    const std::uint64_t count = count_value.AsUnsigned();
    if (count < 1) count_value.Fail("must be at least 1, got 0");
    // Checked per group, before expanding it: 10^7 vehicles would take gigabytes to list.
    const double total = static_cast<double>(sensors.size()) + static_cast<double>(count);
    if (total > limits::kMaxSensors) {
      count_value.Fail("brings the vehicles to " + Fmt(total) + ", more than the limit of " +
                       Fmt(limits::kMaxSensors) +
                       " (start placement compares every pair); use fewer or smaller groups");
    }
    SensorSpec spec;
    spec.fov_radius = Positive(map.Required("fov_radius"));
    if (const auto pd = map.Optional("detection_probability")) {
      spec.detection_probability = pd->AsNumber();
      if (!(spec.detection_probability >= 0.0 && spec.detection_probability <= 1.0)) {
        pd->Fail("must be a probability in [0, 1], got " + Fmt(spec.detection_probability));
      }
    }
    if (const auto rate = map.Optional("false_alarm_rate")) {
      spec.false_alarm_rate = NonNegative(*rate);
      if (!(spec.false_alarm_rate <= limits::kMaxFalseAlarmRate)) {
        rate->Fail("must be at most " + Fmt(limits::kMaxFalseAlarmRate) +
                   " false detections per step, got " + Fmt(spec.false_alarm_rate) +
                   " (beyond it a sensor reports at practically every step, and each false "
                   "alarm is a recorded event)");
      }
    }
    const std::optional<YamlValue> hull = map.Optional("hull_radius");
    if (hull) {
      spec.hull_radius = Positive(*hull);
      if (spec.hull_radius < limits::kMinHullRadius) {
        hull->Fail("must be at least " + Fmt(limits::kMinHullRadius) + " m, got " +
                   Fmt(spec.hull_radius) +
                   " (Box2D resolves contacts only to 0.005 m, and a sub-step moves a hull at "
                   "most its diameter)");
      }
    }
    VehicleLimits vehicle_limits;
    vehicle_limits.horizon = scenario.tf - scenario.t0;
    vehicle_limits.time_step = scenario.time_step;
    vehicle_limits.start_radius =
        std::max(std::hypot(region.x_min, region.y_min), std::hypot(region.x_max, region.y_max));
    vehicle_limits.start_radius =
        std::max({vehicle_limits.start_radius, std::hypot(region.x_min, region.y_max),
                  std::hypot(region.x_max, region.y_min)});
    vehicle_limits.hull_radius = spec.hull_radius;
    spec.dynamics = ReadDynamics(map.Required("dynamics"), vehicle_limits);

    const YamlValue positions = map.Required("initial_positions");
    const std::string expected = "expected the string 'uniform' or a list of " +
                                 std::to_string(count) + " [x, y] positions (one per vehicle)";
    if (positions.IsScalar()) {
      if (positions.AsString() != "uniform")
        positions.Fail(expected + ", got " + positions.Describe());
      // A uniform start keeps the hull inside the walls (InitialPositions): the region must be
      // wider and taller than the hull, whatever the seed.
      if (!(region.Width() > 2.0 * spec.hull_radius) ||
          !(region.Height() > 2.0 * spec.hull_radius)) {
        const std::string what = "uniform starts need the region (" + Fmt(region.Width()) + " x " +
                                 Fmt(region.Height()) +
                                 " m) wider and taller than a hull's diameter, " +
                                 Fmt(2.0 * spec.hull_radius) + " m";
        if (hull) hull->Fail(what + ": use a smaller hull_radius or a larger region");
        positions.Fail(what + " (the default hull_radius " + Fmt(spec.hull_radius) +
                       " m): set a smaller hull_radius or a larger region");
      }
      for (std::uint64_t i = 0; i < count; ++i) sensors.push_back(spec);
    } else if (positions.IsList()) {
      const auto items = positions.AsList(
          count, "[x, y] positions (one per vehicle, count = " + std::to_string(count) + ")");
      for (const auto& item : items) {
        const Eigen::Vector2d p = item.AsVector2();
        CheckExplicitPosition(item, p, spec.hull_radius, region, placed);
        placed.push_back(PlacedHull{p, spec.hull_radius, item.Path()});
        SensorSpec vehicle = spec;
        vehicle.initial_position = p;
        sensors.push_back(vehicle);
      }
    } else {
      positions.Fail(expected + ", got " + positions.Describe());
    }
    map.Finish();
  }
  return sensors;
}

PlannerSpec ReadPlanner(const YamlValue& value) {
  YamlMap map(value, {"name", "params"});
  PlannerSpec planner;
  planner.where = value.Where();
  const YamlValue name = map.Required("name");
  planner.name = name.AsString();
  if (planner.name.empty()) name.Fail("expected a planner name, got the empty string");
  if (const auto params = map.Optional("params")) {
    YamlMap params_map = YamlMap::AnyKeys(*params);
    for (const auto& [key, param] : params_map.Entries()) {
      planner.params.push_back(PlannerParam{key, param.AsScalarText(), param.Where()});
    }
  }
  map.Finish();
  return planner;
}

CoverageGridSpec ReadCoverage(const YamlValue& value,
                              std::map<std::string, SourceLocation>& locations) {
  YamlMap map(value, {"cell_size", "margin"});
  CoverageGridSpec coverage;
  if (const auto cell = map.Optional("cell_size")) {
    coverage.cell_size = Positive(*cell);
    locations[cell->Path()] = cell->Where();
  }
  if (const auto margin = map.Optional("margin")) {
    coverage.margin = NonNegative(*margin);
    locations[margin->Path()] = margin->Where();
  }
  map.Finish();
  return coverage;
}

}  // namespace

Scenario LoadScenarioText(const std::string& yaml_text, const std::string& name) {
  const YamlValue document = ParseYamlDocument(yaml_text, name);
  YamlMap root(document, {"name", "description", "seed", "region", "horizon", "time_step", "target",
                          "targets", "sensors", "planner", "coverage", "belief"});
  Scenario scenario;
  scenario.source_file = name;
  const YamlValue name_value = root.Required("name");
  scenario.name = name_value.AsString();
  if (scenario.name.empty()) name_value.Fail("expected a scenario name, got the empty string");
  if (const auto description = root.Optional("description")) {
    scenario.description = description->AsString();
  }
  scenario.seed = root.Required("seed").AsUnsigned();
  const auto located = [&](const char* key) {
    const YamlValue value = root.Required(key);
    scenario.locations[key] = value.Where();
    return value;
  };
  scenario.region = ReadRegion(located("region"));
  ReadHorizon(located("horizon"), scenario);
  ReadTimeStep(located("time_step"), scenario);
  scenario.targets = ReadTargets(root, scenario);
  scenario.sensors = ReadSensors(located("sensors"), scenario);
  scenario.planner = ReadPlanner(root.Required("planner"));
  if (const auto coverage = root.Optional("coverage")) {
    scenario.coverage = ReadCoverage(*coverage, scenario.locations);
  }
  if (const auto belief = root.Optional("belief")) {
    scenario.locations["belief"] = belief->Where();
    scenario.belief = ReadBelief(*belief, scenario.locations);
  }
  root.Finish();
  // Last, once every size is known: refuses what would not fit in memory or time.
  CheckScenarioResources(scenario);
  return scenario;
}

std::string ReadScenarioBytes(const std::string& path) {
  const auto max_bytes = static_cast<std::size_t>(limits::kMaxScenarioFileBytes);
  BoundedRead read = ReadAtMost(path, max_bytes);
  const auto reason = [&read] {
    return read.error != 0 ? std::string(std::strerror(read.error)) : "unknown error";
  };
  switch (read.status) {
    case BoundedRead::Status::kOk:
      return std::move(read.bytes);
    case BoundedRead::Status::kCannotOpen:
      throw ScenarioError(SourceLocation{path, 0, 0}, "",
                          "cannot open the scenario file: " + reason());
    case BoundedRead::Status::kCannotRead:
      throw ScenarioError(SourceLocation{path, 0, 0}, "",
                          "cannot read the scenario file: " + reason());
    case BoundedRead::Status::kTooLarge:
      break;
  }
  throw ScenarioError(SourceLocation{path, 0, 0}, "",
                      "the scenario file is larger than the limit of " +
                          DescribeByteLimit(limits::kMaxScenarioFileBytes) +
                          " (a real scenario is a few kB; reading stopped there)");
}

Scenario LoadScenarioFile(const std::string& path) {
  return LoadScenarioText(ReadScenarioBytes(path), path);
}

}  // namespace trackcover::sim
