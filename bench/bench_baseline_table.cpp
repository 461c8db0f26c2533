// Prints the tables of docs/baselines.md (no assertions, so not a test): the J of the baseline
// planners on paper_fig5 through planners::FlyPlan, and the potential field's gain tuning.
//   build/bin/bench_baseline_table             the baseline table (seed 1 and seeds 1-20)
//   build/bin/bench_baseline_table --tuning    the gain search (about half an hour on 2 cores)
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "support/paper_fig5.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"

using namespace trackcover;

namespace {

struct Setting {
  std::string label;
  std::string planner;
  std::vector<sim::PlannerParam> params;
};

struct Score {
  double mean = 0.0;
  double sd = 0.0;
  double overlaps = 0.0;  // FoV-overlapping pairs (||s_i - s_l|| < r_i + r_l) per step, mean
};

double OverlapsPerStep(const planners::FlownPlan& flown, const sim::Scenario& scenario) {
  double count = 0.0;
  for (std::size_t k = 1; k < flown.positions.size(); ++k) {
    const auto& row = flown.positions[k];
    for (std::size_t i = 0; i < row.size(); ++i) {
      for (std::size_t l = i + 1; l < row.size(); ++l) {
        const double reach = scenario.sensors[i].fov_radius + scenario.sensors[l].fov_radius;
        if ((row[i] - row[l]).norm() < reach) count += 1.0;
      }
    }
  }
  return count / static_cast<double>(flown.positions.size() - 1);
}

// Mean and SD of J over `seeds`, settings spread over two threads (each result is independent
// of the thread that computed it).
std::vector<Score> Evaluate(const planners::PlanningContext& context,
                            const std::vector<Setting>& settings,
                            const std::vector<std::uint64_t>& seeds) {
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  std::vector<Score> scores(settings.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < settings.size(); i = next++) {
      const planners::PlannerEntry* entry = registry.Find(settings[i].planner);
      auto planner = entry->make(
          context, planners::ValidateParams(entry->name, entry->params, settings[i].params));
      double sum = 0.0;
      double sum2 = 0.0;
      for (std::uint64_t seed : seeds) {
        sim::Scenario condition = context.scenario();
        condition.seed = seed;
        const planners::FlownPlan flown = planners::FlyPlan(context, *planner, condition);
        const double j = flown.objective;
        scores[i].overlaps += OverlapsPerStep(flown, condition) / static_cast<double>(seeds.size());
        sum += j;
        sum2 += j * j;
      }
      const double n = static_cast<double>(seeds.size());
      scores[i].mean = sum / n;
      scores[i].sd = n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0;
    }
  };
  context.WorldStepCoverage();  // once, before the workers
  std::thread helper(work);
  work();
  helper.join();
  return scores;
}

std::vector<std::uint64_t> Seeds(std::uint64_t first, std::uint64_t last) {
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
  return seeds;
}

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Every combination of the values, for the potential planner with `gap`; params in the order
// lookahead, goal_gain, goal_range, pd_gain, velocity_gain.
const char* const kGains[5] = {"lookahead", "goal_gain", "goal_range", "pd_gain", "velocity_gain"};

