// The direct comparison (issue 19; docs/benchmarks.md, "The paper's VIM and the direct methods")
// on paper_fig5's model with n sensors, every method from the same start: greedy's flown
// controls from seed 1's starts, held on the planner grid as the planners hold them. Times are
// the process's CPU seconds around the optimiser alone (the start's flight and the belief
// precomputation apart): the machine is shared, and CPU time is what the paper's counts predict.
// Not a Google Benchmark; it prints tables:
//   build/bin/bench_direct paper [SEEDS]   the paper's VIM, the default and the baselines on
//                                          paper_fig5, flown (FlyPlan), seeds 1..SEEDS (20)
//   build/bin/bench_direct methods [SEEDS] the VIM methods (adjoint_lbfgs, paper, hamiltonian)
//                                          on paper_fig5 and paper_fig4, flown, seeds 1..SEEDS
//   build/bin/bench_direct starts [SEEDS]  the default VIM from every init, with and without
//                                          its second start, against every baseline, flown
//   build/bin/bench_direct growth          CPU per iteration over n = 2, 5, 9 x K = 25, 50, 100
//                                          and its fitted log-log slopes in n and in K
//   build/bin/bench_direct figure DIR      J against CPU time at n = 5, K = 100, one run per
//                                          iteration cap: DIR/j_vs_time.csv, .gp and .png
#include <time.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "optimal_control/control_problem.hpp"
#include "optimal_control/direct_nlp.hpp"
#include "optimal_control/slsqp_direct.hpp"
#include "optimal_control/vim_optimizer.hpp"
#include "paper_scenario.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"

using namespace trackcover;

namespace {

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

sim::PlannerParam Param(const std::string& key, const std::string& value) {
  return {key, value, {"bench_direct", 0, 0}};
}

planners::FlownPlan Fly(const planners::PlanningContext& context, const sim::Scenario& condition,
                        const std::string& name, const std::vector<sim::PlannerParam>& params) {
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::PlannerEntry& entry = *registry.Find(name);
  auto planner = entry.make(context, planners::ValidateParams(name, entry.params, params));
  return planners::FlyPlan(context, *planner, condition);
}

// One problem: paper_fig5's model with n sensors at seed 1, K intervals, greedy's start.
struct Case {
  int n;
  int steps;
  sim::Scenario scenario;
  planners::PlanningContext context;
  std::vector<Eigen::VectorXd> starts;
  planners::ControlProblem problem;
  planners::ControlPlan guess;

  static sim::Scenario Seeded(int n) {
    sim::Scenario s = bench::PaperScenario(n);
    s.seed = 1;
    return s;
  }
  static std::vector<Eigen::VectorXd> States(const sim::Scenario& s) {
    std::vector<Eigen::VectorXd> states;
    const std::vector<Eigen::Vector2d> positions = sim::InitialPositions(s, s.seed);
    for (int i = 0; i < s.NumSensors(); ++i) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(s.sensors[i].dynamics.StateDim());
      x.head<2>() = positions[i];
      states.push_back(x);
    }
    return states;
  }
  Case(int vehicles, int k)
      : n(vehicles),
        steps(k),
        scenario(Seeded(vehicles)),
        context(scenario),
        starts(States(scenario)),
        problem(context, scenario, starts, k, 0, k, 1e-4, scenario.NumSteps() / k) {
    // The planners' start (OptimalControlPlanner): greedy flown, its controls' block means.
    const planners::FlownPlan greedy = Fly(context, scenario, "greedy", {});
    const int hold = scenario.NumSteps() / k;
    guess.assign(k, std::vector<Eigen::Vector2d>(n, Eigen::Vector2d::Zero()));
    for (std::size_t w = 0; w < greedy.controls.size(); ++w) {
      for (int i = 0; i < n; ++i) guess[w / hold][i] += greedy.controls[w][i] / hold;
    }
  }
};

struct Outcome {
  int iterations = 0;
  bool converged = false;
  std::string status;
  double cpu_seconds = 0.0;
  double j = 0.0;          // J on the planner grid of the method's own plan
  double violation = 0.0;  // its largest imposed separation violation, m^2
};

