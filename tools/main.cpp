// trackcover: closed-loop simulator for mobile sensor networks tracking a maneuvering target.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli_common.hpp"
#include "commands.hpp"
#include "trackcover/render/video_encoder.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/scenario.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "trackcover: plan, simulate and evaluate mobile sensor networks that must detect a "
      "maneuvering target (Wei & Ferrari, IEEE TAC 2015)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "trackcover 0.1.0");
  trackcover::tools::AddValidateCommand(app);
  trackcover::tools::AddRunCommand(app);
  trackcover::tools::AddMonteCarloCommand(app);
  trackcover::tools::AddPlanCommand(app);
  trackcover::tools::AddFigureCommand(app);
  trackcover::tools::AddCoverageCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const trackcover::sim::ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const trackcover::tools::UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const trackcover::sim::OutputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());  // a full disk or a NaN: named, not a bug
    return 1;
  } catch (const trackcover::render::VideoError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());  // ffmpeg's own words, not an internal bug
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
