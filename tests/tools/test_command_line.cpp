// The command-line grammar alone (tools/command_line.hpp): what a parse returns, without
// running a command.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace {

using trackcover::tools::ParseCommandLine;
using trackcover::tools::ParsedCommandLine;

ParsedCommandLine Parse(std::vector<std::string> args) {
  args.insert(args.begin(), "trackcover");
  std::vector<const char*> argv;
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  return ParseCommandLine(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("command line: a subcommand parses into its options struct", "[command_line]") {
  const ParsedCommandLine parsed =
      Parse({"run", "s.yaml", "--seed", "7", "--param", "a=1", "--param", "b=2", "--video", "v.mp4",
             "--size", "640x360", "--force"});
  REQUIRE(parsed.command);
  CHECK(parsed.exit_code == 0);
  CHECK(parsed.err.empty());
  const auto* run = std::get_if<trackcover::tools::RunOptions>(&*parsed.command);
  REQUIRE(run != nullptr);
  CHECK(run->file == "s.yaml");
  CHECK(run->overrides.seed == 7u);
  CHECK(run->overrides.params == std::vector<std::string>{"a=1", "b=2"});
  CHECK(run->video.video == "v.mp4");
  CHECK(run->video.size == "640x360");
  CHECK(run->video.force);   // --force covers the video outputs too
  CHECK(run->targets == 0);  // the scenario's targets

  const ParsedCommandLine mc = Parse({"montecarlo", "s.yaml", "--planners", "grid"});
  REQUIRE(mc.command);
  const auto* options = std::get_if<trackcover::tools::MonteCarloOptions>(&*mc.command);
  REQUIRE(options != nullptr);
  CHECK(options->planners == "grid");
  CHECK(options->conditions == 100);
}

TEST_CASE("command line: help and version exit 0 with their text", "[command_line]") {
  const ParsedCommandLine version = Parse({"--version"});
  CHECK_FALSE(version.command);
  CHECK(version.exit_code == 0);
  CHECK(version.out == "trackcover 0.1.0\n");
  const ParsedCommandLine help = Parse({"run", "--help"});
  CHECK_FALSE(help.command);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--video"));
}

TEST_CASE("command line: usage errors exit 2 with a message and run nothing", "[command_line]") {
  const std::vector<std::vector<std::string>> bad = {
      {},
      {"frobnicate"},
      {"run"},
      {"run", "s.yaml", "--seed", "notanumber"},
      {"run", "s.yaml", "--targets", "0"},
      {"run", "s.yaml", "--size", "640x360"},
      {"montecarlo", "s.yaml", "--resume", "--force"},
      {"coverage", "s.yaml", "--time", "1", "--at", "1,2", "--radius", "1", "--exact", "--fast"},
  };
  for (const auto& args : bad) {
    const ParsedCommandLine parsed = Parse(args);
    INFO((args.empty() ? std::string("(no arguments)") : args[0]));
    CHECK_FALSE(parsed.command);
    CHECK(parsed.exit_code == 2);
    CHECK_FALSE(parsed.err.empty());
  }
  CHECK_THAT(Parse({"run", "s.yaml", "--fps", "24"}).err,
             Catch::Contains("--fps and --size need --video or --frames"));
  CHECK_THAT(Parse({"montecarlo", "s.yaml", "--resume", "--force"}).err,
             Catch::Contains("pick one"));
}

namespace {

// Every option of `subcommand` that takes a value, read off its --help (a new option is
// covered without editing this list).
std::vector<std::string> ValueOptions(const std::string& subcommand) {
  const std::string help = Parse({subcommand, "--help"}).out;
  std::vector<std::string> options;
  std::size_t begin = 0;
  while (begin < help.size()) {
    const std::size_t end = std::min(help.find('\n', begin), help.size());
    const std::string line = help.substr(begin, end - begin);
    begin = end + 1;
    const std::size_t dash = line.find("--");
    if (dash == std::string::npos || line.find_first_not_of(' ') != dash) continue;
    const std::size_t space = line.find(' ', dash);
    if (space == std::string::npos || space + 1 >= line.size()) continue;
    // "--out TEXT", "--seed UINT", "--at X,Y"; a flag shows "Excludes: ..." or its help.
    const std::string type = line.substr(space + 1, line.find(' ', space + 1) - space - 1);
    if (type.empty() || type[0] < 'A' || type[0] > 'Z' || type.back() == ':') continue;
    options.push_back(line.substr(dash, space - dash));
  }
  return options;
}

// Good values for the options a subcommand requires, and a good value for any other.
std::vector<std::string> Required(const std::string& subcommand) {
  if (subcommand == "coverage") return {"--time", "1", "--at", "1,2", "--radius", "3"};
  return {};
}

}  // namespace

TEST_CASE("command line: every option that takes a value refuses an empty one", "[command_line]") {
  // `--seed ''`, `--out ''` and `--conditions ''` silently became the defaults.
  for (const std::string sub : {"validate", "run", "montecarlo", "plan", "figure", "coverage"}) {
    const std::vector<std::string> options = ValueOptions(sub);
    CHECK(options.size() >= 2);
    for (const std::string& option : options) {
      INFO(sub << " " << option);
      std::vector<std::string> args = {sub, "s.yaml"};
      const std::vector<std::string> required = Required(sub);
      for (std::size_t i = 0; i < required.size(); i += 2) {
        if (required[i] == option) continue;
        args.push_back(required[i]);
        args.push_back(required[i + 1]);
      }
      args.push_back(option);
      args.push_back("");
      const ParsedCommandLine parsed = Parse(args);
      CHECK_FALSE(parsed.command);
      CHECK(parsed.exit_code == 2);
      CHECK_THAT(parsed.err, Catch::Contains(option) && Catch::Contains("empty"));
    }
    std::vector<std::string> args = {sub, ""};
    for (const std::string& arg : Required(sub)) args.push_back(arg);
    const ParsedCommandLine parsed = Parse(args);
    INFO(sub << " FILE");
    CHECK(parsed.exit_code == 2);
    CHECK_THAT(parsed.err, Catch::Contains("FILE") && Catch::Contains("empty"));
  }
}

TEST_CASE("command line: numbers parse strictly, --seed as the file's seed key", "[command_line]") {
  // --seed -1, 2^64 and 400 digits were accepted and wrapped; --targets 0x10 read as 16.
  const std::vector<std::vector<std::string>> bad = {
      {"run", "s.yaml", "--seed", "-1"},
      {"run", "s.yaml", "--seed", "18446744073709551616"},
      {"run", "s.yaml", "--seed", std::string(400, '9')},
      {"run", "s.yaml", "--seed", " 7"},
      {"run", "s.yaml", "--seed", "7.0"},
      {"run", "s.yaml", "--seed", "1e3"},
      {"plan", "s.yaml", "--seed", "0x10"},
      {"figure", "s.yaml", "--seed", "+-1"},
      {"montecarlo", "s.yaml", "--seed", "-0"},
      {"run", "s.yaml", "--targets", "0x10"},
      {"run", "s.yaml", "--targets", " 5"},
      {"run", "s.yaml", "--targets", "5 "},
      {"run", "s.yaml", "--targets", "1000001"},
      {"montecarlo", "s.yaml", "--initial-conditions", "1e3"},
      {"montecarlo", "s.yaml", "--targets", "-5"},
      {"montecarlo", "s.yaml", "--threads", "4097"},
      {"montecarlo", "s.yaml", "--threads", "99999999999999999999"},
      {"plan", "s.yaml", "--threads", "1025"},
      {"figure", "s.yaml", "--sensor", "-1"},
      {"figure", "s.yaml", "--width", "799"},
      {"figure", "s.yaml", "--width", "1e3"},
      {"run", "s.yaml", "--video", "v.mp4", "--fps", "nan"},
      {"run", "s.yaml", "--video", "v.mp4", "--fps", "inf"},
      {"run", "s.yaml", "--video", "v.mp4", "--fps", "0x1p3"},
      {"run", "s.yaml", "--video", "v.mp4", "--fps", "30fps"},
      {"run", "s.yaml", "--video", "v.mp4", "--fps", "+-3"},
  };
  for (const auto& args : bad) {
    INFO(args[0] << " " << args[2] << " '" << args.back() << "'");
    const ParsedCommandLine parsed = Parse(args);
    CHECK_FALSE(parsed.command);
    CHECK(parsed.exit_code == 2);
    const std::string& option = args[args.size() - 2];
    CHECK_THAT(parsed.err, Catch::StartsWith("error: " + option + ": expected"));
  }
  const auto seed_of = [](std::vector<std::string> args) {
    const ParsedCommandLine parsed = Parse(std::move(args));
    REQUIRE(parsed.command);
    return std::get<trackcover::tools::RunOptions>(*parsed.command).overrides.seed;
  };
  CHECK(seed_of({"run", "s.yaml", "--seed", "18446744073709551615"}) == 18446744073709551615u);
  CHECK(seed_of({"run", "s.yaml", "--seed", "+5"}) == 5u);  // as the file reads seed: +5
  CHECK(seed_of({"run", "s.yaml", "--seed", "007"}) == 7u);
  CHECK_FALSE(seed_of({"run", "s.yaml"}));
  const ParsedCommandLine fps = Parse({"run", "s.yaml", "--video", "v.mp4", "--fps", "-3"});
  REQUIRE(fps.command);  // a number: its range is checked with the scenario (exit 2 there)
  CHECK(std::get<trackcover::tools::RunOptions>(*fps.command).video.fps == -3.0);
  const ParsedCommandLine mc =
      Parse({"montecarlo", "s.yaml", "--threads", "0", "--initial-conditions", "+12"});
  REQUIRE(mc.command);
  const auto& options = std::get<trackcover::tools::MonteCarloOptions>(*mc.command);
  CHECK(options.threads == 0);
  CHECK(options.conditions == 12);
  CHECK(options.targets == 1000);
}
