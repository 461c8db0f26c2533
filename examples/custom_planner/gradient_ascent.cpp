#include "gradient_ascent.hpp"

#include <algorithm>
#include <cmath>

#include "trackcover/sim/coverage.hpp"

namespace custom {
namespace {

namespace tc = trackcover;

class GradientAscent final : public tc::sim::Planner {
 public:
  GradientAscent(const tc::planners::PlanningContext& context, double lookahead, double gain)
      : coverage_(context.WorldStepCoverage()), lookahead_(lookahead), gain_(gain) {}

  std::string Name() const override { return "gradient_ascent"; }

  void Setup(const tc::sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> /*initial_states*/) override {
    radii_.clear();
    for (const tc::sim::SensorSpec& s : scenario.sensors) radii_.push_back(s.fov_radius);
    steps_ahead_ = std::max(1, static_cast<int>(std::lround(lookahead_ / scenario.time_step)));
  }

  void Act(const tc::sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    // WorldStepCoverage holds f_X at t_1 .. t_K (index k - 1).
    const int k = std::min(observation.step + steps_ahead_, coverage_.NumTimes()) - 1;
    for (std::size_t i = 0; i < controls.size(); ++i) {
      Eigen::Vector2d grad = Eigen::Vector2d::Zero();
      coverage_.Pd(k, observation.vehicle_states[i].head<2>(), radii_[i], &grad);
      const double norm = grad.norm();
      // Full speed up the gradient where it is steep, slower where P_d is flat; the world
      // clamps each component to [-1, 1].
      controls[i] = norm > 0.0 ? (gain_ * grad / (norm + 1e-4)).eval() : Eigen::Vector2d::Zero();
    }
  }

 private:
  const tc::sim::FastCoverage& coverage_;
  double lookahead_;
  double gain_;
  int steps_ahead_ = 1;
  std::vector<double> radii_;
};

}  // namespace

tc::planners::PlannerEntry GradientAscentEntry() {
  tc::planners::PlannerEntry entry;
  entry.name = "gradient_ascent";
  entry.summary = "each sensor climbs its own P_d gradient a few seconds ahead (an example)";
  entry.params = {
      {"lookahead", tc::planners::ParamType::kDouble, "2", 0.0, 60.0, {}, "seconds ahead, s"},
      {"gain", tc::planners::ParamType::kDouble, "1", 0.0, 10.0, {}, "control per unit slope"},
  };
  entry.make = [](const tc::planners::PlanningContext& context,
                  const tc::planners::ParamValues& values) {
    return std::unique_ptr<tc::sim::Planner>(std::make_unique<GradientAscent>(
        context, values.Double("lookahead"), values.Double("gain")));
  };
  return entry;
}

}  // namespace custom