// A method run from the case's start; cap > 0 bounds its iterations (VIM: the first round's,
// later rounds at most 50; direct: per round), budget its seconds (direct).
using Runner = std::function<Outcome(const Case&, int cap, double budget)>;
struct Method {
  std::string name;
  Runner run;
};

Outcome Measure(const Case& c, const std::function<planners::ControlPlan(Outcome&)>& solve) {
  Outcome outcome;
  const double start = CpuSeconds();
  const planners::ControlPlan controls = solve(outcome);
  outcome.cpu_seconds = CpuSeconds() - start;
  const planners::ProblemValue value = c.problem.Evaluate(controls, {});
  outcome.j = value.coverage;
  outcome.violation = value.max_violation;
  return outcome;
}

// one_round: a single augmented-Lagrangian round on one level (a time per iteration at any K).
Runner Vim(planners::VimMethod method, planners::NestedIntegrals integrals,
           bool one_round = false) {
  return [=](const Case& c, int cap, double) {
    planners::VimSettings settings;
    settings.method = method;
    settings.paper.integrals = integrals;
    if (one_round) {
      settings.max_rounds = 1;
      settings.coarse_steps = 0;
      settings.restart_rho = 0.0;
    }
    if (cap > 0) {
      settings.max_iterations = cap;
      settings.round_iterations = std::min(settings.round_iterations, cap);
    }
    return Measure(c, [&](Outcome& o) {
      planners::VimResult r = planners::RunVim(c.problem, c.guess, settings);
      o.iterations = r.iterations;
      o.converged = r.converged;
      return std::move(r.controls);
    });
  };
}

Runner Direct(bool slsqp, int rounds) {
  return [=](const Case& c, int cap, double budget) {
    planners::DirectSettings settings;
    if (cap > 0) settings.max_iterations = cap;
    if (rounds > 0) settings.max_constraint_rounds = rounds;
    settings.max_seconds = budget;
    return Measure(c, [&](Outcome& o) {
      planners::DirectResult r = slsqp ? planners::SolveDirectSlsqp(c.problem, c.guess, settings)
                                       : planners::SolveDirect(c.problem, c.guess, settings);
      o.iterations = r.iterations;
      o.converged = r.converged;
      o.status = r.status;
      return std::move(r.controls);
    });
  };
}

const Method kVimDefault{"vim (adjoint_lbfgs)", Vim(planners::VimMethod::kAdjointLbfgs,
                                                    planners::NestedIntegrals::kRunningSums)};
const Method kVimPaper{"vim paper (running sums)",
                       Vim(planners::VimMethod::kPaper, planners::NestedIntegrals::kRunningSums)};
const Method kVimPaperEuler{"vim paper (Euler)",
                            Vim(planners::VimMethod::kPaper, planners::NestedIntegrals::kEuler)};

void PrintOutcome(const Method& m, const Case& c, const Outcome& o) {
  std::printf("| %s | %d | %d | %s | %d | %.4g | %.3g | %.4f | %.3g |\n", m.name.c_str(), c.n,
              c.steps, o.status.empty() ? (o.converged ? "converged" : "-") : o.status.c_str(),
              o.iterations, o.cpu_seconds, o.cpu_seconds / std::max(1, o.iterations), o.j,
              o.violation);
  std::fflush(stdout);
}

const std::vector<int> kVehicles = {2, 5, 9};
const std::vector<int> kSteps = {25, 50, 100};

// log t = a + p log n + q log K by least squares over the grid: (p, q).
Eigen::Vector2d Slopes(const std::vector<double>& n, const std::vector<double>& k,
                       const std::vector<double>& t) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (std::size_t r = 0; r < t.size(); ++r) {
    a.row(static_cast<Eigen::Index>(r)) << 1.0, std::log(n[r]), std::log(k[r]);
    b[static_cast<Eigen::Index>(r)] = std::log(t[r]);
  }
  const Eigen::Vector3d fit = a.colPivHouseholderQr().solve(b);
  return fit.tail<2>();
}

