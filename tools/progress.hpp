#pragma once
// Progress on stderr, shown only when stderr is a terminal: a bar for counted work (montecarlo's
// conditions, a mission's steps), and a status line for a plan that iterates.
#include <chrono>
#include <cstdio>
#include <string>

#include "trackcover/planners/context.hpp"

namespace trackcover::tools {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void Update(long done, long total);

 private:
  std::string label_;
  bool enabled_;
  int last_permille_ = -1;
  std::chrono::steady_clock::time_point start_;
};

// A plan's iterations, J and separation violation on one line, redrawn at most four times a
// second once the plan has taken a second since its first report (quicker plans print nothing).
class PlanProgressLine {
 public:
  explicit PlanProgressLine(std::string label);
  // Writes to `out` as if it were a terminal when `terminal`, from `delay_seconds` on.
  PlanProgressLine(std::string label, std::FILE* out, bool terminal, double delay_seconds);
  ~PlanProgressLine();
  PlanProgressLine(const PlanProgressLine&) = delete;
  PlanProgressLine& operator=(const PlanProgressLine&) = delete;
  // A sink that reports here; it must not outlive this line.
  planners::PlanProgressSink Sink();
  // Ends the line (a newline if it was shown); later reports print nothing.
  void Finish();

 private:
  void Show(const planners::PlanProgress& progress);

  std::string label_;
  std::FILE* out_;
  bool enabled_;
  double delay_seconds_;
  std::chrono::steady_clock::time_point start_;  // of the first report
  std::chrono::steady_clock::time_point last_shown_;
  bool started_ = false;
  bool shown_ = false;
};

}  // namespace trackcover::tools
