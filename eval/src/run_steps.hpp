#pragma once
// The steps of RunMonteCarlo (run.hpp) that have a concern of their own: the up-front size
// check, and rank 0's output folder with its journal.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/run.hpp"

namespace trackcover::eval {

std::vector<std::string> SplitCommas(const std::string& text);

inline constexpr const char* kJournalFile = "journal.tcmj";

// Rank 0's folder: the journal open for appending, and which conditions are left to do.
struct RootSetup {
  std::optional<JournalWriter> journal;
  std::vector<int> todo;
  std::size_t already = 0;  // conditions a resumed journal already holds
};

// A new run replaces a previous run's files (with --force); --resume continues a journal
// written by the same run and drops a torn tail. Refusals throw sim::InputError.
RootSetup PrepareRunFolder(const MonteCarloRequest& request, const JournalHeader& header);

// Every file the run writes besides the journal, in DIR and DIR/plots.
void RemoveLeftovers(const std::filesystem::path& dir);

}  // namespace trackcover::eval
