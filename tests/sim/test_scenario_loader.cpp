// The strict scenario loader: the shipped scenarios load with the paper's values, and every
// class of bad input is rejected with file, line, column, key path and what was expected.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "support/paper_fig5.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace {

using trackcover::sim::DistributionKind;
using trackcover::sim::DynamicsKind;
using trackcover::sim::InitialPositions;
using trackcover::sim::LoadScenarioFile;
using trackcover::sim::LoadScenarioText;
using trackcover::sim::Scenario;
using trackcover::sim::ScenarioError;
using trackcover::sim::SourceLocation;

const std::string kFile = "test.yaml";

// Line numbers matter: the tests below refer to them.
const std::string kBase =
    "name: test\n"                                                      // 1
    "seed: 7\n"                                                         // 2
    "region: {x_min: 0, x_max: 100, y_min: -50, y_max: 50}\n"           // 3
    "horizon: {t0: 0, tf: 20}\n"                                        // 4
    "time_step: 0.5\n"                                                  // 5
    "target:\n"                                                         // 6
    "  initial_position:\n"                                             // 7
    "    mean: [10, 0]\n"                                               // 8
    "    covariance: [[4, 1], [1, 3]]\n"                                // 9
    "  intervals:\n"                                                    // 10
    "    - start: 0\n"                                                  // 11
    "      end: 10\n"                                                   // 12
    "      heading: {distribution: uniform, low: -pi/3, high: pi/4}\n"  // 13
    "      speed: {distribution: uniform, low: 1, high: 2}\n"           // 14
    "    - start: 10\n"                                                 // 15
    "      end: 20\n"                                                   // 16
    "      heading: {distribution: truncated_normal, mean: 0, sd: 0.2, low: -0.5, high: 0.5}\n"
    "      speed: {distribution: truncated_normal, mean: 3, sd: 1, low: 0, high: 6}\n"  // 18
    "sensors:\n"                                                                        // 19
    "  - count: 2\n"                                                                    // 20
    "    fov_radius: 5\n"                                                               // 21
    "    dynamics: {model: single_integrator, max_speed: 10}\n"                         // 22
    "    initial_positions: [[10, 10], [20, 10]]\n"                                     // 23
    "  - count: 3\n"                                                                    // 24
    "    fov_radius: 4\n"                                                               // 25
    "    hull_radius: 0.25\n"                                                           // 26
    "    dynamics:\n"                                                                   // 27
    "      model: double_integrator\n"                                                  // 28
    "      max_accel: 2\n"                                                              // 29
    "      damping: 0.1\n"                                                              // 30
    "    initial_positions: uniform\n"                                                  // 31
    "planner:\n"                                                                        // 32
    "  name: grid\n"                                                                    // 33
    "  params: {spacing: 3, mode: fast}\n"                                              // 34
    "coverage: {cell_size: 1, margin: 5}\n";                                            // 35

// `from` must occur exactly once, so a test cannot silently edit the wrong line.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  REQUIRE(text.find(from, pos + 1) == std::string::npos);
  return text.replace(pos, from.size(), to);
}

std::string Line(const std::string& text, int line) {
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) {
    begin = text.find('\n', begin);
    REQUIRE(begin != std::string::npos);
    ++begin;
  }
  return text.substr(begin, text.find('\n', begin) - begin);
}

// 1-based column where `needle` starts on `line`; a '|' in the needle marks the column instead
// (for values whose text also occurs earlier on the line).
int ColumnOf(const std::string& text, int line, const std::string& needle) {
  std::string plain = needle;
  std::size_t offset = 0;
  if (const auto bar = plain.find('|'); bar != std::string::npos) {
    plain.erase(bar, 1);
    offset = bar;
  }
  const auto pos = Line(text, line).find(plain);
  REQUIRE(pos != std::string::npos);
  return static_cast<int>(pos + offset) + 1;
}

ScenarioError LoadError(const std::string& text) {
  try {
    LoadScenarioText(text, kFile);
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("expected a ScenarioError");
  throw std::logic_error("unreachable");
}

void CheckError(const ScenarioError& e, int line, int column, const std::string& key_path,
                const std::string& expected) {
  INFO(e.what());
  CHECK(e.where().file == kFile);
  CHECK(e.where().line == line);
  CHECK(e.where().column == column);
  CHECK(e.key_path() == key_path);
  CHECK_THAT(e.message(), Catch::Contains(expected));
  const std::string prefix = kFile + ":" + std::to_string(line) + ":" + std::to_string(column) +
                             ": " + (key_path.empty() ? "" : key_path + ": ");
  CHECK_THAT(std::string(e.what()), Catch::StartsWith(prefix));
}

// Replaces `from` by `to` on `line`, expects the error at the start of `to` (or `at`).
void CheckEdit(const std::string& from, const std::string& to, int line, const std::string& at,
               const std::string& key_path, const std::string& expected) {
  const std::string text = Replace(kBase, from, to);
  CheckError(LoadError(text), line, ColumnOf(text, line, at), key_path, expected);
}

std::string ScenarioPath(const std::string& name) {
  return trackcover::testing::ShippedScenarioPath(name);
}

}  // namespace

