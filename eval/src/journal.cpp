#include "trackcover/eval/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>

#include "byte_codec.hpp"
#include "trackcover/sim/output_files.hpp"

namespace trackcover::eval {
namespace {

constexpr std::string_view kMagic = "TCMJ";
constexpr std::size_t kFrameBytes = 4 + 1 + 8 + 8;

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ',';
    out += n;
  }
  return out;
}

std::string JoinInts(const std::vector<int>& values) {
  std::string out;
  for (int v : values) {
    if (!out.empty()) out += ',';
    out += std::to_string(v);
  }
  if (out.size() > 60) out = out.substr(0, 57) + "...";  // enough to see that they differ
  return out;
}

// A journal that cannot be written is an output failure (full disk), not an internal bug.
[[noreturn]] void ThrowErrno(const std::string& what) {
  throw sim::OutputError(what + ": " + std::strerror(errno));
}

void WriteAll(int fd, std::string_view bytes, const std::filesystem::path& path) {
  while (!bytes.empty()) {
    const ssize_t wrote = ::write(fd, bytes.data(), bytes.size());
    if (wrote < 0) {
      if (errno == EINTR) continue;
      ThrowErrno("cannot write " + path.string());
    }
    bytes.remove_prefix(static_cast<std::size_t>(wrote));
  }
}

