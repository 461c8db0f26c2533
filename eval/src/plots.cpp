#include "trackcover/eval/plots.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <string>

#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/temporaries.hpp"

namespace trackcover::eval {
namespace {

namespace fs = std::filesystem;
using sim::FormatNumber;

// Distinct on white, and in the same order in both figures.
constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                   "#9467bd", "#8c564b", "#e377c2", "#17becf"};

// Appends ",v1,v2,...": one append per piece (GCC 12 warns falsely on "," + std::string).
void AppendCells(std::string& row, std::initializer_list<double> values) {
  for (double v : values) {
    row += ',';
    row += FormatNumber(v);
  }
}

// Single-quoted: only ' needs doubling. A newline would end the command mid-string, so text
// that may hold one (the scenario name) goes through sim::OneLine first.
std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string WordLists(const std::vector<std::string>& planners) {
  std::string names, colors;
  for (std::size_t p = 0; p < planners.size(); ++p) {
    names += (p > 0 ? " " : "") + planners[p];
    colors += std::string(p > 0 ? " " : "") + kColors[p % std::size(kColors)];
  }
  return "names = " + GnuplotQuote(names) + "\ncolors = " + GnuplotQuote(colors) +
         "\nn = words(names)\n";
}

std::string Preamble(const std::string& png, int width, int height) {
  return "if (!exists(\"out\")) out = " + GnuplotQuote("../" + png) +
         "\n"
         "set encoding utf8\n"
         "set terminal pngcairo size " +
         std::to_string(width) + "," + std::to_string(height) +
         " font 'DejaVu Sans,11' noenhanced\n"
         "set output out\n"
         "set datafile separator ','\n"
         "set grid lc rgb '#dddddd'\n"
         "set key top right\n";
}

void RunGnuplot(const fs::path& plots, const std::string& script, const fs::path& png) {
  const std::string part = png.filename().string() + ".part";
  const std::string command = "cd " + sim::ShellQuote(plots.string()) + " && gnuplot -e " +
                              sim::ShellQuote("out=" + GnuplotQuote(part)) + " " +
                              sim::ShellQuote(script) + " 2>&1";
  const sim::TemporaryScope scope;  // a SIGINT waits for gnuplot and removes its .part file
  sim::CheckInterrupted();
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = ::pclose(pipe);
  const fs::path rendered = plots / part;
  try {
    sim::CheckInterrupted();  // before judging gnuplot: a Ctrl-C reaches it too
  } catch (const sim::Interrupted&) {
    std::error_code ignored;
    fs::remove(rendered, ignored);
    throw;
  }
  if (status != 0 || !fs::exists(rendered) || fs::file_size(rendered) == 0) {
    std::error_code ignored;
    fs::remove(rendered, ignored);
    throw sim::OutputError("gnuplot failed on " + (plots / script).string() + ": " + output);
  }
  std::error_code ec;
  fs::rename(rendered, png, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(rendered, ec);
    throw sim::OutputError("cannot rename " + rendered.string() + " to " + png.string() + ": " +
                           reason);
  }
}

// fig_loop: every label's reported and inside fractions; a planner's open and closed labels share
// its colour, the open one dashed.
void BuildLoopPlot(const fs::path& plots, const sim::Scenario& scenario,
                   const JournalHeader& header, const std::vector<PlannerSummary>& summaries,
                   MonteCarloPlots& out) {
  const std::vector<std::string>& labels = header.spec.planners;
  std::vector<std::string> bases;
  std::string names, colors, dashes;
  for (std::size_t p = 0; p < labels.size(); ++p) {
    const PlannerLabel label = ParseLabel(labels[p]);
    auto at = std::find(bases.begin(), bases.end(), label.planner);
    if (at == bases.end()) at = bases.insert(bases.end(), label.planner);
    const std::size_t color = static_cast<std::size_t>(at - bases.begin());
    names += (p > 0 ? " " : "") + labels[p];
    colors += std::string(p > 0 ? " " : "") + kColors[color % std::size(kColors)];
    dashes += std::string(p > 0 ? " " : "") + (label.closed ? "1" : "2");
  }
  out.loop_csv = sim::BuildOutput(plots / "fig_loop.csv", [&] {
    std::string data = "# t";
    for (const std::string& p : labels) data += "," + p + "_reported," + p + "_inside";
    data += "\n";
    for (int k = 0; k < header.num_steps; ++k) {
      data += FormatNumber(scenario.TimeAt(k + 1));
      for (const PlannerSummary& s : summaries) {
        AppendCells(data, {s.reports.reported.mean[k], s.instant.mean[k]});
      }
      data += "\n";
    }
    return data;
  });
  out.loop_gp =
      "# Open against closed loop, written by trackcover montecarlo from fig_loop.csv.\n"
      "# Run here with `gnuplot fig_loop.gp` to redraw ../fig_loop.png.\n" +
      Preamble("fig_loop.png", 1400, 560) + "names = " + GnuplotQuote(names) +
      "\ncolors = " + GnuplotQuote(colors) + "\ndashes = " + GnuplotQuote(dashes) +
      "\nn = words(names)\n"
      "set xrange [" +
      FormatNumber(scenario.t0) + ":" + FormatNumber(scenario.tf) +
      "]\n"
      "set multiplot layout 1,2 title " +
      GnuplotQuote(sim::OneLine(scenario.name) + ": open loop (dashed) and closed loop (solid), " +
                   "mean over " + std::to_string(header.conditions.size()) +
                   " initial conditions, " + std::to_string(header.spec.num_targets) +
                   " targets each") +
      "\n"
      "set xlabel 't (s)'\n"
      "set yrange [0:1]\n"
      "set ylabel 'fraction of targets a sensor reported in (T0, t]'\n"
      "set title 'detection by t'\n"
      "set key bottom right\n"
      "plot for [i=1:n] 'fig_loop.csv' using 1:(column(2*i)) with lines lw 2 "
      "dt int(word(dashes,i)) lc rgb word(colors,i) title word(names,i)\n"
      "set ylabel 'fraction of targets inside some FoV at t'\n"
      "set title 'keeping the target in view'\n"
      "set yrange [0:*]\n"
      "set key top right\n"
      "plot for [i=1:n] 'fig_loop.csv' using 1:(column(2*i+1)) with lines lw 2 "
      "dt int(word(dashes,i)) lc rgb word(colors,i) title word(names,i)\n"
      "unset multiplot\n";
}

}  // namespace