TEST_CASE("loader: the base test scenario loads with every value", "[scenario_loader]") {
  const Scenario s = LoadScenarioText(kBase, kFile);
  CHECK(s.name == "test");
  CHECK(s.source_file == kFile);
  CHECK(s.seed == 7);
  CHECK(s.region.x_max == 100.0);
  CHECK(s.region.y_min == -50.0);
  CHECK(s.NumSteps() == 40);
  CHECK(s.targets[0].model.initial_covariance(0, 1) == 1.0);
  REQUIRE(s.targets[0].model.intervals.size() == 2);
  const auto& second = s.targets[0].model.intervals[1];
  CHECK(second.start == 10.0);
  CHECK(second.end == 20.0);
  CHECK(second.heading.kind == DistributionKind::kTruncatedNormal);
  CHECK(second.heading.sd == 0.2);
  CHECK(second.speed.mean == 3.0);
  CHECK(second.speed.high == 6.0);
  REQUIRE(s.NumSensors() == 5);
  CHECK(s.sensors[0].dynamics.kind == DynamicsKind::kSingleIntegrator);
  CHECK(s.sensors[0].hull_radius == 0.5);  // the default
  REQUIRE(s.sensors[1].initial_position.has_value());
  CHECK(s.sensors[1].initial_position->x() == 20.0);
  CHECK(s.sensors[4].dynamics.kind == DynamicsKind::kDoubleIntegrator);
  CHECK(s.sensors[4].hull_radius == 0.25);
  CHECK(s.sensors[4].fov_radius == 4.0);
  CHECK_FALSE(s.sensors[4].initial_position.has_value());
  CHECK(s.planner.name == "grid");
  CHECK(s.planner.where.line == 33);
  CHECK(s.planner.where.column == 3);
  REQUIRE(s.planner.params.size() == 2);
  CHECK(s.planner.params[0].key == "spacing");
  CHECK(s.planner.params[0].value == "3");
  CHECK(s.planner.params[0].where.line == 34);
  CHECK(s.planner.params[0].where.column == ColumnOf(kBase, 34, "3"));
  CHECK(s.planner.params[1].value == "fast");
  REQUIRE(s.coverage.cell_size.has_value());
  CHECK(*s.coverage.cell_size == 1.0);
  CHECK(*s.coverage.margin == 5.0);
}

TEST_CASE("loader: every file in scenarios/ loads", "[scenario_loader]") {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const Scenario s = LoadScenarioFile(entry.path().string());
    CHECK(s.name == entry.path().stem().string());
    CHECK(s.source_file == entry.path().string());
    CHECK(s.NumSensors() > 0);
    const auto positions = InitialPositions(s, s.seed);
    CHECK(positions.size() == s.sensors.size());
    ++count;
  }
  CHECK(count >= 4);
}

TEST_CASE("loader: paper_fig5 is exactly Table I", "[scenario_loader]") {
  const Scenario s = trackcover::testing::PaperFig5Scenario();  // the tests' fixture, too
  CHECK(s.t0 == 0.0);
  CHECK(s.tf == 50.0);
  CHECK(s.NumSteps() == 500);
  CHECK(s.targets[0].model.initial_mean == Eigen::Vector2d(20.0, 180.0));
  CHECK(s.targets[0].model.initial_covariance ==
        Eigen::Matrix2d(Eigen::Vector2d(10.0, 10.0).asDiagonal()));
  REQUIRE(s.targets[0].model.intervals.size() == 5);
  const double heading_low[5] = {-M_PI / 3, -M_PI / 16, M_PI / 2, -M_PI / 2, -M_PI / 8};
  const double heading_high[5] = {-M_PI / 6, M_PI / 16, 2 * M_PI / 3, -M_PI / 3, M_PI / 8};
  const double speed_low[5] = {13, 18, 11, 21, 10};
  const double speed_high[5] = {16, 22, 14, 26, 14};
  for (int j = 0; j < 5; ++j) {
    INFO("interval " << j);
    const auto& interval = s.targets[0].model.intervals[static_cast<std::size_t>(j)];
    CHECK(interval.start == 10.0 * j);
    CHECK(interval.end == 10.0 * (j + 1));
    CHECK(interval.heading.kind == DistributionKind::kUniform);
    CHECK(interval.heading.low == heading_low[j]);  // exact, not approximately
    CHECK(interval.heading.high == heading_high[j]);
    CHECK(interval.speed.kind == DistributionKind::kUniform);
    CHECK(interval.speed.low == speed_low[j]);
    CHECK(interval.speed.high == speed_high[j]);
  }
  REQUIRE(s.NumSensors() == 20);
  for (const auto& sensor : s.sensors) {
    CHECK(sensor.fov_radius == 5.0);
    CHECK(sensor.hull_radius == 0.5);
    CHECK(sensor.dynamics.kind == DynamicsKind::kSingleIntegrator);
    CHECK_FALSE(sensor.initial_position.has_value());
  }
  CHECK(s.region.x_min == 0.0);
  CHECK(s.region.x_max == 600.0);
  CHECK(s.region.y_min == -150.0);
  CHECK(s.region.y_max == 300.0);

  const Scenario fig4 = LoadScenarioFile(ScenarioPath("paper_fig4.yaml"));
  CHECK(fig4.NumSensors() == 9);
  CHECK(fig4.sensors[0].fov_radius == 6.0);
}

TEST_CASE("loader: open_field_normal and double_integrator", "[scenario_loader]") {
  const Scenario open = LoadScenarioFile(ScenarioPath("open_field_normal.yaml"));
  CHECK(open.NumSensors() == 12);
  CHECK(open.targets[0].model.initial_covariance(0, 1) != 0.0);
  const auto& first = open.targets[0].model.intervals.at(0).heading;
  CHECK(first.kind == DistributionKind::kTruncatedNormal);
  CHECK(first.mean == M_PI);
  CHECK(first.low < M_PI);
  CHECK(first.high > M_PI);
  int explicit_count = 0;
  for (const auto& sensor : open.sensors) explicit_count += sensor.initial_position ? 1 : 0;
  CHECK(explicit_count > 0);
  CHECK(explicit_count < open.NumSensors());

  const Scenario di = LoadScenarioFile(ScenarioPath("double_integrator.yaml"));
  CHECK(di.NumSensors() == 6);
  CHECK(di.sensors[0].dynamics.kind == DynamicsKind::kDoubleIntegrator);
  CHECK(di.sensors[0].dynamics.StateDim() == 4);
}

TEST_CASE("loader: angle strings", "[scenario_loader]") {
  auto heading_low = [](const std::string& angle) {
    const std::string text = Replace(kBase, "low: -pi/3", "low: " + angle);
    return LoadScenarioText(text, kFile).targets[0].model.intervals[0].heading.low;
  };
  CHECK(heading_low("-pi/3") == -M_PI / 3);
  CHECK(heading_low("-pi") == -M_PI);
  CHECK(heading_low("-2pi/3") == -2 * M_PI / 3);
  CHECK(heading_low("-2*pi/3") == -2 * M_PI / 3);
  CHECK(heading_low("'-pi / 16'") == -M_PI / 16);
  CHECK(heading_low("-0.5pi") == -0.5 * M_PI);
  CHECK(heading_low("-60 deg") == -60 * M_PI / 180);
  CHECK(heading_low("\"-30deg\"") == -30 * M_PI / 180);
  CHECK(heading_low("-0.25") == -0.25);
  CHECK(heading_low("0") == 0.0);
}

