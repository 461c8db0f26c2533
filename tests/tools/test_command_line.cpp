// The command-line grammar alone (tools/command_line.hpp): what a parse returns, without
// running a command.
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
  CHECK(run->video.force);  // --force covers the video outputs too
  CHECK(run->targets == 1);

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