void Growth() {
  // Direct: one NLP round, its iterations capped (SLSQP's dense QP costs seconds per iteration
  // at n K = 900); VIM: its full default run.
  const std::vector<std::pair<Method, int>> methods = {{kVimDefault, 0},
                                                       {kVimPaper, 0},
                                                       {kVimPaperEuler, 0},
                                                       {{"direct Ipopt", Direct(false, 1)}, 100},
                                                       {{"direct SLSQP", Direct(true, 1)}, 5}};
  std::printf(
      "| method | n | K | status | iterations | CPU s | CPU s / iteration | J | violation |\n");
  std::printf("|---|---:|---:|---|---:|---:|---:|---:|---:|\n");
  std::vector<std::vector<double>> per_iteration(methods.size());
  std::vector<double> ns, ks;
  for (int n : kVehicles) {
    for (int steps : kSteps) {
      const Case c(n, steps);
      ns.push_back(n);
      ks.push_back(steps);
      for (std::size_t m = 0; m < methods.size(); ++m) {
        const Outcome o = methods[m].first.run(c, methods[m].second, 1e9);
        PrintOutcome(methods[m].first, c, o);
        per_iteration[m].push_back(o.cpu_seconds / std::max(1, o.iterations));
      }
    }
  }
  std::printf("\nCPU per iteration ~ n^p K^q, least squares over the 9 sizes:\n\n");
  std::printf("| method | p (n) | q (K) |\n|---|---:|---:|\n");
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const Eigen::Vector2d slope = Slopes(ns, ks, per_iteration[m]);
    std::printf("| %s | %.2f | %.2f |\n", methods[m].first.name.c_str(), slope[0], slope[1]);
  }
  std::printf("| the paper: SQP O(n^3 K^3 M) | 3 | 3 |\n| the paper: VIM O(n K^2 M) | 1 | 2 |\n");
  // At these K the separation sweep over the 500 world steps, fixed whatever K, is much of a
  // VIM iteration; the nested integrals' K^2 shows at the paper's n = 20 and larger K.
  std::printf("\nVIM's nested integrals at n = 20, K = 50 .. 500:\n\n");
  std::printf(
      "| method | n | K | status | iterations | CPU s | CPU s / iteration | J | violation |\n");
  std::printf("|---|---:|---:|---|---:|---:|---:|---:|---:|\n");
  const std::vector<double> large_k = {50, 100, 250, 500};
  for (const Method& m :
       {Method{kVimPaper.name + ", one round",
               Vim(planners::VimMethod::kPaper, planners::NestedIntegrals::kRunningSums, true)},
        Method{kVimPaperEuler.name + ", one round",
               Vim(planners::VimMethod::kPaper, planners::NestedIntegrals::kEuler, true)}}) {
    std::vector<double> per;
    for (double steps : large_k) {
      const Case c(20, static_cast<int>(steps));
      const Outcome o = m.run(c, 50, 1e9);
      PrintOutcome(m, c, o);
      per.push_back(o.cpu_seconds / std::max(1, o.iterations));
    }
    Eigen::MatrixXd a(static_cast<Eigen::Index>(per.size()), 2);
    Eigen::VectorXd b(static_cast<Eigen::Index>(per.size()));
    for (std::size_t r = 0; r < per.size(); ++r) {
      a.row(static_cast<Eigen::Index>(r)) << 1.0, std::log(large_k[r]);
      b[static_cast<Eigen::Index>(r)] = std::log(per[r]);
    }
    std::printf("%s: q (K) = %.2f\n", m.name.c_str(), a.colPivHouseholderQr().solve(b)[1]);
  }
}