TEST_CASE("loader: unknown keys", "[scenario_loader]") {
  SECTION("top level") {
    const ScenarioError e = LoadError(kBase + "colour: red\n");
    CheckError(e, 36, 1, "colour", "unknown key 'colour'");
    CHECK_THAT(e.message(), Catch::Contains("allowed keys: name, description, seed"));
  }
  SECTION("nested") {
    CheckEdit("y_max: 50}", "y_max: 50, z_max: 3}", 3, "z_max", "region.z_max",
              "unknown key 'z_max' (allowed keys: x_min, x_max, y_min, y_max)");
  }
  SECTION("a key of another dynamics model") {
    CheckEdit("max_speed: 10}", "max_speed: 10, damping: 3}", 22, "damping",
              "sensors[0].dynamics.damping",
              "unknown key 'damping' for model: single_integrator (allowed keys: model, "
              "max_speed)");
  }
  SECTION("a key of another distribution") {
    CheckEdit("{distribution: uniform, low: 1, high: 2}",
              "{distribution: uniform, low: 1, high: 2, sd: 1}", 14, "sd",
              "target.intervals[0].speed.sd", "for distribution: uniform");
  }
}

TEST_CASE("loader: missing keys point at the enclosing map", "[scenario_loader]") {
  SECTION("top level") {
    const ScenarioError e = LoadError(Replace(kBase, "seed: 7\n", ""));
    CheckError(e, 1, 1, "", "missing required key 'seed'");
    CHECK(std::string(e.what()) == "test.yaml:1:1: missing required key 'seed'");
  }
  SECTION("nested") {
    const std::string text = Replace(kBase, "    fov_radius: 5\n", "");
    CheckError(LoadError(text), 20, 5, "sensors[0]", "missing required key 'fov_radius'");
  }
  SECTION("flow map") {
    const std::string text = Replace(kBase, "{t0: 0, tf: 20}", "{t0: 0}");
    CheckError(LoadError(text), 4, ColumnOf(text, 4, "{"), "horizon", "missing required key 'tf'");
  }
}

TEST_CASE("loader: wrong types", "[scenario_loader]") {
  SECTION("string for a number") {
    CheckEdit("max_speed: 10}", "max_speed: fast}", 22, "fast", "sensors[0].dynamics.max_speed",
              "expected a number, got the string 'fast'");
  }
  SECTION("quoted number") {
    CheckEdit("time_step: 0.5", "time_step: '0.5'", 5, "'0.5'", "time_step",
              "expected a number, got the string '0.5'");
  }
  SECTION("boolean for an integer") {
    CheckEdit("seed: 7", "seed: yes", 2, "yes", "seed",
              "expected a non-negative integer, got the boolean 'yes'");
  }
  SECTION("boolean for a number") {
    CheckEdit("fov_radius: 4", "fov_radius: true", 25, "true", "sensors[1].fov_radius",
              "expected a number, got the boolean 'true'");
  }
  SECTION("non-finite") {
    CheckEdit("time_step: 0.5", "time_step: .inf", 5, ".inf", "time_step",
              "expected a finite number");
    CheckEdit("x_min: 0", "x_min: .nan", 3, ".nan", "region.x_min", "expected a finite number");
  }
  SECTION("list of the wrong length") {
    CheckEdit("mean: [10, 0]", "mean: [10, 0, 3]", 8, "[", "target.initial_position.mean",
              "expected a list of 2 numbers, got a list of 3 items");
  }
  SECTION("list element") {
    CheckEdit("mean: [10, 0]", "mean: [10, abc]", 8, "abc", "target.initial_position.mean[1]",
              "expected a number, got the string 'abc'");
  }
  SECTION("map for a number") {
    CheckEdit("time_step: 0.5", "time_step: {dt: 0.5}", 5, "{", "time_step",
              "expected a number, got a map");
  }
  SECTION("null for a map") {
    const std::string text = Replace(kBase, "coverage: {cell_size: 1, margin: 5}", "coverage:");
    CheckError(LoadError(text), 35, 1, "coverage",
               "expected a map with keys cell_size, margin, "
               "got nothing (null)");
  }
  SECTION("non-integer count") {
    CheckEdit("count: 2", "count: 2.5", 20, "2.5", "sensors[0].count",
              "expected a non-negative integer, got the number 2.5");
  }
  SECTION("unknown dynamics model") {
    CheckEdit("model: double_integrator", "model: unicycle", 28, "unicycle",
              "sensors[1].dynamics.model",
              "expected one of single_integrator, double_integrator, lti, got the string "
              "'unicycle'");
  }
  SECTION("initial positions neither 'uniform' nor a list") {
    CheckEdit("initial_positions: uniform", "initial_positions: random", 31, "random",
              "sensors[1].initial_positions", "expected the string 'uniform' or a list of 3");
  }
  SECTION("planner param that is not a scalar") {
    CheckEdit("mode: fast}", "mode: [fast]}", 34, "[fast]", "planner.params.mode",
              "expected a scalar");
  }
}

TEST_CASE("loader: duplicate keys", "[scenario_loader]") {
  SECTION("top level") {
    const std::string text = Replace(kBase, "seed: 7\n", "seed: 7\nseed: 8\n");
    CheckError(LoadError(text), 3, 1, "seed", "duplicate key 'seed' (first given at line 2)");
  }
  SECTION("in a flow map") {
    CheckEdit("x_max: 100,", "x_min: 100,", 3, "x_min: 100", "region.x_min",
              "duplicate key 'x_min'");
  }
  SECTION("in planner params") {
    CheckEdit("mode: fast}", "spacing: 4}", 34, "spacing: 4", "planner.params.spacing",
              "duplicate key 'spacing'");
  }
}

