#pragma once
// The output-folder policy of every command and library that writes a folder of results
// (docs/hardening.md): a folder that holds files (another run's?) is refused unless `force`;
// --force replaces the files the writer makes and leaves any other file alone.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "trackcover/sim/temporaries.hpp"

namespace trackcover::sim {

// Bad input that is not a scenario file: a command-line option, an output folder that cannot
// be used, a tool that is missing. The CLI reports it as "error: ..." with exit 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folders a run made for its outputs (MakeFolders, PrepareOutputDirectory). Unless Keep()
// is called once the record is complete, the destructor removes from the innermost folder the
// files named in `outputs` and this process's temporaries, then each folder made, innermost
// first, if it is empty: a run that fails or is interrupted before its record is complete (a
// full disk, SIGINT) leaves no folder it made. A SIGINT waits for that (TemporaryScope).
class [[nodiscard]] MadeFolders {
 public:
  MadeFolders() = default;
  MadeFolders(MadeFolders&& other) noexcept;
  MadeFolders& operator=(MadeFolders&& other) noexcept;
  MadeFolders(const MadeFolders&) = delete;
  MadeFolders& operator=(const MadeFolders&) = delete;
  ~MadeFolders();
  void Keep();

 private:
  friend MadeFolders MakeFolders(const std::filesystem::path& dir,
                                 std::vector<std::string> outputs);
  void Undo();
  std::optional<TemporaryScope> scope_;      // held while made_ is not empty
  std::vector<std::filesystem::path> made_;  // outermost first; the last is the output folder
  std::vector<std::string> outputs_;
};

// create_directories(dir), remembering which folders it made; OutputError if one cannot be made.
MadeFolders MakeFolders(const std::filesystem::path& dir, std::vector<std::string> outputs = {});

// The most a writer adds to a name for its temporary: ".NAME.partial-PID" (the MP4, the PNG
// frames' folder) and "NAME.tmp.PID" (WriteFileAtomically), with a pid of up to 7 digits.
inline constexpr std::size_t kTemporaryNameBytes = 24;

// Checked before any work; leaves nothing behind. `option` names the flag in messages
// ("--out"). The folder must be one that can really be made: every name to make within the
// file system's NAME_MAX, the whole path (with `files` in it) within PATH_MAX, and the nearest
// existing ancestor a writable directory that takes a new directory (a probe entry is made and
// removed at once: /proc, say, refuses even root). `files` are what the command writes, by path
// relative to `dir` ("summary.json", "plots/fig8.csv"): where one exists as a directory, or
// its folder as a file, the folder is refused too. A folder holding only temporaries of
// processes that are gone (FILE.tmp.PID of a killed run) counts as empty.
void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option,
                          const std::vector<std::string>& files = {});
// Checks as above, creates the folder with its parents (MakeFolders, with the names of the
// files the run writes there) and removes the temporaries of processes that are gone (all of
// them with `force`); called only once there is a complete record to write, so a refused run
// leaves nothing behind, and one that fails leaves nothing once the guard is dropped unkept.
MadeFolders PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                                   const std::string& option = "--out",
                                   std::vector<std::string> outputs = {});

// Fails with InputError unless `path`'s folder exists, is writable and takes a new file, and
// `path` with its temporary's name fits NAME_MAX and PATH_MAX (a file to write).
void CheckWritableParent(const std::filesystem::path& path, const std::string& option);
// Fails with InputError unless `dir` could be made with its parents (a folder to make), as
// CheckOutputDirectory checks a folder that does not exist yet, with room for the temporary
// name of a folder staged beside it (StagedDirectory).
void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option);

}  // namespace trackcover::sim
