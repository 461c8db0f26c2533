#include "trackcover/sim/temporaries.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace trackcover::sim {
namespace {

namespace fs = std::filesystem;

// The signal that arrived (0: none) and the temporaries alive. Lock-free atomics, so the
// handler may touch them; sequentially consistent, so a handler that finds no temporary and
// ends the process races with no scope that is just being taken: the scope takes its count
// first and checks for a signal second (CheckInterrupted), the handler sets the signal first
// and reads the count second, so at least one of them sees the other.
std::atomic<int> g_signal{0};
std::atomic<int> g_live{0};
static_assert(std::atomic<int>::is_always_lock_free);

// Async-signal-safe: sigaction, raise and _exit only.
[[noreturn]] void EndNow(int signal) {
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal, &action, nullptr);
  // Not blocked: the handler runs with SA_NODEFER, and nothing else blocks it.
  ::raise(signal);
  ::_exit(128 + signal);
}

extern "C" void OnInterrupt(int signal) {
  const int saved_errno = errno;
  int none = 0;
  // A second signal, or none of our temporaries to remove: end now, as the default would.
  if (!g_signal.compare_exchange_strong(none, signal) || g_live.load() == 0) EndNow(signal);
  errno = saved_errno;
}

// The PID of FILE.tmp.PID or .NAME.partial-PID, if `digits` is one.
std::optional<pid_t> ParsePid(std::string_view digits) {
  if (digits.empty() || digits.size() > 10 || digits.front() == '0') return std::nullopt;
  long long pid = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  if (pid <= 0 || pid > 0x7fffffffLL) return std::nullopt;
  return static_cast<pid_t>(pid);
}

bool ProcessGone(pid_t pid) {
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

// Whether a temporary of process `pid` is removed: never this process's own (it overwrites or
// removes those itself), otherwise when the process is gone or with `force`.
bool Removable(pid_t pid, bool force) {
  return pid != ::getpid() && (force || ProcessGone(pid));
}

// The PID of a temporary named `name` (FILE.tmp.PID, FILE not empty).
std::optional<pid_t> TemporaryPid(std::string_view name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string_view::npos || at == 0) return std::nullopt;
  return ParsePid(name.substr(at + 5));
}

}  // namespace

void InstallInterruptHandlers() {
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (::sigaction(signal, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = OnInterrupt;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a system call the signal interrupts carries on (the checkpoints decide);
    // SA_NODEFER: a second signal reaches the handler at once, which then ends the process.
    action.sa_flags = SA_RESTART | SA_NODEFER;
    ::sigaction(signal, &action, nullptr);
  }
}

void CheckInterrupted() {
  if (const int signal = g_signal.load(); signal != 0) throw Interrupted{signal};
}

void EndByInterrupt(int signal) {
  EndNow(signal);
}

TemporaryScope::TemporaryScope() {
  g_live.fetch_add(1);
}

TemporaryScope::~TemporaryScope() {
  if (!active_) return;
  // The last temporary is gone: a signal that waited for it ends the process now.
  if (g_live.fetch_sub(1) == 1) {
    if (const int signal = g_signal.load(); signal != 0) EndNow(signal);
  }
}

fs::path TemporaryFileFor(const fs::path& file) {
  fs::path temp = file;
  temp += ".tmp." + std::to_string(::getpid());
  return temp;
}

fs::path StagingPathFor(const fs::path& target) {
  const fs::path absolute = fs::absolute(target);
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string temporaries.
  std::string name = ".";
  name.append(absolute.filename().string()).append(".partial-").append(std::to_string(::getpid()));
  return absolute.parent_path() / name;
}

bool IsStaleTemporaryName(const std::string& name) {
  const std::optional<pid_t> pid = TemporaryPid(name);
  return pid && Removable(*pid, false);
}

void RemoveStaleTemporaries(const fs::path& dir, bool force) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::optional<pid_t> pid = TemporaryPid(name);
    if (!pid || !Removable(*pid, force)) continue;
    const fs::file_status status = it->symlink_status(ec);
    if (ec) break;
    std::error_code ignored;
    if (fs::is_regular_file(status) || fs::is_symlink(status)) fs::remove(it->path(), ignored);
  }
}

void RemoveStaleStaging(const fs::path& target, bool force) {
  const fs::path absolute = fs::absolute(target);
  std::string prefix = ".";  // appended piecewise, as in StagingPathFor
  prefix.append(absolute.filename().string()).append(".partial-");
  std::error_code ec;
  for (fs::directory_iterator it(absolute.parent_path(), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::optional<pid_t> pid = ParsePid(std::string_view(name).substr(prefix.size()));
    if (!pid || !Removable(*pid, force)) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

}  // namespace trackcover::sim