TEST_CASE("loader: out-of-range values", "[scenario_loader]") {
  SECTION("negative fov radius") {
    CheckEdit("fov_radius: 5", "fov_radius: -5", 21, "-5", "sensors[0].fov_radius",
              "must be > 0, got -5");
  }
  SECTION("hull radius <= 0") {
    CheckEdit("hull_radius: 0.25", "hull_radius: 0", 26, "0", "sensors[1].hull_radius",
              "must be > 0, got 0");
  }
  SECTION("time_step <= 0") {
    CheckEdit("time_step: 0.5", "time_step: 0", 5, "0", "time_step", "must be > 0, got 0");
    CheckEdit("time_step: 0.5", "time_step: -0.1", 5, "-0.1", "time_step", "must be > 0");
  }
  SECTION("horizon tf <= t0") {
    CheckEdit("tf: 20}", "tf: 0}", 4, "0}", "horizon.tf", "must be greater than t0 = 0, got 0");
  }
  SECTION("horizon not an integer number of steps") {
    CheckEdit("time_step: 0.5", "time_step: 0.3", 5, "0.3", "time_step",
              "is not an integer number of time steps");
    CheckEdit("time_step: 0.5", "time_step: 30", 5, "30", "time_step", "longer than the horizon");
    // 20 / 0.1 is not exactly 200 in floating point; the tolerance accepts it.
    CHECK(LoadScenarioText(Replace(kBase, "time_step: 0.5", "time_step: 0.1"), kFile).NumSteps() ==
          200);
  }
  SECTION("region x_max <= x_min") {
    CheckEdit("x_max: 100", "x_max: -1", 3, "-1", "region.x_max",
              "must be greater than x_min = 0, got -1");
  }
  SECTION("sensor count 0") {
    CheckEdit("count: 2", "count: 0", 20, "0", "sensors[0].count", "must be at least 1, got 0");
    CheckEdit("count: 2", "count: -1", 20, "-1", "sensors[0].count",
              "expected a non-negative integer, got the number -1");
  }
  SECTION("empty sensor list") {
    const auto pos = kBase.find("sensors:\n");
    const auto end = kBase.find("planner:\n");
    const std::string text = kBase.substr(0, pos) + "sensors: []\n" + kBase.substr(end);
    CheckError(LoadError(text), 19, 10, "sensors", "expected a non-empty list of sensor groups");
  }
  SECTION("coverage values") {
    CheckEdit("cell_size: 1", "cell_size: 0", 35, "0", "coverage.cell_size", "must be > 0");
    CheckEdit("margin: 5", "margin: -5", 35, "-5", "coverage.margin", "must be >= 0");
  }
}

TEST_CASE("loader: maneuvering intervals must cover the horizon exactly", "[scenario_loader]") {
  SECTION("gap") {
    CheckEdit("- start: 10", "- start: 12", 15, "12", "target.intervals[1].start",
              "gap: this interval starts at 12 but the previous one ends at 10");
  }
  SECTION("overlap") {
    CheckEdit("- start: 10", "- start: 8", 15, "8", "target.intervals[1].start",
              "overlap: this interval starts at 8 but the previous one ends at 10");
  }
  SECTION("not starting at t0") {
    CheckEdit("- start: 0", "- start: 1", 11, "1", "target.intervals[0].start",
              "the first interval must start at t0 = 0, got 1");
  }
  SECTION("not ending at tf") {
    CheckEdit("end: 20", "end: 19", 16, "19", "target.intervals[1].end",
              "the last interval must end at tf = 20, got 19");
  }
  SECTION("end before start") {
    CheckEdit("end: 10", "end: 0", 12, "0", "target.intervals[0].end",
              "must be greater than start = 0, got 0");
  }
  SECTION("within the tolerance the cover is snapped exact") {
    const Scenario s =
        LoadScenarioText(Replace(kBase, "- start: 10", "- start: 10.0000000000001"), kFile);
    CHECK(s.targets[0].model.intervals[1].start == s.targets[0].model.intervals[0].end);
  }
  SECTION("empty list") {
    const auto pos = kBase.find("  intervals:\n");
    const auto end = kBase.find("sensors:\n");
    const std::string text = kBase.substr(0, pos) + "  intervals: []\n" + kBase.substr(end);
    CheckError(LoadError(text), 10, 14, "target.intervals", "non-empty list");
  }
}

TEST_CASE("loader: heading and speed pdfs", "[scenario_loader]") {
  SECTION("heading high < low") {
    CheckEdit("high: pi/4}", "high: -pi/2}", 13, "-pi/2", "target.intervals[0].heading.high",
              "must be >= low = -1.0471975511965976, got -1.5707963267948966");
  }
  SECTION("heading wider than 2 pi") {
    CheckEdit("high: pi/4}", "high: 2pi}", 13, "2pi", "target.intervals[0].heading.high",
              "is wider than 2 pi");
  }
  SECTION("speed low < 0") {
    CheckEdit("low: 1, high: 2", "low: -1, high: 2", 14, "-1", "target.intervals[0].speed.low",
              "a speed must be >= 0, got -1");
  }
  SECTION("speed high < low") {
    CheckEdit("low: 1, high: 2", "low: 1, high: 0.5", 14, "0.5", "target.intervals[0].speed.high",
              "must be >= low = 1, got 0.5");
  }
  SECTION("truncated normal sd <= 0") {
    CheckEdit("sd: 0.2", "sd: 0", 17, "sd: |0", "target.intervals[1].heading.sd",
              "must be > 0, got 0");
    CheckEdit("sd: 1,", "sd: -1,", 18, "-1", "target.intervals[1].speed.sd", "must be > 0");
  }
  SECTION("unknown distribution") {
    CheckEdit("{distribution: uniform, low: 1", "{distribution: normal, low: 1", 14, "normal",
              "target.intervals[0].speed.distribution",
              "expected one of uniform, truncated_normal, got the string 'normal'");
  }
  SECTION("unparsable angle string") {
    const std::string text = Replace(kBase, "high: pi/4}", "high: quarter}");
    const ScenarioError e = LoadError(text);
    CheckError(e, 13, ColumnOf(text, 13, "quarter"), "target.intervals[0].heading.high",
               "got the string 'quarter'");
    CHECK_THAT(e.message(), Catch::Contains("expected an angle (a number in radians or"));
    CHECK_THAT(e.message(), Catch::Contains("-pi/3"));
    CHECK_THAT(e.message(), Catch::Contains("30deg"));
    CheckEdit("high: pi/4}", "high: pi/0}", 13, "pi/0", "target.intervals[0].heading.high",
              "expected an angle");
    CheckEdit("high: pi/4}", "high: 2pi3}", 13, "2pi3", "target.intervals[0].heading.high",
              "expected an angle");
    CheckEdit("high: pi/4}", "high: '0.5'}", 13, "'0.5'", "target.intervals[0].heading.high",
              "expected an angle");
  }
  SECTION("angle strings are not numbers for speeds") {
    CheckEdit("low: 1, high: 2", "low: 1, high: pi", 14, "pi", "target.intervals[0].speed.high",
              "expected a number, got the string 'pi'");
  }
}

