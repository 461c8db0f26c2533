// The journal: exact round trips, a torn last record (a kill mid-write) detected and dropped
// at every possible cut, and --resume's header comparison.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "trackcover/eval/journal.hpp"

using namespace trackcover;
namespace fs = std::filesystem;

namespace {

eval::ConditionOutcome Outcome(int condition) {
  eval::ConditionOutcome o;
  o.condition = condition;
  o.seed = 100 + condition;
  o.track_seconds = 0.25;
  for (const char* name : {"grid", "random"}) {
    eval::PlannerOutcome p;
    p.planner = name;
    p.pd_sum = {0.1 * condition, 1.0 / 3.0, -0.0, 5e-324};  // exact bits, subnormals included
    p.counts.inside = {1, 2, 3, 4};
    p.counts.detected = {1, 3, 5, 7};
    p.counts.excess = {0, 0, 1, 0xffffffffffULL};
    p.objective = 0.125 + condition;
    p.max_separation_violation = 2.5;
    p.contact_events = 3;
    p.plan_seconds = 0.5;
    p.detections.first_report = {0, 3, 4, 0};
    p.detections.kept_steps = {0, 1, 0, 0};
    p.detections.flights = 4;
    p.detections.false_detections = 0xffffffffffULL;
    o.planners.push_back(p);
  }
  return o;
}

eval::JournalHeader Header() {
  eval::JournalHeader h;
  h.scenario_name = "paper_fig5";
  h.scenario_hash = eval::Fnv1a64("name: paper_fig5\n");
  h.spec.planners = {"grid", "random"};
  h.spec.num_conditions = 5;
  h.spec.num_targets = 1000;
  h.spec.base_seed = 1;
  h.conditions = {0, 1, 2, 3, 4};
  h.num_steps = 4;
  return h;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

fs::path TempJournal(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "trackcover_test_journal";
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("journal records round-trip exactly", "[montecarlo][journal]") {
  const eval::ConditionOutcome o = Outcome(2);
  const std::string bytes = eval::EncodeCondition(o);
  const eval::ConditionOutcome back = eval::DecodeCondition(bytes);
  CHECK(eval::EncodeCondition(back) == bytes);
  CHECK(back.planners[1].pd_sum == o.planners[1].pd_sum);
  CHECK(back.planners[0].counts.excess == o.planners[0].counts.excess);
  CHECK(back.planners[1].detections.first_report == o.planners[1].detections.first_report);
  CHECK(back.planners[1].detections.kept_steps == o.planners[1].detections.kept_steps);
  CHECK(back.planners[1].detections.false_detections == 0xffffffffffULL);
  CHECK(eval::EncodeHeader(eval::DecodeHeader(eval::EncodeHeader(Header()))) ==
        eval::EncodeHeader(Header()));
  CHECK_THROWS(eval::DecodeCondition(bytes.substr(0, bytes.size() - 1)));
}

TEST_CASE("a torn last record is dropped at every cut and appending resumes cleanly",
          "[montecarlo][journal]") {
  const fs::path path = TempJournal("torn.tcmj");
  {
    eval::JournalWriter writer = eval::JournalWriter::Create(path, Header());
    for (int c : {0, 3, 1})
      writer.Append(eval::RecordKind::kCondition, eval::EncodeCondition(Outcome(c)));
  }
  const std::string whole = Slurp(path);
  const eval::JournalContents full = eval::ReadJournal(path);
  REQUIRE(full.header.has_value());
  REQUIRE(full.conditions.size() == 3);
  CHECK(full.dropped_bytes == 0);
  const std::size_t last =
      eval::FrameRecord(eval::RecordKind::kCondition, eval::EncodeCondition(Outcome(1))).size();
  const std::size_t good = whole.size() - last;
  for (std::size_t cut = good; cut < whole.size(); ++cut) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << whole.substr(0, cut);
    const eval::JournalContents torn = eval::ReadJournal(path);
    REQUIRE(torn.conditions.size() == 2);
    REQUIRE(torn.valid_bytes == good);
    REQUIRE(torn.dropped_bytes == cut - good);
  }
  // A flipped byte inside the last payload fails its checksum.
  std::string corrupt = whole;
  corrupt[whole.size() - 10] ^= 0x40;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << corrupt;
  eval::JournalContents damaged = eval::ReadJournal(path);
  CHECK(damaged.conditions.size() == 2);
  // Reopening cuts the tail; a new record then follows the good prefix.
  {
    eval::JournalWriter writer = eval::JournalWriter::Reopen(path, damaged.valid_bytes);
    writer.Append(eval::RecordKind::kCondition, eval::EncodeCondition(Outcome(4)));
  }
  const eval::JournalContents resumed = eval::ReadJournal(path);
  REQUIRE(resumed.conditions.size() == 3);
  CHECK(resumed.conditions[2].condition == 4);
  CHECK(resumed.dropped_bytes == 0);
  fs::remove(path);
}

TEST_CASE("a journal from a different run is told apart field by field", "[montecarlo][journal]") {
  CHECK(eval::CompareHeaders(Header(), Header()).empty());
  eval::JournalHeader other = Header();
  other.spec.num_targets = 999;
  other.spec.planners = {"grid"};
  const std::string diff = eval::CompareHeaders(Header(), other);
  CHECK(diff.find("targets") != std::string::npos);
  CHECK(diff.find("planners") != std::string::npos);
  other = Header();
  other.scenario_hash ^= 1;
  CHECK(eval::CompareHeaders(Header(), other).find("hash") != std::string::npos);
  other = Header();
  other.conditions = {0, 1, 2, 3};
  CHECK(!eval::CompareHeaders(Header(), other).empty());
  // A journal written before the sensor-report records (format -1) is not resumed.
  other = Header();
  other.format = "trackcover-montecarlo-1";
  CHECK(eval::CompareHeaders(other, Header()).find("format") != std::string::npos);
  other = Header();
  other.spec.planners = {"grid", "random:closed"};
  CHECK(eval::CompareHeaders(Header(), other).find("planners") != std::string::npos);
}

TEST_CASE("reading a journal costs its valid records only, and needs a regular file",
          "[montecarlo][journal]") {
  // The whole file was read into memory before its records were looked at: 64 GiB of zeros
  // after the records (a sparse file, no disk used) asked for 64 GiB.
  const fs::path path = TempJournal("sparse_tail.tcmj");
  {
    eval::JournalWriter writer = eval::JournalWriter::Create(path, Header());
    writer.Append(eval::RecordKind::kCondition, eval::EncodeCondition(Outcome(2)));
  }
  const std::uintmax_t valid = fs::file_size(path);
  const std::uintmax_t tail = std::uintmax_t{64} << 30;
  fs::resize_file(path, valid + tail);
  const eval::JournalContents contents = eval::ReadJournal(path);
  CHECK(contents.header.has_value());
  CHECK(contents.conditions.size() == 1);
  CHECK(contents.valid_bytes == valid);
  CHECK(contents.dropped_bytes == tail);
  // A length prefix beyond the file's end is a torn record, never an allocation.
  std::string frame = eval::FrameRecord(eval::RecordKind::kCondition, "x");
  frame[5 + 7] = '\x7f';  // the top byte of the payload length: ~9e18 bytes
  fs::resize_file(path, valid);
  std::ofstream(path, std::ios::binary | std::ios::app) << frame;
  CHECK(eval::ReadJournal(path).valid_bytes == valid);
  fs::remove(path);
  // Not a regular file: refused without reading (a directory, /dev/zero).
  CHECK_THROWS_WITH(eval::ReadJournal(fs::temp_directory_path()),
                    Catch::Contains("not a regular file"));
  CHECK_THROWS_WITH(eval::ReadJournal("/dev/zero"), Catch::Contains("not a regular file"));
}
