#pragma once
// The temporaries every writer makes, and what removes them (docs/hardening.md, "Output
// safety"). There are two kinds, both named by the process that made them:
//   FILE.tmp.PID         beside FILE (WriteFileAtomically; PNGs, tables, JSON, scripts)
//   .NAME.partial-PID    beside NAME (an MP4 being encoded, a frames folder being staged)
// A killed process (SIGKILL, a crash) leaves them; the next run into the same place removes
// those whose process is gone, and every one with --force. SIGINT and SIGTERM wait, while a
// temporary exists, for the next checkpoint: Interrupted unwinds the stack, each destructor
// removes its temporary, and the process ends by the same signal (exit status 130 / 143).
// With no temporary alive the signal ends the process at once, as it always did.
#include <filesystem>
#include <string>

namespace trackcover::sim {

// Thrown by CheckInterrupted after SIGINT or SIGTERM. Deliberately not a std::exception, so
// no `catch (const std::exception&)` on the way swallows it; main() ends the process with
// EndByInterrupt.
struct Interrupted {
  int signal;
};

// Installs the SIGINT and SIGTERM handlers; a signal ignored at startup (nohup, a background
// job of a non-interactive shell) stays ignored. Called once, by main().
void InstallInterruptHandlers();

// Throws Interrupted if SIGINT or SIGTERM has arrived. Called between steps of work that holds
// a temporary (each frame, each file).
void CheckInterrupted();

// Ends the process by `signal` with its default action (so a calling shell sees 128 + signal
// and stops too); _exit(128 + signal) if that returns.
[[noreturn]] void EndByInterrupt(int signal);

// Held while a temporary exists: a SIGINT or SIGTERM then waits for CheckInterrupted (or for
// the last scope to end) instead of ending the process with the temporary still there. Take it
// before making the temporary and end it after removing or renaming it.
class TemporaryScope {
 public:
  TemporaryScope();
  ~TemporaryScope();
  TemporaryScope(TemporaryScope&& other) noexcept : active_(other.active_) {
    other.active_ = false;
  }
  TemporaryScope(const TemporaryScope&) = delete;
  TemporaryScope& operator=(const TemporaryScope&) = delete;
  TemporaryScope& operator=(TemporaryScope&&) = delete;

 private:
  bool active_ = true;
};

// FILE.tmp.PID, this process's temporary name for `file`.
std::filesystem::path TemporaryFileFor(const std::filesystem::path& file);
// .NAME.partial-PID beside `target` (made absolute), this process's staging name for it.
std::filesystem::path StagingPathFor(const std::filesystem::path& target);

// Whether `name` is a file name of a temporary (FILE.tmp.PID) whose process is gone.
bool IsStaleTemporaryName(const std::string& name);
// Removes the FILE.tmp.PID files in `dir` whose process is gone, or every other process's with
// `force`. This process's own are never touched: it overwrites or removes them itself.
void RemoveStaleTemporaries(const std::filesystem::path& dir, bool force);
// The same for .NAME.partial-PID (a file or a folder) beside `target`.
void RemoveStaleStaging(const std::filesystem::path& target, bool force);

}  // namespace trackcover::sim