TEST_CASE("loader: initial position covariance", "[scenario_loader]") {
  SECTION("non-symmetric") {
    CheckEdit("[[4, 1], [1, 3]]", "[[4, 1], [2, 3]]", 9, "[[", "target.initial_position.covariance",
              "must be symmetric, got [0][1] = 1 and [1][0] = 2");
  }
  SECTION("not positive definite") {
    CheckEdit("[[4, 1], [1, 3]]", "[[1, 2], [2, 1]]", 9, "[[", "target.initial_position.covariance",
              "must be positive definite");
    CheckEdit("[[4, 1], [1, 3]]", "[[0, 0], [0, 3]]", 9, "[[", "target.initial_position.covariance",
              "must be positive definite");
  }
  SECTION("wrong shape") {
    CheckEdit("[[4, 1], [1, 3]]", "[[4, 1]]", 9, "[[", "target.initial_position.covariance",
              "expected a list of 2 rows");
    CheckEdit("[[4, 1], [1, 3]]", "[[4, 1], [1]]", 9, "[1]",
              "target.initial_position.covariance[1]", "expected a list of 2 numbers");
  }
}

TEST_CASE("loader: explicit initial positions", "[scenario_loader]") {
  SECTION("outside the region") {
    CheckEdit("[20, 10]]", "[200, 10]]", 23, "[200", "sensors[0].initial_positions[1]",
              "position (200, 10) is outside the region x in [0, 100], y in [-50, 50]");
  }
  SECTION("hull crossing the wall") {
    CheckEdit("[[10, 10],", "[[0.2, 10],", 23, "[0.2", "sensors[0].initial_positions[0]",
              "crosses the region's boundary");
  }
  SECTION("overlapping hulls") {
    CheckEdit("[20, 10]]", "[10.5, 10]]", 23, "[10.5", "sensors[0].initial_positions[1]",
              "overlaps the hull at (10, 10) (sensors[0].initial_positions[0])");
  }
  SECTION("not one per vehicle") {
    CheckEdit("[[10, 10], [20, 10]]", "[[10, 10]]", 23, "[[", "sensors[0].initial_positions",
              "expected a list of 2 [x, y] positions");
  }
}

TEST_CASE("loader: lti dynamics", "[scenario_loader]") {
  const std::string old_line = "dynamics: {model: single_integrator, max_speed: 10}";
  SECTION("a valid 4-state model") {
    const Scenario s = LoadScenarioText(
        Replace(kBase, old_line,
                "dynamics: {model: lti, A: [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, "
                "0]], B: [[0, 0], [0, 0], [1, 0], [0, 1]]}"),
        kFile);
    CHECK(s.sensors[0].dynamics.kind == DynamicsKind::kGeneralLti);
    CHECK(s.sensors[0].dynamics.StateDim() == 4);
    CHECK(s.sensors[0].dynamics.b(2, 0) == 1.0);
  }
  SECTION("B with 3 columns") {
    CheckEdit(old_line, "dynamics: {model: lti, A: [[0, 0], [0, 0]], B: [[1, 0, 0], [0, 1, 0]]}",
              22, "[1, 0, 0]", "sensors[0].dynamics.B[0]",
              "expected a list of 2 numbers (a row of a 2x2 matrix)");
  }
  SECTION("B with the wrong number of rows") {
    CheckEdit(old_line,
              "dynamics: {model: lti, A: [[0, 0, 0], [0, 0, 0], [0, 0, 0]], B: [[1, 0], [0, 1]]}",
              22, "[[1, 0]", "sensors[0].dynamics.B", "expected a list of 3 rows");
  }
  SECTION("A not square") {
    CheckEdit(old_line, "dynamics: {model: lti, A: [[0, 0, 0], [0, 0, 0]], B: [[1, 0], [0, 1]]}",
              22, "[0, 0, 0]", "sensors[0].dynamics.A[0]",
              "expected a list of 2 numbers (a row of a 2x2 matrix)");
  }
  SECTION("A smaller than 2x2") {
    CheckEdit(old_line, "dynamics: {model: lti, A: [[0]], B: [[1, 0]]}", 22, "[[0]]",
              "sensors[0].dynamics.A", "nx >= 2");
  }
  SECTION("A missing") {
    CheckEdit(old_line, "dynamics: {model: lti, B: [[1, 0], [0, 1]]}", 22, "{model",
              "sensors[0].dynamics", "missing required key 'A'");
  }
}

