// The plan progress line (tools/progress.hpp): shown only on a terminal, only once the plan
// has taken its delay, at most a few times a second, and ended by Finish.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>
#include <thread>

#include "progress.hpp"

using namespace trackcover;

namespace {

std::string Contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

}  // namespace

TEST_CASE("plan progress prints only on a terminal, at most a few times a second", "[tools]") {
  std::FILE* out = std::tmpfile();
  REQUIRE(out != nullptr);
  {
    tools::PlanProgressLine quiet("plan x / vim", out, false, 0.0);
    CHECK_FALSE(quiet.Sink());  // planners skip their reports for an empty sink
  }
  CHECK(Contents(out).empty());
  {
    tools::PlanProgressLine line("plan x / vim", out, true, 0.0);
    const planners::PlanProgressSink sink = line.Sink();
    REQUIRE(sink);
    sink({"optimising", 7, 0.5, 2.25});
    sink({"optimising", 8, 0.6, 1.0});  // within a quarter second of the first: not drawn
    const std::string first = Contents(out);
    CHECK(first.find("plan x / vim: optimising, iteration 7, J 0.5, violation 2.25 m^2") !=
          std::string::npos);
    CHECK(first.find("iteration 8") == std::string::npos);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sink({"optimising", 9, 0.7, 0.0});
    CHECK(Contents(out).find("iteration 9") != std::string::npos);
    line.Finish();
    sink({"optimising", 10, 0.8, 0.0});  // after Finish: nothing
    const std::string done = Contents(out);
    CHECK(done.back() == '\n');
    CHECK(done.find("iteration 10") == std::string::npos);
  }
  {
    // A plan quicker than the delay prints nothing.
    std::FILE* quick = std::tmpfile();
    tools::PlanProgressLine line("plan x / vim", quick, true, 60.0);
    line.Sink()({"optimising", 1, 0.1, 0.0});
    line.Finish();
    CHECK(Contents(quick).empty());
    std::fclose(quick);
  }
  std::fclose(out);
}
