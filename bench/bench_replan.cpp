// One closed-loop vim re-plan at n = 20 on paper_fig5, on one core (docs/closed-loop.md, "Cost"):
// the belief's predictive over the remaining horizon, its coverage field and the optimisation
// from the current plan's tail, exactly as the planner runs it (ReplanTail). Four moments of
// one mission flown by open-loop vim (seed 1), the belief kept from every sensor's look: early
// (5 s) and late (40 s), just after the first detection, and after 25 s of empty looks. Each
// is timed at the predictive grid's cell (1 m: the belief grid; 2 m: the default) and the
// re-plan's hold (1 or 2 planner intervals per control: 0.5 s or 1 s); J_ref is the flown tail's
// J on the finest predictive (1 m, hold 1), what the coarser settings cost.
// Run: build/bin/bench_replan --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "closed_loop/predictive.hpp"
#include "optimal_control/belief_replan.hpp"
#include "optimal_control/optimal_control_planner.hpp"
#include "optimal_control/search_start.hpp"
#include "optimal_control/vim_planner.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/scenario_loader.hpp"
#include "trackcover/sim/target_belief.hpp"
#include "trackcover/sim/world.hpp"

using namespace trackcover;

namespace {

// Where a re-plan starts: the observation's parts and the current plan's tail.
struct Moment {
  std::string name;
  int step = 0;
  std::vector<Eigen::VectorXd> states;
  std::vector<sim::TargetBelief> beliefs;
  planners::ControlPlan tail;                // planner grid, from the step's interval on
  std::vector<sim::DetectionEvent> reports;  // the detection's, at the "detection" moment
  sim::Observation Observation(const sim::Scenario& scenario) const {
    sim::Observation observation;
    observation.step = step;
    observation.time = scenario.TimeAt(step);
    observation.vehicle_states = states;
    observation.beliefs = beliefs;
    observation.detections_so_far = reports;
    return observation;
  }
};

struct Mission {
  sim::Scenario scenario;
  planners::ParamValues values;  // vim's, loop = closed, defaults otherwise
  int plan_steps = 0;
  std::vector<Moment> moments;
  int track = 0;  // the detected track of the "detection" moment
};

// Open-loop vim's flight of seed 1, which the moments' beliefs look from.
struct Flight {
  planners::FlownPlan flown;
  int hold = 1;
};

sim::TargetTrack Track(const sim::Scenario& scenario, int track) {
  std::mt19937_64 rng =
      sim::MakeStream(scenario.seed, sim::kStreamTargetTrack, static_cast<std::uint64_t>(track));
  return sim::SampleTrack(scenario.TargetModelOf(track), rng);
}

// The first step whose looks see the track, or -1.
int FirstDetection(const sim::Scenario& scenario, const Flight& flight, int track) {
  const sim::TargetTrack target = Track(scenario, track);
  for (int k = 1; k <= scenario.NumSteps(); ++k) {
    for (int i = 0; i < scenario.NumSensors(); ++i) {
      const double d =
          (target.PositionAt(scenario.TimeAt(k)) - flight.flown.positions[k][i]).norm();
      if (d <= scenario.sensors[i].fov_radius) return k;
    }
  }
  return -1;
}

// The belief of the track at `step`, from every look of the flight up to it (detection
// probability 1, no false alarms: the world's default sensor model).
std::vector<sim::TargetBelief> BeliefAt(const sim::Scenario& scenario, const Flight& flight,
                                        int track, int step) {
  const sim::TargetTrack target = Track(scenario, track);
  std::vector<sim::TargetBelief> beliefs = {
      sim::TargetBelief(scenario.targets[0].model, scenario.belief,
                        sim::MakeStream(scenario.seed, sim::kStreamBelief))};
  for (int k = 1; k <= step; ++k) {
    const double t = scenario.TimeAt(k);
    beliefs.front().PredictTo(t);
    std::vector<sim::Look> looks;
    for (int i = 0; i < scenario.NumSensors(); ++i) {
      sim::Look look;
      look.position = flight.flown.positions[k][i];
      look.radius = scenario.sensors[i].fov_radius;
      look.detected = (target.PositionAt(t) - look.position).norm() <= look.radius;
      looks.push_back(look);
    }
    sim::UpdateBeliefs(beliefs, looks);
  }
  return beliefs;
}

Moment MakeMoment(const Mission& mission, const Flight& flight, std::string name, int track,
                  int step) {
  Moment moment;
  moment.name = std::move(name);
  moment.step = step;
  for (const Eigen::Vector2d& p : flight.flown.positions[step]) moment.states.push_back(p);
  moment.beliefs = BeliefAt(mission.scenario, flight, track, step);
  const planners::ControlPlan world_tail(flight.flown.controls.begin() + step,
                                         flight.flown.controls.end());
  moment.tail = planners::BlockMeans(world_tail, flight.hold);
  return moment;
}

const Mission& PaperMission() {
  static const Mission mission = [] {
    Mission m;
    m.scenario =
        sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/paper_fig5.yaml");
    m.scenario.planner.name = "vim";
    const planners::PlannerRegistry registry = planners::BuiltinPlanners();
    const planners::PlannerEntry& vim = *registry.Find("vim");
    std::vector<sim::PlannerParam> given = {{"loop", "closed", {"bench", 0, 0}}};
    m.values = planners::ValidateParams("vim", vim.params, given);
    m.plan_steps = planners::OptimalControlPlanner::PlanSteps(m.scenario, m.values);
    const planners::PlanningContext context(m.scenario);
    sim::Scenario open_loop = m.scenario;
    open_loop.planner.params.clear();
    const auto planner =
        vim.make(context, planners::ValidateParams("vim", vim.params, open_loop.planner.params));
    Flight flight{planners::FlyPlan(context, *planner, open_loop), 1};
    flight.hold = m.scenario.NumSteps() / m.plan_steps;
    // The first track of seed 1 this flight sees between 10 and 40 s, and the first it has not
    // seen by 25 s.
    const auto on_grid = [&](int k) { return (k + flight.hold - 1) / flight.hold * flight.hold; };
    std::optional<int> seen_track, seen_step, unseen_track;
    for (int track = 0; track < 1000 && (!seen_track || !unseen_track); ++track) {
      const int first = FirstDetection(m.scenario, flight, track);
      if (!seen_track && first >= 100 && first <= 400) seen_track = track, seen_step = first;
      if (!unseen_track && (first < 0 || first > 250)) unseen_track = track;
    }
    m.moments.push_back(MakeMoment(m, flight, "early", *unseen_track, 50));
    m.moments.push_back(MakeMoment(m, flight, "late", *unseen_track, 400));
    m.moments.push_back(MakeMoment(m, flight, "detection", *seen_track, on_grid(*seen_step)));
    // The report the re-plan answers (a re-plan before any report also searches).
    m.moments.back().reports = {
        {*seen_step, m.scenario.TimeAt(*seen_step), 0, 0, Eigen::Vector2d::Zero()}};
    m.track = *seen_track;
    m.moments.push_back(MakeMoment(m, flight, "empty_looks", *unseen_track, 250));
    return m;
  }();
  return mission;
}

void BM_Replan(benchmark::State& state, int moment_index, double cell, int hold) {
  const Mission& m = PaperMission();
  const Moment& moment = m.moments[moment_index];
  planners::BeliefReplan replan = planners::VimBeliefReplan(m.values);
  replan.cell = cell;
  replan.hold = hold;
  const sim::Scenario& s = m.scenario;
  // The search start as the planner makes it (vim_planner.cpp), its tables built outside the
  // timing.
  const planners::PlanningContext context(s);
  replan.search_start = planners::GreedySearchStart(context);
  const sim::GridGeometry grid = planners::PredictiveGrid(s, context.Coverage().Grid(), cell);
  const int first = moment.step / (s.NumSteps() / m.plan_steps);
  const sim::Observation observation = moment.Observation(s);
  planners::ReplannedTail replanned;
  for (auto _ : state) {
    replanned = planners::ReplanTail(s, observation, grid, m.plan_steps, first, replan,
                                     m.values.Double("alpha"), moment.tail);
    benchmark::DoNotOptimize(replanned.coverage);
  }
  // The flown tail on the finest predictive (1 m, hold 1): what coarser settings cost in J.
  const planners::ControlProblem reference = planners::PredictiveProblem(
      s, observation,
      planners::PredictiveGrid(s, planners::PlanningContext(s).Coverage().Grid(), 1e-9),
      m.plan_steps, first, 1, m.values.Double("alpha"));
  state.counters["J_ref"] = reference.Evaluate(replanned.controls, {}).coverage;
  state.counters["J_start_ref"] = reference.Evaluate(moment.tail, {}).coverage;
  state.counters["iterations"] = replanned.optimised.iterations;
  state.counters["violation"] = replanned.max_violation;
  state.counters["from_search_start"] = replanned.from_search_start;
  state.counters["from_first_look"] = replanned.from_first_look;
}

// The re-plan's problem alone: the predictive and its coverage field.
void BM_Problem(benchmark::State& state, int moment_index, double cell, int hold) {
  const Mission& m = PaperMission();
  const Moment& moment = m.moments[moment_index];
  const sim::Scenario& s = m.scenario;
  const sim::GridGeometry grid =
      planners::PredictiveGrid(s, planners::PlanningContext(s).Coverage().Grid(), cell);
  const int first = moment.step / (s.NumSteps() / m.plan_steps);
  const sim::Observation observation = moment.Observation(s);
  for (auto _ : state) {
    benchmark::DoNotOptimize(planners::PredictiveProblem(s, observation, grid, m.plan_steps, first,
                                                         hold, m.values.Double("alpha")));
  }
}

double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Every re-plan of one closed-loop mission (the detection moment's track, in the world with
// its beliefs and contacts): the median and the largest CPU time, and how many there were.
// `search`: vim's search before the first report at its defaults (search_start, first_look),
// or off.
void BM_MissionReplans(benchmark::State& state, bool search) {
  const Mission& m = PaperMission();
  const sim::Scenario& s = m.scenario;
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::PlannerEntry& vim = *registry.Find("vim");
  const planners::PlanningContext context(s);
  std::vector<sim::PlannerParam> given = {{"loop", "closed", {"bench", 0, 0}}};
  if (!search) {
    given.push_back({"search_start", "none", {"bench", 0, 0}});
    given.push_back({"first_look", "false", {"bench", 0, 0}});
  }
  const planners::ParamValues values = planners::ValidateParams("vim", vim.params, given);
  std::vector<double> replans;
  for (auto _ : state) {
    const auto planner = vim.make(context, values);
    std::mt19937_64 rng =
        sim::MakeStream(s.seed, sim::kStreamTargetTrack, static_cast<std::uint64_t>(m.track));
    const std::vector<Eigen::Vector2d> starts = sim::InitialPositions(s, s.seed);
    sim::WorldOptions options;
    options.beliefs = true;
    sim::World world(s, starts, {sim::SampleTrack(s.TargetModelOf(m.track), rng)}, options);
    planner->Setup(s, world.state().vehicle_states);
    replans.clear();
    while (!world.Done()) {
      const double start = ThreadSeconds();
      world.Step(*planner);
      // A step without a re-plan costs microseconds (the tracker's control and the belief).
      const double seconds = ThreadSeconds() - start;
      if (seconds > 2e-3) replans.push_back(seconds);
    }
  }
  std::sort(replans.begin(), replans.end());
  state.counters["replans"] = static_cast<double>(replans.size());
  state.counters["median_ms"] = replans.empty() ? 0.0 : 1e3 * replans[replans.size() / 2];
  state.counters["max_ms"] = replans.empty() ? 0.0 : 1e3 * replans.back();
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const char* names[] = {"early", "late", "detection", "empty_looks"};
  for (int moment = 0; moment < 4; ++moment) {
    for (const auto& [cell, hold] :
         {std::pair(1.0, 1), std::pair(1.0, 2), std::pair(2.0, 1), std::pair(2.0, 2)}) {
      const std::string name = std::string("BM_Replan/") + names[moment] + "/cell_" +
                               std::to_string(static_cast<int>(cell)) + "m/hold_" +
                               std::to_string(hold);
      benchmark::RegisterBenchmark(name.c_str(), BM_Replan, moment, cell, hold)
          ->Unit(benchmark::kMillisecond);
      const std::string problem = "BM_Problem" + name.substr(name.find('/'));
      benchmark::RegisterBenchmark(problem.c_str(), BM_Problem, moment, cell, hold)
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (const bool search : {true, false}) {
    benchmark::RegisterBenchmark(search ? "BM_MissionReplans" : "BM_MissionReplans/no_search",
                                 BM_MissionReplans, search)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
