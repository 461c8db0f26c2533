// Resource limits (sim/resources.hpp): the shipped and benchmarked sizes load, absurd ones are
// refused at the key to change, and the memory estimate bounds what is really allocated.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "support/paper_fig5.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/coverage_field.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/resources.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace {

using trackcover::sim::LoadScenarioText;
using trackcover::sim::ScenarioError;

std::string ReadScenario(const std::string& name) {
  std::ifstream in(trackcover::testing::ShippedScenarioPath(name));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// paper_fig5 with one textual edit (the regex must match).
std::string Fig5With(const std::string& pattern, const std::string& replacement) {
  const std::string text = ReadScenario(trackcover::testing::kPaperFig5File);
  const std::string edited = std::regex_replace(text, std::regex(pattern), replacement);
  REQUIRE(edited != text);
  return edited;
}

// The error's key path, and that its message names the file and a line.
std::string RefusedKey(const std::string& text) {
  try {
    LoadScenarioText(text, "edit.yaml");
  } catch (const ScenarioError& e) {
    CHECK(e.where().file == "edit.yaml");
    CHECK(e.where().line > 0);
    return e.key_path();
  }
  FAIL("the scenario was accepted");
  return "";
}

trackcover::sim::Scenario Fig4Scenario() {
  return trackcover::testing::LoadShippedScenario("paper_fig4.yaml");
}

// paper_fig4's target (Table I) at 50 uniform times, on 2 threads.
trackcover::sim::FastCoverage Fig4Marginals(const trackcover::sim::Scenario& scenario) {
  const auto model = trackcover::sim::CoverageModel::Build(scenario);
  std::vector<double> times;
  for (int k = 1; k <= 50; ++k) times.push_back(scenario.t0 + k * (scenario.tf - scenario.t0) / 50);
  return trackcover::sim::FastCoverage(model, times, 2);
}

}  // namespace

TEST_CASE("resources: shipped scenarios and the benchmarked n = 1000, K = 500 are allowed",
          "[resources]") {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios")) {
    CHECK_NOTHROW(trackcover::sim::LoadScenarioFile(entry.path().string()));
  }
  const auto big = LoadScenarioText(Fig5With("count: 20", "count: 1000"), "n1000.yaml");
  REQUIRE(big.NumSensors() == 1000);
  REQUIRE(big.NumSteps() == 500);
  CHECK_NOTHROW(trackcover::sim::CheckMarginalTable(big, 500, 2));
}

TEST_CASE("resources: absurd sizes are refused at the key to change", "[resources]") {
  // 10^10 belief cells.
  CHECK(RefusedKey(ReadScenario(trackcover::testing::kPaperFig5File) +
                   "coverage:\n  cell_size: 0.005\n") == "coverage.cell_size");
  // 10^9 steps (K must stay an int), and 5e7 steps whose mission record would not fit.
  CHECK(RefusedKey(Fig5With("time_step: 0.1", "time_step: 0.00000005")) == "time_step");
  CHECK(RefusedKey(Fig5With("time_step: 0.1", "time_step: 0.000001")) == "time_step");
  // 10^7 sensors: one group too large, or many groups adding up.
  CHECK(RefusedKey(Fig5With("count: 20", "count: 10000000")) == "sensors[0].count");
  const std::string group =
      "  - count: 60000\n    fov_radius: 5\n    dynamics: {model: single_integrator, "
      "max_speed: 10}\n    initial_positions: uniform\n";
  CHECK(RefusedKey(Fig5With("sensors:\\n(  [- ].*\\n)+", "sensors:\n" + group + group)) ==
        "sensors[1].count");
  // A target that crosses kilometres per interval with a wide speed support.
  CHECK(RefusedKey(Fig5With("speed: \\{distribution: uniform, low: 13, high: 16\\}",
                            "speed: {distribution: uniform, low: 0, high: 100000}")) ==
        "target.intervals[0]");
  // A point-mass speed of 10^12 m/s: a tiny kernel, but offsets beyond any int.
  CHECK(RefusedKey(Fig5With("speed: \\{distribution: uniform, low: 18, high: 22\\}",
                            "speed: {distribution: uniform, low: 1e12, high: 1e12}")) ==
        "target.intervals[1]");
  // A start far narrower than the cell it is averaged over.
  CHECK(RefusedKey(Fig5With("covariance: \\[\\[10, 0\\], \\[0, 10\\]\\]",
                            "covariance: [[1e-20, 0], [0, 10]]") +
                   "coverage:\n  cell_size: 1\n") == "target.initial_position.covariance");
  // Hulls Box2D cannot resolve.
  CHECK(RefusedKey(Fig5With("hull_radius: 0.5", "hull_radius: 0.001")) == "sensors[0].hull_radius");
}

