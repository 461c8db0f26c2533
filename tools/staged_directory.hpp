#pragma once
// A directory of many files (the PNG frames) that appears under its name only when complete:
// files go into a hidden sibling `.NAME.partial-PID`, which Publish moves into place; without
// Publish (an error, a full disk) the sibling is removed, so no partial set is ever left under
// the real name.
#include <filesystem>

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
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool published_ = false;
};

}  // namespace trackcover::tools
