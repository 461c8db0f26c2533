#include "staged_directory.hpp"

#include <string>

#include "trackcover/sim/output_files.hpp"

namespace trackcover::tools {

namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(fs::path target)
    : target_(std::move(target)), staging_(sim::StagingPathFor(target_)) {
  parents_ = sim::MakeFolders(staging_.parent_path());
  std::error_code ec;
  fs::remove_all(staging_, ec);  // a leftover of a killed run with the same pid
  fs::create_directory(staging_, ec);
  if (ec) {
    throw sim::OutputError("cannot create " + staging_.string() + ": " + ec.message());
  }
}

StagedDirectory::~StagedDirectory() {
  if (published_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  // Then parents_ removes the folders made for it, and scope_ lets a waiting signal through.
}

void StagedDirectory::Publish(const std::string& prefix) {
  std::error_code ec;
  if (!fs::exists(target_, ec)) {
    fs::rename(staging_, target_, ec);
    if (ec) {
      throw sim::OutputError("cannot rename " + staging_.string() + " to " + target_.string() +
                             ": " + ec.message());
    }
    published_ = true;
    parents_.Keep();
    return;
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(target_)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry.path());
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(staging_)) {
    fs::rename(entry.path(), target_ / entry.path().filename(), ec);
    if (ec) {
      throw sim::OutputError("cannot move " + entry.path().string() + " into " + target_.string() +
                             ": " + ec.message());
    }
  }
  fs::remove(staging_, ec);
  published_ = true;
  parents_.Keep();
}

}  // namespace trackcover::tools