void Figure(const std::filesystem::path& dir) {
  const Case c(5, 100);
  // Iteration caps, each a run of its own; 0: the method's defaults. VIM's cap is its first
  // round's, so a capped run is not a prefix of the default one; a direct run converged before
  // its cap ends its series.
  const auto doubling = [](int last) {
    std::vector<int> caps;
    for (int cap = 1; cap <= last; cap *= 2) caps.push_back(cap);
    return caps;
  };
  std::vector<int> vim_caps = doubling(256);
  vim_caps.push_back(0);
  std::vector<int> ipopt_caps = doubling(2048);
  ipopt_caps.push_back(1000000);
  struct Series {
    Method method;
    std::vector<int> caps;
    bool stop_when_converged;
  };
  const std::vector<Series> series = {{kVimDefault, vim_caps, false},
                                      {kVimPaper, vim_caps, false},
                                      {{"direct Ipopt", Direct(false, 0)}, ipopt_caps, true},
                                      {{"direct SLSQP", Direct(true, 0)}, doubling(32), true}};
  std::filesystem::create_directories(dir);
  const double start_j = c.problem.Evaluate(c.guess, {}).coverage;
  std::ofstream gp(dir / "j_vs_time.gp");
  gp << "set terminal pngcairo size 900,560 font 'DejaVu Sans,11' noenhanced\n"
     << "set output 'j_vs_time.png'\n"
     << "set datafile separator ','\n"
     << "set logscale x\nset grid\nset key top left\n"
     << "set xlabel 'CPU time of the optimiser (s)'\nset ylabel 'J on the planner grid'\n"
     << "set title 'paper_fig5 model, n = 5, K = 100, seed 1, from greedy''s plan: one run per "
        "iteration cap (open: FoVs overlap)'\n"
     << "set yrange [0:*]\n"
     << "plot " << start_j << " title 'start (greedy)' dt 2 lc rgb 'gray'";
  for (std::size_t m = 0; m < series.size(); ++m) {
    gp << ", \\\n  'j_vs_time.csv' index " << m
       << " using 3:($5 <= 1e-3 ? $4 : 1/0) with points pt 7 lc " << m + 1 << " title '"
       << series[m].method.name << "', '' index " << m
       << " using 3:($5 > 1e-3 ? $4 : 1/0) with points pt 6 lc " << m + 1 << " notitle";
  }
  gp << "\n";
  gp.close();
  std::ofstream csv(dir / "j_vs_time.csv");
  csv << "# method, iteration cap, CPU s, J (planner grid), max violation (m^2), iterations\n";
  std::printf("start (greedy): J %.4f\n", start_j);
  for (const Series& s : series) {
    csv << "# " << s.method.name << "\n";
    for (const int cap : s.caps) {
      const Outcome o = s.method.run(c, cap, 1e9);
      csv << '"' << s.method.name << "\"," << cap << ',' << o.cpu_seconds << ',' << o.j << ','
          << o.violation << ',' << o.iterations << std::endl;  // a stopped run keeps its rows
      std::printf("%s cap %d: CPU %.4g s, J %.4f, violation %.3g, %d iterations, %s\n",
                  s.method.name.c_str(), cap, o.cpu_seconds, o.j, o.violation, o.iterations,
                  o.status.c_str());
      std::fflush(stdout);
      if (s.stop_when_converged && o.converged) break;
    }
    csv << "\n\n";  // a gnuplot data block per method
  }
  csv.close();
  const std::string command = "cd '" + dir.string() + "' && gnuplot j_vs_time.gp";
  if (std::system(command.c_str()) != 0) std::printf("gnuplot failed: %s\n", command.c_str());
}

struct Setting {
  std::string label, planner;
  std::vector<sim::PlannerParam> params;
};