void CheckGnuplotAvailable() {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return;
    start = end + 1;
  }
  throw sim::InputError(
      "gnuplot not found on PATH; it draws fig7.png and fig8.png: install Debian's gnuplot-nox "
      "(apt-get install gnuplot-nox) or pass --no-plots");
}

MonteCarloPlots BuildMonteCarloPlots(const fs::path& dir, const sim::Scenario& scenario,
                                     const JournalHeader& header,
                                     const std::vector<PlannerSummary>& summaries,
                                     const ConditionOutcome& example) {
  const fs::path plots = dir / "plots";
  MonteCarloPlots out;
  const std::vector<std::string>& planners = header.spec.planners;
  const int steps = header.num_steps;
  const std::string xrange =
      "set xrange [" + FormatNumber(scenario.t0) + ":" + FormatNumber(scenario.tf) + "]\n";

  // fig8.csv: t, then per planner: metric 1 mean, sd, metric 3 mean, sd.
  out.fig8_csv = sim::BuildOutput(plots / "fig8.csv", [&] {
    std::string data = "# t";
    for (const std::string& p : planners) {
      data += "," + p + "_analytic_mean," + p + "_analytic_sd," + p + "_detection_mean," + p +
              "_detection_sd";
    }
    data += "\n";
    for (int k = 0; k < steps; ++k) {
      data += FormatNumber(scenario.TimeAt(k + 1));
      for (const PlannerSummary& s : summaries) {
        AppendCells(data, {s.analytic.mean[k], s.analytic.sd[k], s.track_detection.mean[k],
                           s.track_detection.sd[k]});
      }
      data += "\n";
    }
    return data;
  });
  const std::string n_text = std::to_string(header.conditions.size());
  out.fig8_gp =
      "# Fig. 8 of Wei & Ferrari (2015), written by trackcover montecarlo from fig8.csv.\n"
      "# Run here with `gnuplot fig8.gp` to redraw ../fig8.png.\n" +
      Preamble("fig8.png", 1400, 560) + WordLists(planners) + xrange +
      "set multiplot layout 1,2 title " +
      GnuplotQuote(sim::OneLine(scenario.name) + ": mean (line) and mean ± 3 SD (band) over " +
                   n_text + " initial conditions, " + std::to_string(header.spec.num_targets) +
                   " target tracks each") +
      "\n"
      "set style fill transparent solid 0.15 noborder\n"
      "set xlabel 't (s)'\n"
      "set ylabel 'sum_i P_d(i, t)  (eq. 14-15, analytic)'\n"
      "set title 'instantaneous detection probability'\n"
      "set yrange [0:*]  # the band is clipped to what a probability can be; fig8.csv has it all\n"
      "plot for [i=1:n] 'fig8.csv' using 1:(column(4*i-2)-3*column(4*i-1)):"
      "(column(4*i-2)+3*column(4*i-1)) with filledcurves lc rgb word(colors,i) notitle, \\\n"
      "     for [i=1:n] 'fig8.csv' using 1:(column(4*i-2)) with lines lw 2 lc rgb "
      "word(colors,i) title word(names,i)\n"
      "set ylabel 'fraction of tracks detected in (T0, t]  (empirical)'\n"
      "set title 'track detection by t'\n"
      "set yrange [0:1]\n"
      "set key top left\n"
      "plot for [i=1:n] 'fig8.csv' using 1:(column(4*i)-3*column(4*i+1)):"
      "(column(4*i)+3*column(4*i+1)) with filledcurves lc rgb word(colors,i) notitle, \\\n"
      "     for [i=1:n] 'fig8.csv' using 1:(column(4*i)) with lines lw 2 lc rgb "
      "word(colors,i) title word(names,i)\n"
      "unset multiplot\n";

  // fig7.csv: t, then per planner: metric 1, metric 2, metric 3 of the one condition.
  const double m = static_cast<double>(header.spec.Tracks());
  out.fig7_csv = sim::BuildOutput(plots / "fig7.csv", [&] {
    std::string data = "# t";
    for (const std::string& p : planners) {
      data += "," + p + "_analytic," + p + "_instant," + p + "_detection";
    }
    data += "\n";
    for (int k = 0; k < steps; ++k) {
      data += FormatNumber(scenario.TimeAt(k + 1));
      for (const PlannerOutcome& o : example.planners) {
        AppendCells(data, {o.pd_sum[k], static_cast<double>(o.counts.inside[k]) / m,
                           static_cast<double>(o.counts.detected[k]) / m});
      }
      data += "\n";
    }
    return data;
  });
  out.fig7_gp =
      "# Fig. 7 of Wei & Ferrari (2015) for one initial condition, written by trackcover "
      "montecarlo from fig7.csv.\n"
      "# Run here with `gnuplot fig7.gp` to redraw ../fig7.png.\n" +
      Preamble("fig7.png", 1400, 560) + WordLists(planners) + xrange +
      "set multiplot layout 1,2 title " +
      GnuplotQuote(sim::OneLine(scenario.name) + ": initial condition " +
                   std::to_string(example.condition) + " (seed " + std::to_string(example.seed) +
                   "), " + std::to_string(header.spec.num_targets) + " target tracks") +
      "\n"
      "set xlabel 't (s)'\n"
      "set ylabel 'probability of detection at t'\n"
      "set title 'sum_i P_d (line, eq. 15) and fraction of tracks inside some FoV (dots)'\n"
      "plot for [i=1:n] 'fig7.csv' using 1:(column(3*i)) with points pt 7 ps 0.25 lc rgb "
      "word(colors,i) notitle, \\\n"
      "     for [i=1:n] 'fig7.csv' using 1:(column(3*i-1)) with lines lw 2 lc rgb "
      "word(colors,i) title word(names,i)\n"
      "set ylabel 'fraction of tracks detected in (T0, t]'\n"
      "set title 'track detection by t (empirical)'\n"
      "set key top left\n"
      "plot for [i=1:n] 'fig7.csv' using 1:(column(3*i+1)) with lines lw 2 lc rgb "
      "word(colors,i) title word(names,i)\n"
      "unset multiplot\n";
  if (LoopOf(planners) != LoopMode::kOpen) BuildLoopPlot(plots, scenario, header, summaries, out);
  return out;
}

