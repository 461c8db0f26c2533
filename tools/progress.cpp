#include "progress.hpp"

#include <unistd.h>

namespace trackcover::tools {
namespace {

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// A redraw at most this often (s): a few times a second is readable and costs nothing.
constexpr double kRedrawSeconds = 0.25;

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_permille_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::Update(long done, long total) {
  if (!enabled_ || total <= 0) return;
  const int permille = static_cast<int>(1000 * done / total);
  if (permille == last_permille_) return;  // redraw at most 1000 times
  last_permille_ = permille;
  const double elapsed = Seconds(std::chrono::steady_clock::now() - start_);
  const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / done : 0.0;
  constexpr int kWidth = 30;
  const int filled = permille * kWidth / 1000;
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %ld/%ld  %.1fs elapsed, ETA %.1fs ", label_.c_str(), bar.c_str(),
               done, total, elapsed, eta);
  std::fflush(stderr);
}

PlanProgressLine::PlanProgressLine(std::string label)
    : PlanProgressLine(std::move(label), stderr, ::isatty(STDERR_FILENO) == 1, 1.0) {}

PlanProgressLine::PlanProgressLine(std::string label, std::FILE* out, bool terminal,
                                   double delay_seconds)
    : label_(std::move(label)), out_(out), enabled_(terminal), delay_seconds_(delay_seconds) {}

PlanProgressLine::~PlanProgressLine() {
  Finish();
}

void PlanProgressLine::Finish() {
  if (shown_) std::fputc('\n', out_);
  shown_ = false;
  enabled_ = false;
}

planners::PlanProgressSink PlanProgressLine::Sink() {
  if (!enabled_) return {};  // planners skip their reports then
  return [this](const planners::PlanProgress& progress) { Show(progress); };
}

void PlanProgressLine::Show(const planners::PlanProgress& progress) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {  // the plan's first report: its clock starts here, not at the precomputation
    started_ = true;
    start_ = now;
  }
  const double elapsed = Seconds(now - start_);
  if (elapsed < delay_seconds_) return;
  if (shown_ && Seconds(now - last_shown_) < kRedrawSeconds) return;
  last_shown_ = now;
  shown_ = true;
  // \033[K clears what a longer previous line left.
  std::fprintf(out_, "\r%s: %s, iteration %d, J %.4g, violation %.3g m^2, %.1fs\033[K",
               label_.c_str(), progress.stage, progress.iterations, progress.objective,
               progress.violation, elapsed);
  std::fflush(out_);
}

}  // namespace trackcover::tools