TEST_CASE("resources: the marginal-table estimate bounds the real table", "[resources]") {
  // paper_fig4's target (Table I) at 50 uniform times: real bytes <= estimate <= 10 x real.
  const auto scenario = Fig4Scenario();
  const trackcover::sim::FastCoverage fast = Fig4Marginals(scenario);
  const double real = static_cast<double>(fast.MemoryBytes());
  const double estimate = trackcover::sim::EstimateResources(scenario, 1, 50).marginal_bytes;
  CHECK(estimate >= real);
  CHECK(estimate <= 10.0 * real);
}

TEST_CASE("resources: a planner's coverage field is estimated from above and refused when too big",
          "[resources]") {
  const auto scenario = Fig4Scenario();
  const trackcover::sim::FastCoverage fast = Fig4Marginals(scenario);
  const double r = scenario.sensors.front().fov_radius;
  const trackcover::sim::CoverageField field(fast, r, 2);
  const double estimate = trackcover::sim::CoverageField::EstimateBytes(fast, r);
  CHECK(estimate >= static_cast<double>(field.MemoryBytes()));
  CHECK(estimate <= 2.0 * static_cast<double>(field.MemoryBytes()));
  CHECK_NOTHROW(trackcover::sim::CheckCoverageField(scenario, 50, estimate));
  try {
    trackcover::sim::CheckCoverageField(scenario, 50, 9e9);
    FAIL("a 9 GB field was accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.key_path() == "region");  // paper_fig4 leaves the cell automatic
    CHECK(std::string(e.what()).find("P_d field") != std::string::npos);
  }
}

TEST_CASE("resources: a huge coverage.margin is blamed on the margin, not the cell",
          "[resources]") {
  // The region alone fits the grid: the margin is what passes the limit, whatever the cell.
  const std::string edited =
      Fig5With("planner:", "coverage: {cell_size: 1, margin: 1e308}\nplanner:");
  try {
    LoadScenarioText(edited, "edit.yaml");
    FAIL("the margin was accepted");
  } catch (const ScenarioError& e) {
    INFO(e.what());
    CHECK(e.key_path() == "coverage.margin");
    CHECK(e.where().line > 0);
    CHECK_THAT(e.message(), Catch::Contains("lower coverage.margin"));
  }
  // A grid too fine for the region itself still names the cell.
  CHECK(RefusedKey(Fig5With("planner:", "coverage: {cell_size: 0.001, margin: 1}\nplanner:")) ==
        "coverage.cell_size");
}

TEST_CASE("resources: too many threads for the marginal table are blamed on the thread option",
          "[resources]") {
  const auto scenario =
      trackcover::testing::LoadShippedScenario(trackcover::testing::kPaperFig5File);
  CHECK_NOTHROW(trackcover::sim::CheckMarginalTable(scenario, scenario.NumSteps(), 1));
  try {
    trackcover::sim::CheckMarginalTable(scenario, scenario.NumSteps(), 4096, "--threads");
    FAIL("4096 threads' buffers were accepted");
  } catch (const trackcover::sim::InputError& e) {
    INFO(e.what());
    CHECK_THAT(std::string(e.what()),
               Catch::StartsWith("--threads 4096: ") && Catch::Contains("use at most"));
  }
}

TEST_CASE("resources: the P_d field estimate from sizes alone bounds the real field",
          "[resources]") {
  // What the up-front check (planners/preflight.hpp) uses, against the field really built.
  const auto scenario = Fig4Scenario();
  const trackcover::sim::FastCoverage fast = Fig4Marginals(scenario);
  const double r = scenario.sensors.front().fov_radius;
  const double real = trackcover::sim::CoverageField::EstimateBytes(fast, r);
  const double estimate = trackcover::sim::EstimateCoverageFieldBytes(scenario, 50, r);
  CHECK(estimate >= real);
  CHECK(estimate <= 5.0 * real);
}

TEST_CASE("resources: coverage precomputation work is refused up front at the key to change",
          "[resources]") {
  // fov_radius 0.25 makes the automatic cell 0.05 m: 1.6e8 nodes pass the grid limit, but the
  // beliefs alone would take ~1e14 multiply-adds (hours). Both are refused at load, in ms.
  const auto start = std::chrono::steady_clock::now();
  CHECK(RefusedKey(Fig5With("fov_radius: 5 ", "fov_radius: 0.25 ")) == "region");
  CHECK(RefusedKey(ReadScenario(trackcover::testing::kPaperFig5File) +
                   "coverage: {cell_size: 0.05}\n") == "coverage.cell_size");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
  try {
    LoadScenarioText(Fig5With("fov_radius: 5 ", "fov_radius: 0.25 "), "edit.yaml");
  } catch (const ScenarioError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("multiply-adds to precompute, more than the "
                                                      "limit of 1e+12"));
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("set coverage.cell_size above the automatic"));
  }
  // 0.25 m cells load (the beliefs take ~2.4e11), but their time marginals at K = 500 pass the
  // limit: refused before FastCoverage starts, at time_step for the world's steps.
  const auto fine = LoadScenarioText(
      ReadScenario(trackcover::testing::kPaperFig5File) + "coverage: {cell_size: 0.25}\n",
      "fine.yaml");
  try {
    trackcover::sim::CheckMarginalTable(fine, fine.NumSteps(), 1);
    FAIL("the marginal table's work was accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.key_path() == "time_step");
    CHECK_THAT(std::string(e.what()), Catch::Contains("multiply-adds"));
  }
  CHECK_NOTHROW(trackcover::sim::CheckMarginalTable(fine, 50, 1));
  // The shipped scenarios' work at K = 500 is far below the limit.
  for (const char* name :
       {"paper_fig4.yaml", "paper_fig5.yaml", "double_integrator.yaml", "open_field_normal.yaml"}) {
    const auto r =
        trackcover::sim::EstimateResources(trackcover::testing::LoadShippedScenario(name), 1, 500);
    CHECK(r.belief_work + r.marginal_work < 0.05 * trackcover::sim::limits::kMaxCoverageWork);
  }
}

TEST_CASE("resources: the planners' coverage fields count their work too", "[resources]") {
  const auto scenario = Fig4Scenario();
  const trackcover::sim::FastCoverage fast = Fig4Marginals(scenario);
  const double r = scenario.sensors.front().fov_radius;
  const double work = trackcover::sim::CoverageField::EstimateWork(fast, r);
  CHECK(work > 0.0);
  CHECK_NOTHROW(trackcover::sim::CheckCoverageField(scenario, 50, 0.0, work));
  // vim at steps = 500 on n = 1000 (one radius): ten times the 50-time field.
  const auto big = LoadScenarioText(Fig5With("count: 20", "count: 1000"), "n1000.yaml");
  CHECK_NOTHROW(trackcover::sim::CheckCoverageField(big, 500, 0.0, 10.0 * work));
  try {
    trackcover::sim::CheckCoverageField(scenario, 50, 0.0, 2e12);
    FAIL("2e12 multiply-adds of fields were accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.key_path() == "region");
    CHECK_THAT(std::string(e.what()), Catch::Contains("P_d fields"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("multiply-adds"));
  }
}