// Every setting flown (FlyPlan) on seeds 1..seeds of one scenario, the belief precomputed once;
// prints the J of each seed, "(start)" where the fallback flew the start.
std::vector<std::vector<planners::FlownPlan>> FlySeeds(const std::string& scenario_name,
                                                       const std::vector<Setting>& settings,
                                                       int seeds) {
  const sim::Scenario base = sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) +
                                                   "/scenarios/" + scenario_name + ".yaml");
  const planners::PlanningContext context(base);
  std::vector<std::vector<planners::FlownPlan>> flown(settings.size());
  std::printf("%s\n\n| seed |", scenario_name.c_str());
  for (const Setting& s : settings) std::printf(" %s |", s.label.c_str());
  std::printf("\n|---:|%s\n", std::string(settings.size() * 5, '-').c_str());
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::Scenario condition = base;
    condition.seed = static_cast<std::uint64_t>(seed);
    std::printf("| %d |", seed);
    for (std::size_t i = 0; i < settings.size(); ++i) {
      flown[i].push_back(Fly(context, condition, settings[i].planner, settings[i].params));
      const planners::FlownPlan& f = flown[i].back();
      std::printf(" %.4f%s |", f.objective, f.report.fallback.empty() ? "" : " (start)");
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return flown;
}

void PrintSummary(const std::vector<Setting>& settings,
                  const std::vector<std::vector<planners::FlownPlan>>& flown) {
  std::printf(
      "\n| planner | J mean (SD) | own J mean | flew its start | flown violation "
      "mean (max), m^2 | imposed violation max, m^2 | iterations mean | plan s mean | "
      "converged |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t i = 0; i < settings.size(); ++i) {
    double sum = 0, sum2 = 0, own = 0, violation = 0, worst = 0, imposed = 0, iterations = 0,
           seconds = 0;
    int fallbacks = 0, converged = 0;
    for (const planners::FlownPlan& f : flown[i]) {
      sum += f.objective;
      sum2 += f.objective * f.objective;
      own += f.report.optimised_objective.value_or(f.objective);
      violation += f.max_separation_violation;
      worst = std::max(worst, f.max_separation_violation);
      imposed = std::max(imposed, f.report.max_constraint_violation);
      iterations += f.report.iterations;
      seconds += f.report.plan_seconds > 0.0 ? f.report.plan_seconds : f.plan_seconds;
      fallbacks += f.report.fallback.empty() ? 0 : 1;
      converged += f.report.converged ? 1 : 0;
    }
    const double m = static_cast<double>(flown[i].size());
    const double sd = m > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / m) / (m - 1))) : 0.0;
    std::printf("| %s | %.4f (%.4f) | %.4f | %d | %.3g (%.3g) | %.3g | %.0f | %.3g | %d |\n",
                settings[i].label.c_str(), sum / m, sd, own / m, fallbacks, violation / m, worst,
                imposed, iterations / m, seconds / m, converged);
  }
}

void Paper(int seeds) {
  const std::vector<Setting> settings = {
      {"vim (default: adjoint_lbfgs)", "vim", {}},
      {"vim method=paper", "vim", {Param("method", "paper")}},
      {"vim method=paper, 10x the iterations",
       "vim",
       {Param("method", "paper"), Param("max_iterations", "3000"),
        Param("round_iterations", "500")}},
      {"potential", "potential", {}},
      {"potential repulsion_gap=fov (tuned)",
       "potential",
       {Param("repulsion_gap", "fov"), Param("lookahead", "1"), Param("goal_range", "4"),
        Param("pd_gain", "3"), Param("velocity_gain", "1")}},
      {"greedy", "greedy", {}},
      {"grid", "grid", {}},
      {"random", "random", {}}};
  const std::vector<std::vector<planners::FlownPlan>> flown =
      FlySeeds("paper_fig5", settings, seeds);
  PrintSummary(settings, flown);
  // The paper's claim, seed by seed: its VIM's own plan above each baseline's flown J.
  std::printf("\nSeeds where vim method=paper's own J (default caps) beats the baseline's:\n");
  for (std::size_t b = 3; b < settings.size(); ++b) {
    int wins = 0;
    for (std::size_t s = 0; s < flown[1].size(); ++s) {
      wins += flown[1][s].report.optimised_objective.value_or(0.0) > flown[b][s].objective;
    }
    std::printf("  %s: %d of %zu\n", settings[b].label.c_str(), wins, flown[1].size());
  }
}

