// Temporaries and the folders a run makes (sim/temporaries.hpp, sim/output_folders.hpp;
// docs/hardening.md, "Output safety"): a dead process's are removed, a live one's only with
// force; a folder made for a run that fails is removed again; SIGINT waits for the last
// temporary and then ends the process by the same signal. The CLI side: cli.output_interrupts.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/temporaries.hpp"

namespace {

namespace fs = std::filesystem;
namespace sim = trackcover::sim;

fs::path FreshTemporariesDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("trackcover_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void TouchFile(const fs::path& file) {
  std::ofstream(file) << "x";
}

// A pid no process has: a reaped child's.
pid_t ReapedPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

}  // namespace

TEST_CASE("temporaries: a gone process's are removed, a live one's only with force",
          "[temporaries]") {
  const fs::path dir = FreshTemporariesDir("temporaries");
  const std::string dead = std::to_string(ReapedPid());
  const std::string live = std::to_string(::getppid());  // alive while this test runs
  const std::string own = std::to_string(::getpid());
  for (const std::string& name : std::vector<std::string>{
           "a.csv.tmp." + dead, "b.csv.tmp." + live, "c.csv.tmp." + own, "notes.txt", "d.tmp.x"}) {
    TouchFile(dir / name);
  }
  fs::create_directory(dir / (".frames.partial-" + dead));
  TouchFile(dir / (".frames.partial-" + dead) / "frame_000001.png");
  TouchFile(dir / (".v.mp4.partial-" + live));

  CHECK(sim::IsStaleTemporaryName("a.csv.tmp." + dead));
  CHECK_FALSE(sim::IsStaleTemporaryName("b.csv.tmp." + live));
  CHECK_FALSE(sim::IsStaleTemporaryName("c.csv.tmp." + own));
  CHECK_FALSE(sim::IsStaleTemporaryName("notes.txt"));
  CHECK_FALSE(sim::IsStaleTemporaryName(".tmp." + dead));
  CHECK_FALSE(sim::IsStaleTemporaryName("a.tmp.0" + dead));

  sim::RemoveStaleTemporaries(dir, false);
  sim::RemoveStaleStaging(dir / "frames", false);
  sim::RemoveStaleStaging(dir / "v.mp4", false);
  CHECK_FALSE(fs::exists(dir / ("a.csv.tmp." + dead)));
  CHECK_FALSE(fs::exists(dir / (".frames.partial-" + dead)));
  CHECK(fs::exists(dir / ("b.csv.tmp." + live)));
  CHECK(fs::exists(dir / (".v.mp4.partial-" + live)));
  sim::RemoveStaleTemporaries(dir, true);
  sim::RemoveStaleStaging(dir / "v.mp4", true);
  CHECK_FALSE(fs::exists(dir / ("b.csv.tmp." + live)));
  CHECK_FALSE(fs::exists(dir / (".v.mp4.partial-" + live)));
  // Never this process's own, nor anything not named like a temporary.
  CHECK(fs::exists(dir / ("c.csv.tmp." + own)));
  CHECK(fs::exists(dir / "notes.txt"));
  CHECK(fs::exists(dir / "d.tmp.x"));
  fs::remove_all(dir);
}

TEST_CASE("output folders: a folder made for a run that does not finish is removed",
          "[temporaries]") {
  const fs::path dir = FreshTemporariesDir("made_folders");
  {  // not kept: the outputs it wrote, then each folder it made
    sim::MadeFolders made = sim::PrepareOutputDirectory(dir / "a" / "b", false, "--out", {"x.csv"});
    sim::WriteFileAtomically(dir / "a" / "b" / "x.csv", "1\n");
  }
  CHECK_FALSE(fs::exists(dir / "a"));
  {  // kept: all stays
    sim::MadeFolders made = sim::PrepareOutputDirectory(dir / "k", false, "--out", {"x.csv"});
    sim::WriteFileAtomically(dir / "k" / "x.csv", "1\n");
    made.Keep();
  }
  CHECK(fs::exists(dir / "k" / "x.csv"));
  {  // a folder that existed is never removed, nor are its files
    sim::MadeFolders made = sim::PrepareOutputDirectory(dir / "k", true, "--out", {"x.csv"});
  }
  CHECK(fs::exists(dir / "k" / "x.csv"));
  {  // a file it does not know keeps the folder
    sim::MadeFolders made = sim::PrepareOutputDirectory(dir / "o", false, "--out", {"x.csv"});
    TouchFile(dir / "o" / "other.txt");
  }
  CHECK(fs::exists(dir / "o" / "other.txt"));
  // A folder holding only a gone process's temporary counts as empty, and loses it.
  fs::create_directory(dir / "t");
  const fs::path stale = dir / "t" / ("x.csv.tmp." + std::to_string(ReapedPid()));
  TouchFile(stale);
  CHECK_NOTHROW(sim::CheckOutputDirectory(dir / "t", false, "--out"));
  sim::PrepareOutputDirectory(dir / "t", false).Keep();
  CHECK_FALSE(fs::exists(stale));
  fs::remove_all(dir);
}

// In a child process, so the signal handlers and the signal stay there.
TEST_CASE("temporaries: SIGINT waits for the last temporary, then ends the process by SIGINT",
          "[temporaries]") {
  const fs::path dir = FreshTemporariesDir("interrupt");
  const fs::path temp = dir / "partial";
  const pid_t child = ::fork();
  if (child == 0) {
    sim::InstallInterruptHandlers();
    {
      const sim::TemporaryScope scope;
      TouchFile(temp);
      ::kill(::getpid(), SIGINT);  // handled: the scope holds the temporary
      try {
        sim::CheckInterrupted();
        ::_exit(3);  // no Interrupted
      } catch (const sim::Interrupted& e) {
        if (e.signal != SIGINT) ::_exit(4);
      }
      fs::remove(temp);
    }  // the last scope ends: the process ends by SIGINT here
    ::_exit(5);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK((WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status) + 1000) == SIGINT);
  CHECK_FALSE(fs::exists(temp));
  // With no temporary alive, SIGINT ends the process at once.
  const pid_t quick = ::fork();
  if (quick == 0) {
    sim::InstallInterruptHandlers();
    ::kill(::getpid(), SIGINT);
    ::_exit(6);
  }
  REQUIRE(::waitpid(quick, &status, 0) == quick);
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGINT));
  fs::remove_all(dir);
}
