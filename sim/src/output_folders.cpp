#include "trackcover/sim/output_folders.hpp"

#include <unistd.h>

namespace trackcover::sim {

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
  if (!fs::is_empty(dir, ec) && !force) {
    throw InputError(option + " directory " + dir.string() +
                     " already holds files (another run's?); choose a new one or pass --force");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " directory " + dir.string() + " is not writable");
  }
}

void PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                            const std::string& option) {
  CheckOutputDirectory(dir, force, option);
  std::filesystem::create_directories(dir);
}

}  // namespace trackcover::sim
