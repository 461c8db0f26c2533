#pragma once
// A directory of many files (the PNG frames) that appears under its name only when complete:
// files go into a hidden sibling `.NAME.partial-PID` (sim::StagingPathFor), which Publish moves
// into place; without Publish (an error, a full disk, SIGINT) the sibling is removed, and so
// are the parent folders it had to make, so no partial set is ever left under the real name.
#include <filesystem>
#include <string>

#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/temporaries.hpp"

namespace trackcover::tools {

class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where to write the files now.
  const std::filesystem::path& path() const { return staging_; }
  // Renames the staging directory to the target; if the target exists (--force), first removes
  // its files named like `prefix`* (a previous run's frames), then moves each new file in.
  // Other files in the target are left alone.
  void Publish(const std::string& prefix);

 private:
  sim::TemporaryScope scope_;  // destroyed last: a SIGINT waits until the staging is gone
  sim::MadeFolders parents_;   // the target's parent folders, if this made them
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool published_ = false;
};

}  // namespace trackcover::tools