// Issue 19 item 2: the VIM methods side by side with their defaults, from greedy's start.
void Methods(int seeds) {
  const std::vector<Setting> settings = {
      {"vim method=adjoint_lbfgs (default)", "vim", {}},
      {"vim method=paper", "vim", {Param("method", "paper")}},
      {"vim method=hamiltonian", "vim", {Param("method", "hamiltonian")}}};
  for (const std::string scenario : {"paper_fig5", "paper_fig4"}) {
    PrintSummary(settings, FlySeeds(scenario, settings, seeds));
    std::printf("\n");
  }
}

// Issue 19 item 4: the default VIM from every `init`, with its second start (greedy) and
// without, against every baseline, flown, on paper_fig5 and paper_fig4.
void Starts(int seeds) {
  std::vector<Setting> settings;
  for (const char* init : {"greedy", "potential", "grid", "random", "zero"}) {
    settings.push_back({std::string("vim init=") + init, "vim", {Param("init", init)}});
    if (std::string(init) != "greedy") {
      settings.push_back({std::string("vim init=") + init + " second_start=none",
                          "vim",
                          {Param("init", init), Param("second_start", "none")}});
    }
  }
  const std::size_t first_baseline = settings.size();
  settings.push_back({"potential", "potential", {}});
  settings.push_back(
      {"potential repulsion_gap=fov (tuned)",
       "potential",
       {Param("repulsion_gap", "fov"), Param("lookahead", "1"), Param("goal_range", "4"),
        Param("pd_gain", "3"), Param("velocity_gain", "1")}});
  settings.push_back({"potential repulsion_gap=fov", "potential", {Param("repulsion_gap", "fov")}});
  settings.push_back({"greedy", "greedy", {}});
  settings.push_back({"grid", "grid", {}});
  settings.push_back({"random", "random", {}});
  for (const std::string scenario : {"paper_fig5", "paper_fig4"}) {
    const std::vector<std::vector<planners::FlownPlan>> flown = FlySeeds(scenario, settings, seeds);
    PrintSummary(settings, flown);
    // Above every baseline's flown J, and apart: every pair once apart stays apart, and every
    // pair that starts too close parts (the flown measures of plan.json).
    std::printf(
        "\n| %s: vim setting | seeds above every baseline | ... and apart | start optimised "
        "from (seeds) |\n|---|---:|---:|---|\n",
        scenario.c_str());
    for (std::size_t i = 0; i < first_baseline; ++i) {
      int above = 0, apart = 0;
      std::map<std::string, int> starts;
      for (std::size_t seed = 0; seed < flown[i].size(); ++seed) {
        const planners::FlownPlan& f = flown[i][seed];
        double best = -1.0;
        for (std::size_t b = first_baseline; b < settings.size(); ++b) {
          best = std::max(best, flown[b][seed].objective);
        }
        const bool wins = f.objective > best;
        above += wins ? 1 : 0;
        apart += wins && f.separation_violation_once_apart <= planners::kSeparatedViolation &&
                         f.pairs_never_apart == 0
                     ? 1
                     : 0;
        ++starts[f.report.start + (f.report.fallback.empty() ? "" : " (flew it)")];
      }
      std::string from;
      for (const auto& [start, count] : starts) {
        from += (from.empty() ? "" : ", ") + start + " " + std::to_string(count);
      }
      std::printf("| %s | %d | %d | %s |\n", settings[i].label.c_str(), above, apart, from.c_str());
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "paper") {
    Paper(argc > 2 ? std::atoi(argv[2]) : 20);
  } else if (mode == "methods") {
    Methods(argc > 2 ? std::atoi(argv[2]) : 20);
  } else if (mode == "starts") {
    Starts(argc > 2 ? std::atoi(argv[2]) : 20);
  } else if (mode == "growth") {
    Growth();
  } else if (mode == "figure" && argc > 2) {
    Figure(argv[2]);
  } else {
    std::fprintf(stderr,
                 "usage: bench_direct paper [SEEDS] | methods [SEEDS] | starts [SEEDS] | growth | "
                 "figure DIR\n");
    return 2;
  }
  return 0;
}