// The directory entry of a new file must be durable too, or a crash could lose the file.
void SyncDirectory(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // best effort: some file systems refuse to open directories
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string CompareHeaders(const JournalHeader& journal, const JournalHeader& run) {
  std::string diff;
  auto note = [&](const std::string& what, const std::string& was, const std::string& is) {
    if (was != is) diff += what + ": the journal has " + was + ", this run " + is + "\n";
  };
  note("format", journal.format, run.format);
  note("scenario", journal.scenario_name, run.scenario_name);
  note("scenario file contents (hash)", std::to_string(journal.scenario_hash),
       std::to_string(run.scenario_hash));
  note("planners", Join(journal.spec.planners), Join(run.spec.planners));
  note("initial conditions", std::to_string(journal.spec.num_conditions),
       std::to_string(run.spec.num_conditions));
  note("targets", std::to_string(journal.spec.num_targets), std::to_string(run.spec.num_targets));
  note("targets per mission", std::to_string(journal.spec.targets_per_mission),
       std::to_string(run.spec.targets_per_mission));
  note("seed", std::to_string(journal.spec.base_seed), std::to_string(run.spec.base_seed));
  if (journal.conditions != run.conditions) {  // compared whole, shown shortened
    diff += "conditions: the journal has " + JoinInts(journal.conditions) + ", this run " +
            JoinInts(run.conditions) + "\n";
  }
  note("steps", std::to_string(journal.num_steps), std::to_string(run.num_steps));
  return diff;
}

std::string EncodeHeader(const JournalHeader& header) {
  codec::Writer w;
  w.Str(header.format);
  w.Str(header.scenario_name);
  w.U64(header.scenario_hash);
  w.U64(header.spec.planners.size());
  for (const std::string& name : header.spec.planners) w.Str(name);
  w.U64(static_cast<std::uint64_t>(header.spec.num_conditions));
  w.U64(static_cast<std::uint64_t>(header.spec.num_targets));
  w.U64(static_cast<std::uint64_t>(header.spec.targets_per_mission));
  w.U64(header.spec.base_seed);
  w.U64(header.conditions.size());
  for (int c : header.conditions) w.U64(static_cast<std::uint64_t>(c));
  w.U64(static_cast<std::uint64_t>(header.num_steps));
  return w.Take();
}

JournalHeader DecodeHeader(std::string_view payload) {
  codec::Reader r(payload);
  JournalHeader header;
  header.format = r.Str();
  header.scenario_name = r.Str();
  header.scenario_hash = r.U64();
  const std::uint64_t planners = r.U64();
  if (planners > payload.size()) throw std::runtime_error("journal header: bad planner count");
  for (std::uint64_t p = 0; p < planners; ++p) header.spec.planners.push_back(r.Str());
  header.spec.num_conditions = static_cast<int>(r.U64());
  header.spec.num_targets = static_cast<int>(r.U64());
  header.spec.targets_per_mission = static_cast<int>(r.U64());
  header.spec.base_seed = r.U64();
  for (std::uint64_t c : r.U64s()) header.conditions.push_back(static_cast<int>(c));
  header.num_steps = static_cast<int>(r.U64());
  if (!r.AtEnd()) throw std::runtime_error("journal header: trailing bytes");
  return header;
}

std::string EncodeCondition(const ConditionOutcome& outcome) {
  codec::Writer w;
  w.U64(static_cast<std::uint64_t>(outcome.condition));
  w.U64(outcome.seed);
  w.F64(outcome.track_seconds);
  w.U64(outcome.planners.size());
  for (const PlannerOutcome& p : outcome.planners) {
    w.Str(p.planner);
    w.F64(p.objective);
    w.F64(p.max_separation_violation);
    w.U64(static_cast<std::uint64_t>(p.contact_events));
    w.F64(p.plan_seconds);
    w.F64(p.fly_seconds);
    w.F64(p.metric_seconds);
    w.F64s(p.pd_sum);
    w.U64s(p.counts.inside);
    w.U64s(p.counts.detected);
    w.U64s(p.counts.excess);
    w.U64s(p.detections.first_report);
    w.U64s(p.detections.kept_steps);
    w.U64(p.detections.flights);
    w.U64(p.detections.false_detections);
  }
  return w.Take();
}

ConditionOutcome DecodeCondition(std::string_view payload) {
  codec::Reader r(payload);
  ConditionOutcome outcome;
  outcome.condition = static_cast<int>(r.U64());
  outcome.seed = r.U64();
  outcome.track_seconds = r.F64();
  const std::uint64_t planners = r.U64();
  if (planners > payload.size()) throw std::runtime_error("condition record: bad planner count");
  for (std::uint64_t i = 0; i < planners; ++i) {
    PlannerOutcome p;
    p.planner = r.Str();
    p.objective = r.F64();
    p.max_separation_violation = r.F64();
    p.contact_events = static_cast<int>(r.U64());
    p.plan_seconds = r.F64();
    p.fly_seconds = r.F64();
    p.metric_seconds = r.F64();
    p.pd_sum = r.F64s();
    p.counts.inside = r.U64s();
    p.counts.detected = r.U64s();
    p.counts.excess = r.U64s();
    p.detections.first_report = r.U64s();
    p.detections.kept_steps = r.U64s();
    p.detections.flights = r.U64();
    p.detections.false_detections = r.U64();
    outcome.planners.push_back(std::move(p));
  }
  if (!r.AtEnd()) throw std::runtime_error("condition record: trailing bytes");
  return outcome;
}

std::string FrameRecord(RecordKind kind, std::string_view payload) {
  codec::Writer w;
  w.U64(payload.size());
  w.U64(Fnv1a64(payload));
  std::string frame(kMagic);
  frame.push_back(static_cast<char>(kind));
  frame += w.Take();
  frame.append(payload);
  return frame;
}

JournalContents ReadJournal(const std::filesystem::path& path) {
  // Read record by record, never more than the file holds: a length is checked against the
  // bytes left before its payload is read, and reading stops at the first record that is not
  // whole and sound, so a damaged or foreign file costs no more than its valid prefix.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("cannot read " + path.string() + ": not a regular file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (!in || ec) throw std::runtime_error("cannot read " + path.string());
  JournalContents contents;
  std::set<int> seen;
  std::uint64_t pos = 0;
  std::string frame(kFrameBytes, '\0');
  std::string payload;
  while (size - pos >= kFrameBytes) {
    if (!in.read(frame.data(), static_cast<std::streamsize>(kFrameBytes))) break;
    if (std::string_view(frame).substr(0, 4) != kMagic) break;
    const char kind = frame[4];
    codec::Reader sizes(std::string_view(frame).substr(5));
    const std::uint64_t length = sizes.U64();
    const std::uint64_t checksum = sizes.U64();
    if (length > size - pos - kFrameBytes) break;  // torn: the payload never finished
    payload.resize(static_cast<std::size_t>(length));
    if (!in.read(payload.data(), static_cast<std::streamsize>(length))) break;
    if (Fnv1a64(payload) != checksum) break;
    try {
      if (kind == static_cast<char>(RecordKind::kHeader) && !contents.header && pos == 0) {
        contents.header = DecodeHeader(payload);
      } else if (kind == static_cast<char>(RecordKind::kCondition) && contents.header) {
        ConditionOutcome outcome = DecodeCondition(payload);
        if (seen.insert(outcome.condition).second) {
          contents.conditions.push_back(std::move(outcome));
        }
      } else {
        break;  // out of place: treat it and what follows as corrupt
      }
    } catch (const std::runtime_error&) {
      break;
    }
    pos += kFrameBytes + length;
  }
  contents.valid_bytes = pos;
  contents.dropped_bytes = size - pos;
  return contents;
}

JournalWriter JournalWriter::Create(const std::filesystem::path& path,
                                    const JournalHeader& header) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) ThrowErrno("cannot create " + path.string());
  JournalWriter writer(fd, path);
  writer.Append(RecordKind::kHeader, EncodeHeader(header));
  SyncDirectory(path);
  return writer;
}

JournalWriter JournalWriter::Reopen(const std::filesystem::path& path, std::uint64_t valid_bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) ThrowErrno("cannot open " + path.string());
  JournalWriter writer(fd, path);
  if (::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0 || ::fsync(fd) != 0) {
    ThrowErrno("cannot truncate " + path.string());
  }
  if (::lseek(fd, 0, SEEK_END) < 0) ThrowErrno("cannot seek " + path.string());
  return writer;
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::Append(RecordKind kind, std::string_view payload) {
  // One write of the whole frame, so a kill leaves at most one torn record at the end.
  WriteAll(fd_, FrameRecord(kind, payload), path_);
  if (::fsync(fd_) != 0) ThrowErrno("cannot sync " + path_.string());
}

}  // namespace trackcover::eval
