#include "trackcover/sim/output_folders.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <iterator>

#include "trackcover/sim/output_files.hpp"

namespace trackcover::sim {
namespace {

namespace fs = std::filesystem;

// Paths in messages: a path of thousands of characters is shown by its two ends.
std::string Shown(const fs::path& path) {
  const std::string text = path.string();
  constexpr std::size_t kMax = 120;
  if (text.size() <= kMax) return text;
  return text.substr(0, 60) + "..." + text.substr(text.size() - 40) + " (" +
         std::to_string(text.size()) + " characters)";
}

std::string Name(const std::string& name) {
  constexpr std::size_t kMax = 40;
  return "'" + (name.size() > kMax ? name.substr(0, kMax) + "..." : name) + "'";
}

// The longest name `dir`'s file system allows.
std::size_t NameMax(const fs::path& dir) {
  const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? static_cast<std::size_t>(n) : static_cast<std::size_t>(NAME_MAX);
}

// Whether `dir` takes a new directory (or file): permissions, read-only mounts and pseudo file
// systems such as /proc answer only when asked, so a probe entry is made and removed at once.
// Returns 0 or the errno of the refusal.
int ProbeNewEntry(const fs::path& dir, bool directory) {
  static std::atomic<unsigned> counter{0};
  const fs::path probe = dir / (".trackcover-probe-" + std::to_string(::getpid()) + "-" +
                                std::to_string(counter.fetch_add(1)));
  if (directory) {
    if (::mkdir(probe.c_str(), 0700) != 0) return errno == EEXIST ? 0 : errno;
    ::rmdir(probe.c_str());
    return 0;
  }
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return errno == EEXIST ? 0 : errno;
  ::close(fd);
  ::unlink(probe.c_str());
  return 0;
}

fs::path Absolute(const fs::path& path, const std::string& option) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) throw InputError(option + " " + Shown(path) + ": " + ec.message());
  return absolute;
}

// The whole path, and `inner_bytes` more for what is written inside it, within PATH_MAX.
void CheckPathLength(const fs::path& absolute, std::size_t inner_bytes, const fs::path& shown,
                     const std::string& option) {
  const std::size_t length = absolute.native().size() + inner_bytes;
  if (length + 1 > static_cast<std::size_t>(PATH_MAX)) {
    throw InputError(option + " " + Shown(shown) + ": the path is " +
                     std::to_string(absolute.native().size()) + " bytes long" +
                     (inner_bytes > 0 ? " (" + std::to_string(length) + " with the files in it)"
                                      : std::string()) +
                     ", more than the system's limit of " + std::to_string(PATH_MAX - 1) +
                     ": choose a shorter one");
  }
}

// Each component of `absolute` below `existing` (those still to be made) within the file
// system's NAME_MAX; the last also with `last_extra` bytes more (its writer's temporary name).
void CheckNewNames(const fs::path& absolute, const fs::path& existing, std::size_t last_extra,
                   const fs::path& shown, const std::string& option) {
  const std::size_t name_max = NameMax(existing);
  const fs::path rest = absolute.lexically_relative(existing);
  std::vector<std::string> names;
  for (const fs::path& part : rest) names.push_back(part.string());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const bool last = i + 1 == names.size();
    const std::size_t need = names[i].size() + (last ? last_extra : 0);
    if (need > name_max) {
      throw InputError(option + " " + Shown(shown) + ": the name " + Name(names[i]) + " is " +
                       std::to_string(names[i].size()) + " bytes" +
                       (last && last_extra > 0
                            ? " (" + std::to_string(need) + " with its temporary name's additions)"
                            : std::string()) +
                       ", more than the " + std::to_string(name_max) + " the file system at " +
                       Shown(existing) + " allows: choose a shorter one");
    }
  }
}

// The nearest ancestor of `absolute` that exists (`absolute` itself when it does).
fs::path NearestExisting(const fs::path& absolute) {
  fs::path existing = absolute;
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  return existing;
}

