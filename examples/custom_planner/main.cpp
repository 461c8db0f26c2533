// custom_planner SCENARIO OUT: registers the gradient_ascent planner beside trackcover's own,
// flies one closed-loop mission with it, then evaluates it against the shipped baselines with
// the Monte-Carlo engine into OUT (the same files as `trackcover montecarlo`).
#include <cstdio>
#include <exception>

#include "gradient_ascent.hpp"
#include "trackcover/eval/run.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/scenario_loader.hpp"

int main(int argc, char** argv) {
  namespace tc = trackcover;
  if (argc != 3) {
    std::fprintf(stderr, "usage: custom_planner SCENARIO OUT\n");
    return 2;
  }
  try {
    tc::planners::PlannerRegistry registry = tc::planners::BuiltinPlanners();
    registry.Add(custom::GradientAscentEntry());  // the documented registration call

    tc::sim::Scenario scenario = tc::sim::LoadScenarioFile(argv[1]);
    scenario.planner = {"gradient_ascent", {{"lookahead", "3", {"main.cpp", 0, 0}}}, {}};
    const tc::planners::PlanningContext context(scenario);
    std::unique_ptr<tc::sim::Planner> planner = registry.Create(context);  // params validated
    tc::sim::MissionOptions options;
    options.num_targets = 200;
    const tc::sim::MissionRecord mission =
        tc::sim::RunMission(scenario, *planner, scenario.seed, options);
    std::printf("mission: %zu detection events of %d tracks, first at %s s\n",
                mission.detections.size(), options.num_targets,
                mission.first_detection_time ? std::to_string(*mission.first_detection_time).c_str()
                                             : "never");

    tc::eval::MonteCarloRequest request;
    request.scenario = scenario;
    request.scenario_file = argv[1];
    request.planners = {"gradient_ascent", "greedy", "grid", "random"};
    request.num_conditions = 4;
    request.num_targets = 200;
    request.out = argv[2];
    request.force = true;
    request.plots = false;
    tc::eval::LocalTransport transport;
    const tc::eval::MonteCarloResult result = tc::eval::RunMonteCarlo(request, registry, transport);
    for (const tc::eval::PlannerSummary& s : result.summaries) {
      std::printf("%-16s J %.5f  detected by Tf %.3f\n", s.planner.c_str(), s.objective.mean,
                  s.track_detection_final.mean);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
