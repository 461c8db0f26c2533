#pragma once
// Subcommands of `trackcover`. Each Add* registers one CLI11 subcommand whose callback does
// the work; errors are thrown (UsageError/ScenarioError -> exit 2, anything else -> exit 1).
#include <CLI/CLI.hpp>

namespace trackcover::tools {

void AddValidateCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddMonteCarloCommand(CLI::App& app);
void AddPlanCommand(CLI::App& app);
void AddFigureCommand(CLI::App& app);
void AddCoverageCommand(CLI::App& app);

}  // namespace trackcover::tools