void CheckCreatable(const fs::path& dir, const std::string& option, std::size_t inner_bytes,
                    std::size_t last_extra) {
  const fs::path absolute = Absolute(dir, option);
  // Directories are made with their parents: the nearest existing ancestor must be a writable
  // directory that takes a new one.
  const fs::path existing = NearestExisting(absolute);
  std::error_code ec;
  if (!fs::is_directory(existing, ec)) {
    throw InputError(option + " " + Shown(dir) + ": " + Shown(existing) + " is not a directory");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " " + Shown(dir) + ": " + Shown(existing) + " is not writable");
  }
  CheckNewNames(absolute, existing, last_extra, dir, option);
  CheckPathLength(absolute, inner_bytes, dir, option);
  if (const int error = ProbeNewEntry(existing, true); error != 0) {
    throw InputError(option + " " + Shown(dir) + ": " + Shown(existing) +
                     " does not take a new directory (" + std::strerror(error) + ")");
  }
}

std::size_t InnerBytes(const std::vector<std::string>& files) {
  std::size_t longest = 0;
  for (const std::string& f : files) longest = std::max(longest, f.size());
  return files.empty() ? 0 : 1 + longest + kTemporaryNameBytes;
}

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
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw InputError(option + " " + Shown(path) + ": directory " + Shown(parent) +
                     " does not exist");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " " + Shown(path) + ": directory " + Shown(parent) +
                     " is not writable");
  }
  const fs::path absolute = Absolute(path, option);
  CheckNewNames(absolute, absolute.parent_path(), kTemporaryNameBytes, path, option);
  CheckPathLength(absolute, kTemporaryNameBytes, path, option);
  if (const int error = ProbeNewEntry(parent, false); error != 0) {
    throw InputError(option + " " + Shown(path) + ": directory " + Shown(parent) +
                     " does not take a new file (" + std::strerror(error) + ")");
  }
}

void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option) {
  const fs::path absolute = Absolute(dir, option);
  std::error_code ec;
  if (!fs::exists(absolute, ec)) {
    CheckCreatable(dir, option, 0, kTemporaryNameBytes);
    return;
  }
  // It exists: what is still made is the staged folder beside it.
  const fs::path parent = absolute.parent_path();
  CheckNewNames(absolute, parent, kTemporaryNameBytes, dir, option);
  CheckPathLength(absolute, kTemporaryNameBytes, dir, option);
  if (const int error = ProbeNewEntry(parent, true); error != 0) {
    throw InputError(option + " " + Shown(dir) + ": " + Shown(parent) +
                     " does not take a new directory (" + std::strerror(error) + ")");
  }
}

void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option,
                          const std::vector<std::string>& files) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    CheckCreatable(dir, option, InnerBytes(files), 0);
    return;
  }
  if (!fs::is_directory(dir, ec)) {
    throw InputError(option + " " + Shown(dir) + " is not a directory");
  }
  if (!force && HoldsFiles(dir)) {
    throw InputError(option + " directory " + Shown(dir) +
                     " already holds files (another run's?); choose a new one or pass --force");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option + " directory " + Shown(dir) + " is not writable");
  }
  CheckPathLength(Absolute(dir, option), InnerBytes(files), dir, option);
  if (const int error = ProbeNewEntry(dir, false); error != 0) {
    throw InputError(option + " directory " + Shown(dir) + " does not take a new file (" +
                     std::strerror(error) + ")");
  }
  // Each file goes where a file can go: a directory (or a file where a folder goes) in its
  // place would fail the rename after all the work.
  for (const std::string& name : files) {
    fs::path place = dir;
    const fs::path relative(name);
    for (auto part = relative.begin(); part != relative.end(); ++part) {
      place /= *part;
      const bool last = std::next(part) == relative.end();
      const fs::file_status status = fs::symlink_status(place, ec);
      if (!fs::exists(status)) break;
      if (last && fs::is_directory(status)) {
        throw InputError(option + " " + Shown(dir) + ": " + Shown(place) +
                         " is a directory where the command writes a file: remove it or "
                         "choose another " +
                         option);
      }
      if (!last && !fs::is_directory(place, ec)) {
        throw InputError(option + " " + Shown(dir) + ": " + Shown(place) +
                         " is not a directory, and the command writes into it: remove it or "
                         "choose another " +
                         option);
      }
    }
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
