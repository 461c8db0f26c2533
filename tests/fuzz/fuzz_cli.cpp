// Fuzz target for the command-line grammar (tools/command_line.hpp): the input is split on NUL
// and newline into argv[1..] and parsed only, no command runs. Every argv must give a command
// (exit 0) or an exit with code 0 (help, version) or 2 (usage error) and a message, and no
// exception. libFuzzer calls it in the clang fuzz build; replay_main.cpp in every build.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace {

std::vector<std::string> SplitArguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"trackcover"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(c);
    }
  }
  if (!current.empty()) args.push_back(current);
  return args;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = SplitArguments(data, size);
  std::vector<const char*> argv;
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  argv.push_back(nullptr);  // as the kernel passes it
  const trackcover::tools::ParsedCommandLine parsed =
      trackcover::tools::ParseCommandLine(static_cast<int>(args.size()), argv.data());
  if (parsed.command) {
    if (parsed.exit_code != 0 || !parsed.err.empty()) std::abort();
  } else if (parsed.exit_code == 0) {
    if (parsed.out.empty()) std::abort();  // help or version text
  } else if (parsed.exit_code != 2 || parsed.err.empty()) {
    std::abort();  // a usage error exits 2 and says why
  }
  return 0;
}
