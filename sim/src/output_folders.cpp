#include "trackcover/sim/output_folders.hpp"

#include <unistd.h>

#include "trackcover/sim/output_files.hpp"

namespace trackcover::sim {
namespace {

// Whether `dir` holds anything but temporaries of processes that are gone.
bool HoldsFiles(const std::filesystem::path& dir) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; it != end; it.increment(ec)) {
    if (ec) return true;
    if (!IsStaleTemporaryName(it->path().filename().string())) return true;
  }
  return static_cast<bool>(ec);
}

}  // namespace

MadeFolders::MadeFolders(MadeFolders&& other) noexcept
    : scope_(std::move(other.scope_)),
      made_(std::move(other.made_)),
      outputs_(std::move(other.outputs_)) {
  other.scope_.reset();
  other.made_.clear();
}

MadeFolders& MadeFolders::operator=(MadeFolders&& other) noexcept {
  if (this != &other) {
    Undo();
    if (other.scope_) scope_.emplace(std::move(*other.scope_));
    made_ = std::move(other.made_);
    outputs_ = std::move(other.outputs_);
    other.scope_.reset();
    other.made_.clear();
  }
  return *this;
}

MadeFolders::~MadeFolders() {
  Undo();
}

void MadeFolders::Keep() {
  made_.clear();
  scope_.reset();
}

void MadeFolders::Undo() {
  if (!made_.empty()) {
    namespace fs = std::filesystem;
    std::error_code ignored;
    for (const std::string& name : outputs_) {  // set only if the output folder is one made here
      fs::remove(made_.back() / name, ignored);
      fs::remove(TemporaryFileFor(made_.back() / name), ignored);
    }
    if (!outputs_.empty()) RemoveStaleTemporaries(made_.back(), false);
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ignored);
    made_.clear();
  }
  scope_.reset();  // last: a signal that waited for the removal may end the process here
}

MadeFolders MakeFolders(const std::filesystem::path& dir, std::vector<std::string> outputs) {
  namespace fs = std::filesystem;
  MadeFolders made;
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    if (p.has_filename()) missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  if (missing.empty()) return made;
  made.scope_.emplace();
  // One at a time, keeping only those this call made (not one another process made meanwhile);
  // on failure, `made` removes them.
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code error;
    if (fs::create_directory(*it, error)) made.made_.push_back(*it);
    if (error) {  // a full disk, say: an output failure (exit 1), not an internal error
      throw OutputError("cannot create the folder " + it->string() + ": " + error.message());
    }
  }
  if (!made.made_.empty() && made.made_.back() == missing.front()) {
    made.outputs_ = std::move(outputs);
  }
  if (made.made_.empty()) made.scope_.reset();
  return made;
}

void CheckWritableParent(const std::filesystem::path& path, const std::string& option) {
  namespace fs = std::filesystem;
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw InputError(option + " " + path.string() + ": directory " + parent.string() +
                     " does not exist");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " " + path.string() + ": directory " + parent.string() +
                     " is not writable");
  }
}

void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option) {
  namespace fs = std::filesystem;
  // Directories are made with their parents: the nearest existing ancestor must be a writable
  // directory.
  fs::path existing = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw InputError(option + " " + dir.string() + ": " + existing.string() +
                     " is not a directory");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " " + dir.string() + ": " + existing.string() + " is not writable");
  }
}

void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    CheckCreatableDirectory(dir, option);
    return;
  }
  if (!fs::is_directory(dir, ec))
    throw InputError(option + " " + dir.string() + " is not a directory");
  if (!force && HoldsFiles(dir)) {
    throw InputError(option + " directory " + dir.string() +
                     " already holds files (another run's?); choose a new one or pass --force");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " directory " + dir.string() + " is not writable");
  }
}

MadeFolders PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                                   const std::string& option, std::vector<std::string> outputs) {
  CheckOutputDirectory(dir, force, option);
  MadeFolders made = MakeFolders(dir, std::move(outputs));
  RemoveStaleTemporaries(dir, force);
  return made;
}

}  // namespace trackcover::sim
