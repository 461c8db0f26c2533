#pragma once
// A one-line progress bar on stderr, shown only when stderr is a terminal.
#include <chrono>
#include <string>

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

}  // namespace trackcover::tools
