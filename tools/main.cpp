// trackcover: closed-loop simulator for mobile sensor networks tracking a maneuvering target.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <variant>

#include "cli_common.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "trackcover/render/video_encoder.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/temporaries.hpp"

namespace {

int RunMain(int argc, char** argv) {
  try {
    const trackcover::tools::ParsedCommandLine parsed =
        trackcover::tools::ParseCommandLine(argc, argv);
    if (!parsed.command) {  // --help, --version or a usage error
      std::fputs(parsed.out.c_str(), stdout);
      std::fputs(parsed.err.c_str(), stderr);
      return parsed.exit_code;
    }
    std::visit([](const auto& options) { trackcover::tools::RunCommand(options); },
               *parsed.command);
  } catch (const trackcover::sim::Interrupted& e) {  // every temporary is gone by now
    trackcover::sim::EndByInterrupt(e.signal);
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
  } catch (...) {  // e.g. a library's own exception type: still a message, never a terminate
    std::fprintf(stderr, "internal error: an exception that is not a std::exception\n");
    return 1;
  }
  return 0;
}

// Whatever a command printed must have reached standard output: a failed write (a full disk,
// /dev/full) is exit 1 with the reason, never a silent exit 0.
int FinishStandardOutput(int code) {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && std::ferror(stdout) == 0) return code;
  std::fprintf(stderr, "error: cannot write to standard output: %s\n",
               error != 0 ? std::strerror(error) : "a write failed");
  return code != 0 ? code : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT/SIGTERM while a temporary exists wait for it to be removed (sim/temporaries.hpp).
  trackcover::sim::InstallInterruptHandlers();
  return FinishStandardOutput(RunMain(argc, argv));
}
