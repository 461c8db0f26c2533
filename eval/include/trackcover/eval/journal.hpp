#pragma once
// The durable record of a Monte-Carlo run: an append-only file of self-checking records (a
// header describing the run, then one record per finished condition), each fsynced before it
// counts. A run killed at any moment loses no finished condition, and a torn last record (a
// kill mid-write) fails its length or checksum and is dropped. Outputs are regenerated from
// the journal in condition order, so their bytes never depend on finish order or threads.
//
// Record framing: "TCMJ", kind byte, payload length (u64), FNV-1a-64 of the payload (u64),
// payload; integers little-endian, doubles as their IEEE-754 bits, so records are exact.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackcover/eval/montecarlo.hpp"

namespace trackcover::eval {

std::uint64_t Fnv1a64(std::string_view bytes);

// What must match for --resume to continue a journal.
struct JournalHeader {
  // -2: condition records hold each planner's DetectionRecord (issue 20); a -1 journal is
  // refused by --resume as a different run.
  std::string format = "trackcover-montecarlo-2";
  std::string scenario_name;
  std::uint64_t scenario_hash = 0;  // Fnv1a64 of the scenario file's bytes
  MonteCarloSpec spec;
  std::vector<int> conditions;  // the subset of 0 .. N-1 this run evaluates, ascending
  int num_steps = 0;
};

// "" when the two describe the same run, else one line per difference.
std::string CompareHeaders(const JournalHeader& journal, const JournalHeader& run);

std::string EncodeHeader(const JournalHeader& header);
JournalHeader DecodeHeader(std::string_view payload);  // throws std::runtime_error
std::string EncodeCondition(const ConditionOutcome& outcome);
ConditionOutcome DecodeCondition(std::string_view payload);  // throws std::runtime_error

enum class RecordKind : char { kHeader = 'H', kCondition = 'C' };
std::string FrameRecord(RecordKind kind, std::string_view payload);

struct JournalContents {
  std::optional<JournalHeader> header;       // absent: no whole header record
  std::vector<ConditionOutcome> conditions;  // file order, first record per condition only
  std::uint64_t valid_bytes = 0;             // the prefix made of whole, checked records
  std::uint64_t dropped_bytes = 0;           // a torn or corrupt tail after it
};

// Reads whole records up to the first torn or corrupt one. A missing file throws.
JournalContents ReadJournal(const std::filesystem::path& path);

class JournalWriter {
 public:
  // A new journal holding only `header` (an existing file is replaced).
  static JournalWriter Create(const std::filesystem::path& path, const JournalHeader& header);
  // An existing journal cut back to its first `valid_bytes` (dropping a torn tail).
  static JournalWriter Reopen(const std::filesystem::path& path, std::uint64_t valid_bytes);
  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&&) = delete;
  JournalWriter(const JournalWriter&) = delete;
  ~JournalWriter();

  // Appends one framed record and fsyncs; once this returns the record survives any kill.
  void Append(RecordKind kind, std::string_view payload);

 private:
  JournalWriter(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace trackcover::eval