TEST_CASE("loader: YAML syntax errors and files", "[scenario_loader]") {
  SECTION("syntax error at the parser's mark") {
    const std::string text = Replace(kBase, "mean: [10, 0]", "mean: [10, 0");
    const ScenarioError e = LoadError(text);
    INFO(e.what());
    CHECK(e.where().file == kFile);
    CHECK(e.where().line == 9);  // yaml-cpp notices the unclosed list on the next line
    CHECK(e.where().column > 0);
    CHECK(e.key_path().empty());
    CHECK_THAT(e.message(), Catch::StartsWith("YAML syntax error: "));
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("test.yaml:9:"));
  }
  SECTION("bad indentation") {
    const ScenarioError e = LoadError("name: a\n  seed: 1\n");
    CHECK(e.where().line == 2);
    CHECK_THAT(e.message(), Catch::Contains("YAML syntax error"));
  }
  SECTION("empty and multi-document texts") {
    CHECK_THAT(LoadError("").message(), Catch::Contains("empty"));
    CHECK_THAT(LoadError("# only a comment\n").message(), Catch::Contains("empty"));
    const ScenarioError two = LoadError(kBase + "---\nname: other\n");
    CHECK(two.where().line == 37);
    CHECK_THAT(two.message(), Catch::Contains("expected one YAML document, found 2"));
    CHECK_THAT(LoadError("- 1\n- 2\n").message(), Catch::Contains("expected a map with keys name"));
  }
  SECTION("a token no node can start with is an error, not an endless run of documents") {
    // yaml-cpp 0.7's LoadAll loops forever on these, allocating (found by the loader fuzzer).
    const ScenarioError lone = LoadError(",");
    CHECK(lone.where().line == 1);
    CHECK(lone.where().column == 1);
    CHECK_THAT(lone.message(), Catch::StartsWith("YAML syntax error: "));
    const ScenarioError after = LoadError(kBase + "---\n,\n");  // after a whole document
    CHECK(after.where().line == 37);
    CHECK(after.where().column == 1);
    CHECK_THAT(after.message(), Catch::StartsWith("YAML syntax error: "));
  }
  SECTION("file not found") {
    const std::string path = "/nonexistent-dir/no-such-scenario.yaml";
    try {
      LoadScenarioFile(path);
      FAIL("expected a ScenarioError");
    } catch (const ScenarioError& e) {
      CHECK(e.where().file == path);
      CHECK(e.where().line == 0);
      CHECK_THAT(e.message(), Catch::Contains("No such file or directory"));
      CHECK_THAT(std::string(e.what()), Catch::StartsWith(path + ": cannot open"));
    }
  }
  SECTION("a directory is not a file") {
    CHECK_THROWS_AS(LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios"),
                    ScenarioError);
  }
  SECTION("errors from a file name the file") {
    try {
      LoadScenarioFile(ScenarioPath(trackcover::testing::kPaperFig5File));
    } catch (...) {
      FAIL("paper_fig5.yaml must load");
    }
  }
}

TEST_CASE("ScenarioError: what() drops the unknown parts", "[scenario_loader]") {
  CHECK(std::string(ScenarioError(SourceLocation{"f.yaml", 3, 7}, "a.b", "bad").what()) ==
        "f.yaml:3:7: a.b: bad");
  CHECK(std::string(ScenarioError(SourceLocation{"f.yaml", 0, 0}, "a.b", "bad").what()) ==
        "f.yaml: a.b: bad");
  CHECK(std::string(ScenarioError(SourceLocation{"f.yaml", 3, 7}, "", "bad").what()) ==
        "f.yaml:3:7: bad");
  CHECK(std::string(ScenarioError(SourceLocation{}, "", "bad").what()) == "bad");
}

TEST_CASE("InitialPositions: reproducible, inside, clear of each other", "[scenario_loader]") {
  const Scenario s = LoadScenarioFile(ScenarioPath("open_field_normal.yaml"));
  const auto a = InitialPositions(s, 11);
  const auto b = InitialPositions(s, 11);
  const auto c = InitialPositions(s, 12);
  REQUIRE(a.size() == s.sensors.size());
  bool any_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i] == b[i]);  // bitwise: same seed, same draws
    const auto& sensor = s.sensors[i];
    if (sensor.initial_position) {
      CHECK(a[i] == *sensor.initial_position);
      CHECK(c[i] == *sensor.initial_position);
    } else {
      any_differs = any_differs || a[i] != c[i];
    }
    const double h = sensor.hull_radius;
    CHECK(a[i].x() >= s.region.x_min + h);
    CHECK(a[i].x() <= s.region.x_max - h);
    CHECK(a[i].y() >= s.region.y_min + h);
    CHECK(a[i].y() <= s.region.y_max - h);
    for (std::size_t j = 0; j < i; ++j) {
      CHECK((a[i] - a[j]).norm() >= h + s.sensors[j].hull_radius);
    }
  }
  CHECK(any_differs);
}

TEST_CASE("InitialPositions: dense packing never overlaps; overfull regions throw",
          "[scenario_loader]") {
  Scenario s = LoadScenarioText(kBase, kFile);
  s.region = {0.0, 10.0, 0.0, 10.0};
  s.sensors.assign(30, s.sensors[4]);  // uniform, hull 0.25
  s.sensors[0].initial_position = Eigen::Vector2d(5.0, 5.0);
  const auto positions = InitialPositions(s, 3);
  CHECK(positions[0] == Eigen::Vector2d(5.0, 5.0));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) CHECK((positions[i] - positions[j]).norm() >= 0.5);
  }

  s.region = {0.0, 2.0, 0.0, 2.0};  // room for a handful of 0.5 m discs, not 30
  try {
    InitialPositions(s, 3);
    FAIL("expected a ScenarioError");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.message(), Catch::Contains("too crowded"));
    CHECK(e.where().file == kFile);
  }
}

TEST_CASE("loader: YAML merge keys and explicit tags are refused at their node",
          "[scenario_loader]") {
  // yaml-cpp reads `<<` as a plain key: in a map of free keys it went unnoticed and the map's
  // own keys were then reported missing.
  CheckEdit("heading: {distribution: uniform, low: -pi/3, high: pi/4}",
            "heading: {<<: {distribution: uniform}, low: -pi/3, high: pi/4}", 13, "<<",
            "target.intervals[0].heading.<<", "merge keys ('<<') are not supported");
  CheckEdit("region: {x_min: 0,", "region: {<<: {x_min: 0}, x_min: 0,", 3, "<<", "region.<<",
            "merge keys");
  // A quoted "<<" is an ordinary key (here an unknown parameter name is the planner's to judge).
  CHECK_NOTHROW(LoadScenarioText(Replace(kBase, "{spacing: 3,", "{\"<<\": 3,"), kFile));
  // yaml-cpp ignores tags: `!!int 0.5` read as 0.5, `!!str 7` as the number 7.
  CheckEdit("time_step: 0.5", "time_step: !!int 0.5", 5, "!!int", "time_step",
            "explicit YAML tags are not supported, got '!!int'");
  CheckEdit("seed: 7", "seed: !!str 7", 2, "!!str", "seed", "got '!!str'");
  CheckEdit("name: test", "name: !custom test", 1, "!custom", "name", "got '!custom'");
  CheckEdit("coverage: {cell_size", "coverage: !!map {cell_size", 35, "!!map", "coverage",
            "got '!!map'");
  CheckEdit("    mean: [10, 0]", "    mean: [10, !!float 0]", 8, "!!float",
            "target.initial_position.mean[1]", "got '!!float'");
}

