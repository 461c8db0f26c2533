// Output plumbing (sim/output_files.hpp): no NaN or infinity is ever written, the error names
// the file and the column or key, and a failed write (a full disk) leaves nothing behind.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>

#include "trackcover/sim/output_files.hpp"

namespace {

namespace fs = std::filesystem;
using trackcover::sim::OutputError;

// The message of the OutputError `f` throws.
template <typename F>
std::string OutputErrorOf(F&& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  FAIL("no OutputError");
  return "";
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("trackcover_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("output files: a NaN in a per-step table names the file, column, step and entity",
          "[output_files]") {
  std::vector<std::vector<Eigen::Vector2d>> rows(3, std::vector<Eigen::Vector2d>(3));
  rows[1][2].y() = std::numeric_limits<double>::quiet_NaN();
  const std::string message = OutputErrorOf([&] {
    trackcover::sim::BuildOutput("out/trajectories.csv", [&] {
      return trackcover::sim::PerStepTableCsv("step,time,vehicle,x,y", {0.0, 0.1, 0.2}, rows);
    });
  });
  CHECK(message.find("out/trajectories.csv: column 'y' (step 1, vehicle 2): NaN") == 0);
  rows[1][2].y() = 0.0;
  CHECK_NOTHROW(trackcover::sim::PerStepTableCsv("step,time,vehicle,x,y", {0.0, 0.1, 0.2}, rows));
}

TEST_CASE("output files: a non-finite JSON value names its key", "[output_files]") {
  trackcover::sim::JsonObject json;
  json.Add("fine", 1.0);
  CHECK(OutputErrorOf([&] {
          json.Add("objective", std::numeric_limits<double>::infinity());
        }).find("key 'objective': +infinity") == 0);
  CHECK(OutputErrorOf([&] {
          json.Add("history", std::vector<double>{1.0, -std::numeric_limits<double>::infinity()});
        }).find("key 'history'[1]: -infinity") == 0);
  CHECK(OutputErrorOf([&] { trackcover::sim::FormatNumber(std::nan("")); }).find("NaN") == 0);
}

// Needs /dev/full, so hidden from the discovered tests ("[.dev_full]"): ctest runs it as
// sim.output_files.dev_full (tests/CMakeLists.txt), whose SKIP_REGULAR_EXPRESSION matches the
// warning below, so where /dev/full is missing ctest reports it Skipped, not Passed. By hand:
//   build/bin/test_sim "[dev_full]"
// TRACKCOVER_DEV_FULL replaces the path, to see the skip where /dev/full exists:
//   TRACKCOVER_DEV_FULL=/nonexistent ctest --test-dir build -R dev_full
// (an existing file that is not a full device would make the case fail).
TEST_CASE("output files: a full disk gives an error naming the file and leaves no temporary",
          "[output_files][.dev_full]") {
  const char* const override_path = std::getenv("TRACKCOVER_DEV_FULL");
  const fs::path dev_full = override_path && *override_path ? override_path : "/dev/full";
  std::error_code missing;
  if (!fs::exists(dev_full, missing)) {
    WARN("skipped: " << dev_full.string() << " is missing");  // first, so never wrapped
    return;
  }
  // The temporary name is path + ".tmp.<pid>"; pointing it at /dev/full makes every write
  // fail with ENOSPC, as a full disk does, without touching any real file system.
  const fs::path dir = FreshDir("full_disk");
  const fs::path file = dir / "summary.json";
  fs::create_symlink(dev_full, dir / ("summary.json.tmp." + std::to_string(::getpid())));
  const std::string message =
      OutputErrorOf([&] { trackcover::sim::WriteFileAtomically(file, std::string(1 << 16, 'x')); });
  CHECK(message.find(file.string()) != std::string::npos);
  CHECK(message.find("No space left on device") != std::string::npos);
  CHECK(fs::is_empty(dir));  // neither the file nor the temporary
  fs::remove_all(dir);
}

TEST_CASE("output files: an unwritable place names the file and writes nothing", "[output_files]") {
  const fs::path dir = FreshDir("missing");
  const std::string message = OutputErrorOf(
      [&] { trackcover::sim::WriteFileAtomically(dir / "no" / "such" / "x.csv", "a\n"); });
  CHECK(message.find("x.csv") != std::string::npos);
  CHECK(message.find("No such file or directory") != std::string::npos);
  trackcover::sim::WriteFileAtomically(dir / "x.csv", "a\n");
  CHECK(fs::file_size(dir / "x.csv") == 2);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

// Any bytes give valid JSON (docs/hardening.md, "Output safety"): well-formed UTF-8 is copied,
// each maximal ill-formed subsequence becomes one U+FFFD (as Python's errors="replace"), and
// control characters are escaped. cli.output_json checks every JSON file with Python's parser.
TEST_CASE("output files: JsonQuote gives valid JSON for any bytes", "[output_files]") {
  using trackcover::sim::JsonQuote;
  const std::string fffd = "\xEF\xBF\xBD";
  CHECK(JsonQuote("paper_fig5") == "\"paper_fig5\"");
  CHECK(JsonQuote("q\"b\\ \n\t\x01\x1f") == "\"q\\\"b\\\\ \\n\\t\\u0001\\u001f\"");
  CHECK(JsonQuote("\xc3\xa9t\xc3\xa9 \xe2\x88\x91 \xf0\x9f\x99\x82") ==
        "\"\xc3\xa9t\xc3\xa9 \xe2\x88\x91 \xf0\x9f\x99\x82\"");  // valid UTF-8 as it is
  CHECK(JsonQuote("a\xff"
                  "b") == "\"a" + fffd + "b\"");                         // never a lead byte
  CHECK(JsonQuote("\xc0\xaf") == "\"" + fffd + fffd + "\"");             // overlong '/'
  CHECK(JsonQuote("\xed\xa0\x80") == "\"" + fffd + fffd + fffd + "\"");  // a surrogate
  CHECK(JsonQuote("\xe2\x82") == "\"" + fffd + "\"");                    // cut short at the end
  CHECK(JsonQuote("\xe2\x82x") == "\"" + fffd + "x\"");                  // cut short before ASCII
  CHECK(JsonQuote("\xf4\x90\x80\x80") == "\"" + fffd + fffd + fffd + fffd + "\"");  // > U+10FFFF
  CHECK(JsonQuote(std::string("a\0b", 3)) == "\"a\\u0000b\"");
}
