#pragma once
// The output-folder policy of every command and library that writes a folder of results
// (docs/hardening.md): a folder that holds files (another run's?) is refused unless `force`;
// --force replaces the files the writer makes and leaves any other file alone.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace trackcover::sim {

// Bad input that is not a scenario file: a command-line option, an output folder that cannot
// be used, a tool that is missing. The CLI reports it as "error: ..." with exit 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checked before any work; touches nothing. `option` names the flag in messages ("--out").
void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option);
// Checks as above and creates the folder with its parents; called only once there is a
// complete record to write, so a refused or failed run leaves nothing behind.
void PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                            const std::string& option = "--out");

// Fails with InputError unless `path`'s folder exists and is writable (a file to write).
void CheckWritableParent(const std::filesystem::path& path, const std::string& option);
// Fails with InputError unless `dir` could be made with its parents (a folder to make).
void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option);

}  // namespace trackcover::sim
