#pragma once
// `potential` (paper ref. [23], Ge & Cui 2002): a closed-loop reactive planner. Every step each
// vehicle follows the virtual force of an attractive potential built from the target's position
// pdf a look-ahead ahead of now, plus the inter-vehicle repulsion f_r = -c_r / gap^2 of
// section V (c_r = 1) and a wall repulsion, saturated to the control bounds.
//
// Attraction, after Ge & Cui's position + velocity potential on a moving goal:
//   F_goal = goal_gain (mu - s) / max(||mu - s||, goal_range sigma)  long range: a cone
//            (constant pull) outside goal_range sigma, a bowl (linear pull) inside;
//   F_pd   = pd_gain sigma grad P_d(s) / (f_max pi r^2)              short range: up the
//            FoV-smoothed pdf, normalised so the gain is dimensionless at every time;
//   F_vel  = velocity_gain (dmu/dt - ds/dt) / v_top                  Ge & Cui's relative-
//            velocity term: matches the pdf mean's velocity;
// where mu, sigma, f_max are the mean, spread and peak of f_X(t + lookahead). The attraction is
// capped at full control before the repulsion is added, so saturation never hides a repulsion.
// With loop=closed, f_X is the belief's predictive (closed_loop/, docs/closed-loop.md): at every
// re-plan, at t + lookahead for each step until the next one on the clock.
//
// Vehicles with momentum (a velocity state) measure every gap less the stopping distances
// rho_m = v^2 / (2 a_max) of both sides toward each other, as Ge & Cui do, so the repulsion
// diverges where they could no longer stop; single integrators stop at once (rho_m = 0).
//
// Discrete time: the inverse-square repulsion is stiff (2 c_r / gap^3 per m), and at up to 1 m
// per step a crowd at gaps near 1 m chatters at full speed and can touch. So each step also
// limits the motion toward every other vehicle to a third of the hull gap (each of a pair, so
// the gap shrinks by at most two thirds per step and never closes), and toward a wall to half
// of it; a vehicle whose momentum alone would break that brakes at full control instead. This
// is the discrete-time form of Ge & Cui's velocity-dependent repulsion.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "closed_loop/loop_params.hpp"
#include "closed_loop/replan_schedule.hpp"
#include "trackcover/planners/planner_entry.hpp"
#include "trackcover/sim/planner.hpp"

namespace trackcover::planners {

// Which gap the repulsion measures: between hull surfaces (the paper's point-sensor distance
// generalised to bodies, so the force diverges at contact) or between FoV disks (a soft form
// of the FoV-separation constraint ||s_i - s_l|| >= r_i + r_l).
enum class RepulsionGap { kHull, kFov };

struct PotentialGains {
  double lookahead = 0.0;  // s, rounded to whole world steps
  double goal_gain = 0.0;
  double goal_range = 0.0;  // in units of the pdf's spread sigma
  double pd_gain = 0.0;
  double velocity_gain = 0.0;
  double repulsion = 1.0;  // c_r
  RepulsionGap gap = RepulsionGap::kHull;
};

// What the attraction needs of f_X at one world step time, computed once per planner.
struct PdfSummary {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // d mean / dt, central differences
  double spread = 1.0;                                 // sqrt(trace(cov) / 2), m
  double peak = 0.0;                                   // max density, 1/m^2
};

class PotentialPlanner : public sim::Planner {
 public:
  // The context's world-step coverage is used in place (the context outlives the planner);
  // the first Setup summarises it.
  PotentialPlanner(const PlanningContext& context, PotentialGains gains, LoopSettings loop = {});
  std::string Name() const override { return "potential"; }
  void Setup(const sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> initial_states) override;
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override;
  bool UsesBelief() const override { return loop_.closed; }
  std::unique_ptr<sim::Planner> Clone() const override {
    return std::make_unique<PotentialPlanner>(*this);
  }

 private:
  // f_X(t + lookahead) at world step `step`: the prior's, or the latest predictive's.
  struct Pdf {
    const sim::FastCoverage* coverage;
    const PdfSummary* summary;
    int index;
  };
  Pdf PdfAt(int step) const;
  // A closed-loop re-plan: the predictive at t + lookahead for the steps until the next one.
  void ReplanOnBelief(const sim::Observation& observation);
  Eigen::Vector2d Attraction(int vehicle, const Pdf& pdf, const Eigen::VectorXd& state) const;
  Eigen::Vector2d Repulsion(int vehicle, std::span<const Eigen::VectorXd> states) const;
  // Ge & Cui's rho_m: how far the vehicle's momentum carries it toward `unit` at full braking.
  double StoppingDistance(int vehicle, const Eigen::VectorXd& state,
                          const Eigen::Vector2d& unit) const;
  Eigen::Vector2d LimitApproach(int vehicle, std::span<const Eigen::VectorXd> states,
                                const Eigen::Vector2d& control) const;

  const PlanningContext& context_;
  PotentialGains gains_;
  std::vector<PdfSummary> pdf_;  // per world-step coverage index (t_1 .. t_K)
  int lookahead_steps_ = 0;
  LoopSettings loop_;
  ReplanSchedule schedule_;
  sim::Scenario scenario_;             // Setup's (closed loop)
  sim::GridGeometry predictive_grid_;  // closed loop
  int period_steps_ = 0;               // closed loop: the clock's re-plan period
  // The latest re-plan's predictive: index j holds f_X(t_{from + j} + lookahead).
  std::optional<sim::FastCoverage> predictive_;
  std::vector<PdfSummary> predictive_pdf_;
  int predictive_from_ = 0;
  sim::Region region_;
  std::vector<double> fov_radii_;
  std::vector<double> hull_radii_;
  std::vector<Eigen::MatrixXd> position_rate_;  // C A: ds/dt of the position from the state
  std::vector<sim::DiscreteDynamics> dynamics_;
  std::vector<double> braking_;    // m/s^2 at full control; 0 without momentum
  std::vector<double> top_speed_;  // m/s, scales the velocity term
};

PlannerEntry PotentialPlannerEntry();

}  // namespace trackcover::planners
