#pragma once
// The steps of RunMonteCarlo (run.hpp) that have a concern of their own: the up-front size
// check, and rank 0's output folder with its journal.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/run.hpp"

namespace trackcover::eval {

std::vector<std::string> SplitCommas(const std::string& text);

inline constexpr const char* kJournalFile = "journal.tcmj";

// An exclusive flock(2) on the output folder itself (not on the journal, which --force
// replaces; not on a lock file, which would be one more file in the folder), held by rank 0 for
// the whole run and released by the kernel however the process ends.
class FolderLock {
 public:
  // Throws sim::InputError naming the folder when another process holds it. Where the file
  // system has no flock, the run goes on unlocked.
  explicit FolderLock(const std::filesystem::path& dir);
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock& operator=(FolderLock&&) = delete;
  ~FolderLock();

 private:
  int fd_ = -1;
};

// Rank 0's folder: the journal open for appending, and which conditions are left to do.
struct RootSetup {
  std::optional<FolderLock> lock;  // first: held until the journal is closed
  std::optional<JournalWriter> journal;
  std::vector<int> todo;
  std::size_t already = 0;  // conditions a resumed journal already holds
};

// A new run replaces a previous run's files (with --force); --resume continues a journal
// written by the same run and drops a torn tail. Refusals throw sim::InputError.
RootSetup PrepareRunFolder(const MonteCarloRequest& request, const JournalHeader& header);

// Every file the run writes besides the journal, in DIR and DIR/plots.
void RemoveLeftovers(const std::filesystem::path& dir);

}  // namespace trackcover::eval
