#pragma once
// The subcommands of `trackcover`, one overload per parsed options struct (command_line.hpp).
// Errors are thrown: UsageError/ScenarioError -> exit 2, anything else -> exit 1 (main.cpp).
#include "command_line.hpp"

namespace trackcover::tools {

void RunCommand(const ValidateOptions& options);
void RunCommand(const RunOptions& options);
void RunCommand(const MonteCarloOptions& options);
void RunCommand(const PlanOptions& options);
void RunCommand(const FigureOptions& options);
void RunCommand(const CoverageOptions& options);

}  // namespace trackcover::tools
