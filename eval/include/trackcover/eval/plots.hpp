#pragma once
// fig8.png, fig7.png and (with a closed-loop planner) fig_loop.png through gnuplot (Debian's
// gnuplot-nox, pngcairo terminal). The data and the script of each figure are written atomically
// into DIR/plots/ (re-run `gnuplot fig8.gp` there to restyle), gnuplot renders to a temporary name
// and the PNG is renamed into DIR. The same data give the same PNG bytes with the same gnuplot,
// cairo and fonts.
#include <filesystem>
#include <string>
#include <vector>

#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::eval {

// Throws sim::InputError naming gnuplot-nox when no gnuplot is on PATH (checked before a run).
void CheckGnuplotAvailable();

// The data and scripts of the figures (DIR/plots/fig8.csv, fig8.gp, fig7.csv, fig7.gp, and
// fig_loop.csv, fig_loop.gp, empty when the run has no closed-loop planner).
struct MonteCarloPlots {
  std::string fig8_csv, fig8_gp, fig7_csv, fig7_gp;
  std::string loop_csv, loop_gp;
};

// Fig. 8: mean and mean +- 3 SD over the conditions of metric 1 and metric 3. Fig. 7: every
// planner on condition `example` alone (metrics 1 and 2, and metric 3). fig_loop: open loop
// (dashed) and closed loop (solid) of each planner in one colour, the fraction of targets
// reported by t and inside some FoV at t, mean over the conditions. Writes nothing; a
// non-finite value throws sim::OutputError naming its file.
MonteCarloPlots BuildMonteCarloPlots(const std::filesystem::path& dir,
                                     const sim::Scenario& scenario, const JournalHeader& header,
                                     const std::vector<PlannerSummary>& summaries,
                                     const ConditionOutcome& example);

// Writes the data and scripts into DIR/plots and renders DIR/fig8.png, DIR/fig7.png and
// DIR/fig_loop.png (when it has its data).
void WriteMonteCarloPlots(const std::filesystem::path& dir, const MonteCarloPlots& plots);

}  // namespace trackcover::eval
