// Rank 0's output folder: locked against other runs, the journal created, or reopened for
// --resume, and the files of a previous run or an interrupted one cleared away. Nothing
// outside the run's own names is ever touched.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "run_steps.hpp"
#include "trackcover/sim/output_folders.hpp"

namespace trackcover::eval {
namespace {

namespace fs = std::filesystem;

// Everything a run writes besides the journal (DIR and DIR/plots): --force removes these,
// --resume removes their leftover temporaries.
constexpr const char* kOutputs[] = {"pd_vs_time.csv", "per_condition.csv", "detections.csv",
                                    "summary.json",   "report.md",         "fig8.png",
                                    "fig7.png",       "fig_loop.png"};
constexpr const char* kPlotFiles[] = {"fig8.csv", "fig8.gp",      "fig7.csv",
                                      "fig7.gp",  "fig_loop.csv", "fig_loop.gp"};

bool IsLeftover(const std::string& name) {
  return name.find(".tmp.") != std::string::npos ||
         (name.size() > 5 && name.compare(name.size() - 5, 5, ".part") == 0);
}

void RemovePreviousRun(const fs::path& dir) {
  fs::remove(dir / kJournalFile);
  for (const char* name : kOutputs) fs::remove(dir / name);
  for (const char* name : kPlotFiles) fs::remove(dir / "plots" / name);
  RemoveLeftovers(dir);
}

}  // namespace

// A kill during the output phase can leave WriteFileAtomically's or gnuplot's temporaries.
void RemoveLeftovers(const fs::path& dir) {
  for (const fs::path& d : {dir, dir / "plots"}) {
    if (!fs::is_directory(d)) continue;
    for (const fs::directory_entry& entry : fs::directory_iterator(d)) {
      if (entry.is_regular_file() && IsLeftover(entry.path().filename().string())) {
        fs::remove(entry.path());
      }
    }
  }
}

FolderLock::FolderLock(const fs::path& dir) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) return;  // PrepareRunFolder's own checks name what is wrong with the folder
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  ::close(fd_);
  fd_ = -1;
  if (error == EWOULDBLOCK) {
    throw sim::InputError("--out " + dir.string() +
                          ": another trackcover run holds this folder (it is writing its "
                          "journal); wait for it to finish, or choose another --out");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

RootSetup PrepareRunFolder(const MonteCarloRequest& request, const JournalHeader& header) {
  RootSetup setup;
  const fs::path& out = request.out;
  const fs::path journal = out / kJournalFile;
  // Everything the run writes, each where a file can go: checked before the folder is touched.
  std::vector<std::string> files = {kJournalFile};
  for (const char* name : kOutputs) files.emplace_back(name);
  for (const char* name : kPlotFiles) files.push_back(std::string("plots/") + name);
  // Another run's folder is refused before anything in it is read or touched.
  std::error_code ec;
  if (fs::is_directory(out, ec)) setup.lock.emplace(out);
  if (!request.resume) {
    sim::CheckOutputDirectory(out, request.force, "--out", files);
    sim::MadeFolders made =
        sim::PrepareOutputDirectory(out, request.force, "--out", {kJournalFile});
    if (!setup.lock) {
      try {  // a folder made just now, perhaps by another run at the same moment
        setup.lock.emplace(out);
        sim::CheckOutputDirectory(out, request.force, "--out");
      } catch (const sim::InputError&) {
        made.Keep();  // the other run's now
        throw;
      }
    }
    RemovePreviousRun(out);
    setup.journal.emplace(JournalWriter::Create(journal, header));
    made.Keep();
    setup.todo = header.conditions;
    return setup;
  }
  if (!fs::exists(journal)) {
    throw sim::InputError("--resume: " + out.string() + " holds no " + kJournalFile +
                          " (nothing to resume); run without --resume");
  }
  if (!fs::is_regular_file(journal, ec)) {
    throw sim::InputError(
        "--resume: " + journal.string() +
        " is not a regular file (a directory?): remove it, or choose another --out");
  }
  sim::CheckOutputDirectory(out, /*force=*/true, "--out", files);  // the outputs still to come
  JournalContents contents = ReadJournal(journal);
  if (!contents.header) {
    throw sim::InputError("--resume: " + journal.string() +
                          " has no readable header; start over with --force");
  }
  const std::string diff = CompareHeaders(*contents.header, header);
  if (!diff.empty()) {
    throw sim::InputError("--resume: the journal in " + out.string() +
                          " was written by a different run:\n" + diff +
                          "use another --out, or --force to start over");
  }
  if (contents.dropped_bytes > 0) {
    std::fprintf(stderr, "note: dropped %llu bytes of a torn record left by an interrupted run\n",
                 static_cast<unsigned long long>(contents.dropped_bytes));
  }
  RemoveLeftovers(out);
  setup.journal.emplace(JournalWriter::Reopen(journal, contents.valid_bytes));
  std::set<int> finished;
  for (const ConditionOutcome& c : contents.conditions) finished.insert(c.condition);
  for (int c : header.conditions) {
    if (finished.count(c) == 0) setup.todo.push_back(c);
  }
  setup.already = header.conditions.size() - setup.todo.size();
  return setup;
}

}  // namespace trackcover::eval
