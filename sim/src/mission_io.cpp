#include "trackcover/sim/mission_io.hpp"

#include "trackcover/sim/output_files.hpp"

namespace trackcover::sim {
namespace {

std::string TrajectoriesCsv(const MissionRecord& record) {
  std::vector<std::vector<Eigen::Vector2d>> positions(record.vehicle_states.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    for (const Eigen::VectorXd& s : record.vehicle_states[k]) positions[k].push_back(s.head<2>());
  }
  return PerStepTableCsv("step,time,vehicle,x,y", record.times, positions);
}

std::string DetectionsCsv(const MissionRecord& record) {
  std::string out = "step,time,sensor,target\n";
  for (const DetectionEvent& e : record.detections) {
    out += std::to_string(e.step) + "," + FormatNumber(e.time, "column 'time'") + "," +
           std::to_string(e.sensor) + "," +
           (e.target == DetectionEvent::kFalseAlarm ? std::string("false_alarm")
                                                    : std::to_string(e.target)) +
           "\n";
  }
  return out;
}

std::string ContactsCsv(const MissionRecord& record) {
  std::string out = "step,time,vehicle,other\n";
  for (const ContactEvent& e : record.contacts) {
    out += std::to_string(e.step) + "," + FormatNumber(e.time, "column 'time'") + "," +
           std::to_string(e.vehicle) + "," +
           (e.other == ContactEvent::kWall ? std::string("wall") : std::to_string(e.other)) + "\n";
  }
  return out;
}

// [t or null, ...]: when each target was first detected.
std::string FirstDetections(const MissionRecord& record) {
  std::string out = "[";
  for (std::size_t m = 0; m < record.first_detection_by_target.size(); ++m) {
    const std::optional<double>& t = record.first_detection_by_target[m];
    out += (m ? ", " : "") + (t ? FormatNumber(*t, "first_detection_by_target") : "null");
  }
  return out + "]";
}

}  // namespace

const std::vector<std::string>& MissionOutputFiles() {
  static const std::vector<std::string> kFiles = {"trajectories.csv", "controls.csv",
                                                  "target.csv",       "detections.csv",
                                                  "contacts.csv",     "summary.json"};
  return kFiles;
}

std::string MissionSummaryJson(const Scenario& scenario, const MissionRecord& record) {
  JsonObject summary;
  summary.Add("scenario", scenario.name)
      .Add("planner", record.planner)
      .Add("seed", static_cast<unsigned long long>(record.seed))
      .Add("sensors", scenario.NumSensors())
      .Add("targets", static_cast<int>(record.targets.size()))
      .Add("steps", static_cast<int>(record.controls.size()))
      .Add("time_step", scenario.time_step)
      .Add("first_detection_time", record.first_detection_time)
      .AddRaw("first_detection_by_target", FirstDetections(record))
      .Add("detection_events", static_cast<int>(record.detections.size()))
      .Add("false_alarms", record.false_alarms)
      .Add("detections_by_target", std::vector<double>(record.detections_by_target.begin(),
                                                       record.detections_by_target.end()))
      .Add("contact_events", static_cast<int>(record.contacts.size()))
      .Add("displaced_vehicle_steps", record.displaced_vehicle_steps)
      .Add("clamped_controls", record.clamped_controls)
      .Add("setup_seconds", record.setup_seconds)
      .Add("wall_seconds", record.wall_seconds);
  return summary.Text();
}

void WriteMissionOutputs(const std::filesystem::path& dir, const Scenario& scenario,
                         const MissionRecord& record) {
  // Render every file before writing any, so a formatting failure writes nothing.
  const std::string trajectories =
      BuildOutput(dir / "trajectories.csv", [&] { return TrajectoriesCsv(record); });
  const std::string controls = BuildOutput(dir / "controls.csv", [&] {
    return PerStepTableCsv("step,time,vehicle,ux,uy", record.times, record.controls);
  });
  const std::string target = BuildOutput(dir / "target.csv", [&] {
    return PerStepTableCsv("step,time,target,x,y", record.times, record.target_positions);
  });
  const std::string detections =
      BuildOutput(dir / "detections.csv", [&] { return DetectionsCsv(record); });
  const std::string contacts =
      BuildOutput(dir / "contacts.csv", [&] { return ContactsCsv(record); });
  const std::string summary_text =
      BuildOutput(dir / "summary.json", [&] { return MissionSummaryJson(scenario, record); });

  WriteFileAtomically(dir / "trajectories.csv", trajectories);
  WriteFileAtomically(dir / "controls.csv", controls);
  WriteFileAtomically(dir / "target.csv", target);
  WriteFileAtomically(dir / "detections.csv", detections);
  WriteFileAtomically(dir / "contacts.csv", contacts);
  WriteFileAtomically(dir / "summary.json", summary_text);
}

}  // namespace trackcover::sim