std::vector<Setting> PotentialGrid(const std::string& gap,
                                   const std::vector<std::vector<double>>& values) {
  std::vector<Setting> grid(1);
  grid[0].planner = "potential";
  grid[0].label = "repulsion_gap " + gap;
  grid[0].params = {{"repulsion_gap", gap, {}}};
  for (int p = 0; p < 5; ++p) {
    std::vector<Setting> next;
    for (const Setting& partial : grid) {
      for (double v : values[p]) {
        Setting s = partial;
        s.label += std::string(" ") + kGains[p] + " " + Num(v);
        s.params.push_back({kGains[p], Num(v), {}});
        next.push_back(std::move(s));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

// Values around a setting's: lookahead -0.5 s, same, +0.5 s; the gains / 1.5, same, * 1.5 (a
// zero gain: 0 and 0.5).
std::vector<std::vector<double>> Around(const Setting& best) {
  std::vector<std::vector<double>> values;
  for (int p = 0; p < 5; ++p) {
    const auto found = std::find_if(best.params.begin(), best.params.end(),
                                    [&](const sim::PlannerParam& q) { return q.key == kGains[p]; });
    const double b = std::stod(found->value);
    if (p == 0) {
      values.push_back(b >= 0.5 ? std::vector<double>{b - 0.5, b, b + 0.5}
                                : std::vector<double>{b, b + 0.5});
    } else if (b == 0.0) {
      values.push_back({0.0, 0.5});
    } else {
      values.push_back({b / 1.5, b, b * 1.5});
    }
  }
  return values;
}

// Prints the `count` best settings by mean J and returns their indices, best first.
std::vector<std::size_t> PrintBest(const char* title, const std::vector<Setting>& settings,
                                   const std::vector<Score>& scores, std::size_t count) {
  std::vector<std::size_t> order(settings.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a].mean > scores[b].mean; });
  order.resize(std::min(count, order.size()));
  std::printf("%s\n", title);
  for (std::size_t i : order) {
    std::printf("  J %.5f (sd %.5f)  %s\n", scores[i].mean, scores[i].sd,
                settings[i].label.c_str());
  }
  std::fflush(stdout);
  return order;
}

// The potential field's gain search, tuned on seeds disjoint from the reported ones (docs/
// baselines.md, "Tuning"): three stages per repulsion_gap, each printing its best settings.
void PrintTuning(const planners::PlanningContext& context) {
  for (const std::string gap : {"hull", "fov"}) {
    std::printf("repulsion_gap %s\n", gap.c_str());
    // Stage 1: a coarse grid on tuning seeds 101-105.
    const std::vector<Setting> coarse = PotentialGrid(
        gap, {{1, 2, 3, 4, 6}, {1, 2, 4, 8}, {0.5, 1, 2, 4}, {0, 1, 3}, {0, 0.25, 0.5, 0.75, 1}});
    const auto coarse_best = PrintBest("stage 1 (1200 settings, seeds 101-105)", coarse,
                                       Evaluate(context, coarse, Seeds(101, 105)), 10);
    // Stage 2: a finer grid around stage 1's best (243 settings).
    const std::vector<Setting> fine = PotentialGrid(gap, Around(coarse[coarse_best[0]]));
    const auto fine_best = PrintBest("stage 2 (around stage 1's best, seeds 101-105)", fine,
                                     Evaluate(context, fine, Seeds(101, 105)), 10);
    // Stage 3: the best five of each stage again, on 20 tuning seeds (101-120).
    std::vector<Setting> finalists;
    for (std::size_t i = 0; i < 5; ++i) {
      for (const Setting& s : {coarse[coarse_best[i]], fine[fine_best[i]]}) {
        const bool seen = std::any_of(finalists.begin(), finalists.end(),
                                      [&](const Setting& f) { return f.label == s.label; });
        if (!seen) finalists.push_back(s);
      }
    }
    PrintBest("stage 3 (finalists, seeds 101-120)", finalists,
              Evaluate(context, finalists, Seeds(101, 120)), finalists.size());
  }
}

// The markdown table of docs/baselines.md: J of every baseline setting on seed 1, its mean (SD)
// over seeds 1-20, and the FoV-overlapping pairs per step.
void PrintBaselines(const planners::PlanningContext& context) {
  const std::vector<Setting> settings = {
      {"potential", "potential", {}},
      // With the gains tuned for the FoV gap (--tuning, stage 3).
      {"potential repulsion_gap=fov lookahead=1 goal_range=4 pd_gain=3 velocity_gain=1",
       "potential",
       {{"repulsion_gap", "fov", {}},
        {"lookahead", "1", {}},
        {"goal_range", "4", {}},
        {"pd_gain", "3", {}},
        {"velocity_gain", "1", {}}}},
      {"greedy", "greedy", {}},
      {"greedy value=horizon", "greedy", {{"value", "horizon", {}}}},
      {"grid", "grid", {}},
      {"random", "random", {}}};
  const std::vector<Score> seed1 = Evaluate(context, settings, {1});
  const std::vector<Score> many = Evaluate(context, settings, Seeds(1, 20));
  std::printf(
      "| planner | J, seed 1 | J, mean (SD) over seeds 1-20 | overlapping FoV pairs per step "
      "|\n|---|---|---|---|\n");
  for (std::size_t i = 0; i < settings.size(); ++i) {
    std::printf("| %s | %.5f | %.5f (%.5f) | %.2f |\n", settings[i].label.c_str(), seed1[i].mean,
                many[i].mean, many[i].sd, many[i].overlaps);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc > 2 || (argc == 2 && mode != "--tuning")) {
    std::fprintf(stderr, "usage: %s [--tuning]\n", argv[0]);
    return 2;
  }
  try {
    const planners::PlanningContext context(trackcover::testing::PaperFig5Scenario());
    if (mode == "--tuning") {
      PrintTuning(context);
    } else {
      PrintBaselines(context);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