TEST_CASE("loader: uniform starts need a region wider than the hull, whatever the seed",
          "[scenario_loader]") {
  // InitialPositions keeps a hull inside the walls: no seed can place this one.
  CheckEdit("hull_radius: 0.25", "hull_radius: 50", 26, "50", "sensors[1].hull_radius",
            "uniform starts need the region (100 x 100 m) wider and taller than a hull's "
            "diameter, 100 m");
  CHECK_NOTHROW(LoadScenarioText(Replace(kBase, "hull_radius: 0.25", "hull_radius: 49"), kFile));
}

TEST_CASE("loader: an input is read only up to its size limit, whatever the file",
          "[scenario_loader]") {
  const std::string limit = "larger than the limit of 16 MiB";
  SECTION("an endless device") {
    // Read to the end before, allocating until std::bad_alloc (4 GB on the issue's machine).
    try {
      LoadScenarioFile("/dev/zero");
      FAIL("expected a ScenarioError");
    } catch (const ScenarioError& e) {
      CHECK(e.where().file == "/dev/zero");
      CHECK_THAT(e.message(), Catch::Contains(limit));
    }
  }
  SECTION("a regular file one byte over") {
    const auto path = std::filesystem::temp_directory_path() / "trackcover_oversized.yaml";
    {
      std::ofstream out(path, std::ios::binary);
      const std::string line = "# " + std::string(1021, 'x') + "\n";  // 1 KiB
      for (int i = 0; i < 16 * 1024; ++i) out << line;
      out << "#";
    }
    REQUIRE(std::filesystem::file_size(path) == 16u * 1024 * 1024 + 1);
    CHECK_THROWS_WITH(LoadScenarioFile(path.string()), Catch::Contains(limit));
    CHECK_THROWS_WITH(trackcover::sim::ReadScenarioBytes(path.string()), Catch::Contains(limit));
    std::filesystem::remove(path);
  }
}

TEST_CASE("loader: unstable, unsteerable or too fast vehicles are refused at their key",
          "[scenario_loader]") {
  // The base scenario: a 20 s horizon, steps of 0.5 s, hulls of 0.5 m (group 0) and 0.25 m.
  const std::string old_line = "dynamics: {model: single_integrator, max_speed: 10}";
  SECTION("a state that grows beyond the limit over the horizon") {
    CheckEdit(old_line, "dynamics: {model: lti, A: [[0.5, 0], [0, 0.5]], B: [[10, 0], [0, 10]]}",
              22, "[[0.5", "sensors[0].dynamics.A",
              "the state could grow by exp(0.5 x 20 s) = 2.2e+04 over the horizon, more than "
              "the limit of 1e+03");
    CheckEdit(old_line, "dynamics: {model: lti, A: [[1e6, 0], [0, 1e6]], B: [[1, 0], [0, 1]]}", 22,
              "[[1e6", "sensors[0].dynamics.A", "could grow by exp(1e+06 x 20 s) = inf");
    // A growing mode among stable ones, complex: exp(0.4 x 20) = 3e3.
    CheckEdit(old_line,
              "dynamics: {model: lti, A: [[-1, 0, 0], [0, 0.4, 2], [0, -2, 0.4]], B: [[1, 0], "
              "[0, 1], [1, 1]]}",
              22, "[[-1", "sensors[0].dynamics.A", "real part 0.4 1/s");
  }
  SECTION("an unstable mode no input reaches: the LQR has no finite gain") {
    CheckEdit(old_line, "dynamics: {model: lti, A: [[0.05, 0], [0, 0]], B: [[0, 0], [0, 1]]}", 22,
              "[[0.05", "sensors[0].dynamics.A",
              "its unstable eigenvalue 0.05 is out of B's reach");
  }
  SECTION("more states than the limit") {
    std::string rows;
    for (int i = 0; i < 17; ++i) {
      rows += std::string(i ? ", " : "") + "[" + std::string(i ? "0" : "-1");
      for (int j = 1; j < 17; ++j) rows += ", 0";
      rows += "]";
    }
    std::string b_rows = "[1, 0], [0, 1]";
    for (int i = 2; i < 17; ++i) b_rows += ", [0, 0]";
    CheckEdit(old_line, "dynamics: {model: lti, A: [" + rows + "], B: [" + b_rows + "]}", 22,
              "[[-1", "sensors[0].dynamics.A", "has 17 rows: a state of more than 16 dimensions");
  }
  SECTION("a top speed Box2D would need over a million sub-steps per step for") {
    CheckEdit("max_speed: 10}", "max_speed: 1e7}", 22, "1e7", "sensors[0].dynamics.max_speed",
              "top speed of up to 1.41e+07 m/s");
    CheckEdit("max_accel: 2", "max_accel: 1e6", 29, "1e6", "sensors[1].dynamics.max_accel",
              "Box2D sub-steps of at most 0.5 m (min(hull diameter, 1 m)) per step, more than "
              "the limit of 1e+06");
    // Nilpotent, so it never grows, but its velocity is 1e300 per metre.
    CheckEdit(old_line, "dynamics: {model: lti, A: [[0, 1e300], [0, 0]], B: [[1, 0], [0, 1]]}", 22,
              "[[1, 0]", "sensors[0].dynamics.B", "top speed of up to");
  }
  SECTION("what stays allowed") {
    // Growth exp(0.3 x 20) = 403, a stable oscillator, an undamped double integrator.
    for (const char* dynamics :
         {"dynamics: {model: lti, A: [[0.3, 0], [0, 0.3]], B: [[10, 0], [0, 10]]}",
          "dynamics: {model: lti, A: [[0, 0, 1, 0], [0, 0, 0, 1], [-4, 0, -0.5, 0], [0, -4, 0, "
          "-0.5]], B: [[0, 0], [0, 0], [1, 0], [0, 1]]}",
          "dynamics: {model: double_integrator, max_accel: 3, damping: 0}",
          "dynamics: {model: lti, A: [[0, 0], [0, 0]], B: [[0, 0], [0, 0]]}"}) {
      INFO(dynamics);
      CHECK_NOTHROW(LoadScenarioText(Replace(kBase, old_line, dynamics), kFile));
    }
  }
}

