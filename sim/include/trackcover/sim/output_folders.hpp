#pragma once
// The output-folder policy of every command and library that writes a folder of results
// (docs/hardening.md): a folder that holds files (another run's?) is refused unless `force`;
// --force replaces the files the writer makes and leaves any other file alone.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace trackcover::sim {

// Bad input that is not a scenario file: a command-line option, an output folder that cannot
// be used, a tool that is missing. The CLI reports it as "error: ..." with exit 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The most a writer adds to a name for its temporary: ".NAME.partial-PID" (the MP4, the PNG
// frames' folder) and "NAME.tmp.PID" (WriteFileAtomically), with a pid of up to 7 digits.
inline constexpr std::size_t kTemporaryNameBytes = 24;

// Checked before any work; leaves nothing behind. `option` names the flag in messages
// ("--out"). The folder must be one that can really be made: every name to make within the
// file system's NAME_MAX, the whole path (with `files` in it) within PATH_MAX, and the nearest
// existing ancestor a writable directory that takes a new directory (a probe entry is made and
// removed at once: /proc, say, refuses even root). `files` are what the command writes, by path
// relative to `dir` ("summary.json", "plots/fig8.csv"): where one exists as a directory, or
// its folder as a file, the folder is refused too.
void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option,
                          const std::vector<std::string>& files = {});
// Checks as above and creates the folder with its parents; called only once there is a
// complete record to write, so a refused or failed run leaves nothing behind.
void PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                            const std::string& option = "--out");

// Fails with InputError unless `path`'s folder exists, is writable and takes a new file, and
// `path` with its temporary's name fits NAME_MAX and PATH_MAX (a file to write).
void CheckWritableParent(const std::filesystem::path& path, const std::string& option);
// Fails with InputError unless `dir` could be made with its parents (a folder to make), as
// CheckOutputDirectory checks a folder that does not exist yet, with room for the temporary
// name of a folder staged beside it (StagedDirectory).
void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option);

}  // namespace trackcover::sim