void WriteMonteCarloPlots(const fs::path& dir, const MonteCarloPlots& plots) {
  const fs::path plots_dir = dir / "plots";
  const bool loop = !plots.loop_gp.empty();
  std::vector<std::string> files = {"fig8.csv", "fig8.gp", "fig7.csv", "fig7.gp"};
  if (loop) files.insert(files.end(), {"fig_loop.csv", "fig_loop.gp"});
  sim::MadeFolders made = sim::MakeFolders(plots_dir, files);
  sim::WriteFileAtomically(plots_dir / "fig8.csv", plots.fig8_csv);
  sim::WriteFileAtomically(plots_dir / "fig8.gp", plots.fig8_gp);
  sim::WriteFileAtomically(plots_dir / "fig7.csv", plots.fig7_csv);
  sim::WriteFileAtomically(plots_dir / "fig7.gp", plots.fig7_gp);
  if (loop) {
    sim::WriteFileAtomically(plots_dir / "fig_loop.csv", plots.loop_csv);
    sim::WriteFileAtomically(plots_dir / "fig_loop.gp", plots.loop_gp);
  }
  made.Keep();
  RunGnuplot(plots_dir, "fig8.gp", dir / "fig8.png");
  RunGnuplot(plots_dir, "fig7.gp", dir / "fig7.png");
  if (loop) RunGnuplot(plots_dir, "fig_loop.gp", dir / "fig_loop.png");
}

}  // namespace trackcover::eval