TEST_CASE("loader: a truncated normal's support lies a finite number of sd from its mean",
          "[scenario_loader]") {
  // 13-16 sd out is a valid pdf (normal_tail.hpp computes it); 1e320 sd is not a number.
  CHECK_NOTHROW(LoadScenarioText(
      Replace(kBase, "mean: 3, sd: 1, low: 0, high: 6", "mean: 0, sd: 1, low: 13, high: 16"),
      kFile));
  CheckEdit("mean: 3, sd: 1, low: 0", "mean: 3, sd: 1e-320, low: 0", 18, "1e-320",
            "target.intervals[1].speed.sd", "is too small for the support");
}

TEST_CASE("loader: the sensor model's detection probability and false-alarm rate",
          "[scenario_loader]") {
  const Scenario defaults = LoadScenarioText(kBase, kFile);
  CHECK(defaults.sensors[0].detection_probability == 1.0);
  CHECK(defaults.sensors[0].false_alarm_rate == 0.0);
  const Scenario s = LoadScenarioText(
      Replace(kBase, "    fov_radius: 5\n",
              "    fov_radius: 5\n    detection_probability: 0.9\n    false_alarm_rate: 0.02\n"),
      kFile);
  CHECK(s.sensors[1].detection_probability == 0.9);
  CHECK(s.sensors[0].false_alarm_rate == 0.02);
  CHECK(s.sensors[2].detection_probability == 1.0);  // the second group keeps the defaults
  CheckEdit("fov_radius: 5\n", "fov_radius: 5\n    detection_probability: 1.5\n", 22, "1.5",
            "sensors[0].detection_probability", "must be a probability in [0, 1], got 1.5");
  CheckEdit("fov_radius: 5\n", "fov_radius: 5\n    false_alarm_rate: -1\n", 22, "-1",
            "sensors[0].false_alarm_rate", "must be >= 0, got -1");
  CheckEdit("fov_radius: 5\n", "fov_radius: 5\n    false_alarm_rate: 11\n", 22, "11",
            "sensors[0].false_alarm_rate", "must be at most 10 false detections per step");
}

namespace {

// kBase's target model as an item of `targets:` (lines 7-18 two spaces deeper, the first one
// "  - initial_position:").
std::string TargetItem() {
  const auto from = kBase.find("  initial_position:");
  const std::string model = kBase.substr(from, kBase.find("sensors:\n") - from);
  std::string item;
  for (std::size_t begin = 0; begin < model.size();) {
    const std::size_t end = model.find('\n', begin);
    item += "  " + model.substr(begin, end - begin + 1);
    begin = end + 1;
  }
  return item.replace(0, 4, "  - ");
}

}  // namespace

TEST_CASE("loader: several targets, each a model with a count", "[scenario_loader]") {
  const std::string item = TargetItem();
  const std::string head = kBase.substr(0, kBase.find("target:\n"));
  const std::string tail = kBase.substr(kBase.find("sensors:\n"));
  const std::string two = head + "targets:\n" + item + item + "    count: 3\n" + tail;
  const Scenario s = LoadScenarioText(two, kFile);
  REQUIRE(s.targets.size() == 2);
  CHECK(s.targets[0].count == 1);
  CHECK(s.targets[1].count == 3);
  CHECK(s.targets[1].key_path == "targets[1]");
  CHECK(s.NumTargets() == 4);
  CHECK(s.GroupOfTarget(0) == 0);
  CHECK(s.GroupOfTarget(3) == 1);
  CHECK(s.GroupOfTarget(4) == 0);  // track m follows target m mod 4
  CHECK(s.targets[1].model.intervals.size() == 2);
  CHECK(s.Where("targets[1].intervals[1]").line == 27);  // item 1 spans lines 19-30

  SECTION("an empty list, both keys, neither key") {
    CheckError(LoadError(head + "targets: []\n" + tail), 6, 10, "targets",
               "expected a non-empty list of target models");
    CheckError(LoadError(head + "targets:\n" + item + kBase.substr(kBase.find("target:\n"))), 7, 3,
               "targets", "give either target (one model) or targets (a list of models), not both");
    CheckError(LoadError(head + tail), 1, 1, "", "missing required key 'target'");
  }
  SECTION("count") {
    CheckError(LoadError(head + "targets:\n" + item + "    count: 0\n" + tail), 19, 12,
               "targets[0].count", "must be at least 1, got 0");
    CheckError(LoadError(head + "targets:\n" + item + "    count: 20000\n" + tail), 19, 12,
               "targets[0].count", "must be at most 10000");
    // count belongs to an item of targets:, not to target:.
    CheckError(LoadError(Replace(kBase, "target:\n", "target:\n  count: 2\n")), 7, 3,
               "target.count", "unknown key 'count'");
  }
}

TEST_CASE("loader: the belief section", "[scenario_loader]") {
  CHECK(LoadScenarioText(kBase, kFile).belief.particles == 2000);
  const Scenario s =
      LoadScenarioText(kBase + "belief: {particles: 500, resample_threshold: 0.25}\n", kFile);
  CHECK(s.belief.particles == 500);
  CHECK(s.belief.resample_threshold == 0.25);
  CheckError(LoadError(kBase + "belief: {particles: 0}\n"), 36, 21, "belief.particles",
             "must be at least 1, got 0");
  CheckError(LoadError(kBase + "belief: {particles: 100000000}\n"), 36, 21, "belief.particles",
             "must be at most 1e+07 per target");
  CheckError(LoadError(kBase + "belief: {resample_threshold: 0}\n"), 36, 30,
             "belief.resample_threshold", "must be in (0, 1]");
  CheckError(LoadError(kBase + "belief: {resample_threshold: 1.5}\n"), 36, 30,
             "belief.resample_threshold", "must be in (0, 1]");
  // Within the per-target limit, but 10^7 particles x 100 targets pass the memory limit.
  const std::string many = kBase.substr(0, kBase.find("target:\n")) + "targets:\n" + TargetItem() +
                           "    count: 100\n" + kBase.substr(kBase.find("sensors:\n"));
  CHECK_THROWS_WITH(LoadScenarioText(many + "belief: {particles: 10000000}\n", kFile),
                    Catch::Contains("belief.particles") && Catch::Contains("particles x 100 "));
}
