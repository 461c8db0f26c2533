#pragma once
// A mission's record as files: CSV tables and summary.json, each written atomically.
#include <filesystem>
#include <string>

#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::sim {

// trajectories.csv, controls.csv, target.csv, detections.csv, contacts.csv, summary.json.
// Every byte but summary.json's wall-clock fields is a function of scenario and seed.
void WriteMissionOutputs(const std::filesystem::path& dir, const Scenario& scenario,
                         const MissionRecord& record);

// summary.json's text: counts, first detection and timings of one mission.
std::string MissionSummaryJson(const Scenario& scenario, const MissionRecord& record);

// The names WriteMissionOutputs produces, for callers that check or list them.
const std::vector<std::string>& MissionOutputFiles();

}  // namespace trackcover::sim
