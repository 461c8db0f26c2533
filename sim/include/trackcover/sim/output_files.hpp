#pragma once
// Output plumbing shared by every writer: exact, locale-free number text; files that appear
// whole or not at all; and a small JSON object builder.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trackcover::sim {

// Shortest text that reads back to the same double. NaN or infinity throws: no output file
// ever carries them.
std::string FormatNumber(double value);

// Writes to a temporary name in the same directory and renames it over `path`, so a crash or
// a full disk never leaves a half-written file.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Keys keep insertion order, so the text is deterministic.
class JsonObject {
 public:
  JsonObject& Add(std::string_view key, double value);
  JsonObject& Add(std::string_view key, int value);
  JsonObject& Add(std::string_view key, long long value);
  JsonObject& Add(std::string_view key, unsigned long long value);
  JsonObject& Add(std::string_view key, bool value);
  JsonObject& Add(std::string_view key, std::string_view value);
  JsonObject& Add(std::string_view key, const char* value) {
    return Add(key, std::string_view(value));
  }
  JsonObject& Add(std::string_view key, std::optional<double> value);  // null when absent
  JsonObject& Add(std::string_view key, const std::vector<double>& values);
  JsonObject& Add(std::string_view key, const JsonObject& value);
  JsonObject& AddRaw(std::string_view key, std::string json_text);
  // One line when `indent` is false, otherwise two-space indented with a final newline.
  std::string Text(bool indent = true) const;

 private:
  std::vector<std::pair<std::string, std::string>> fields_;  // key -> JSON text
};

std::string JsonQuote(std::string_view text);

// "step,time,<entity>,<a>,<b>" rows, one per entity per step: rows[k][e] at times[k]. The one
// writer of every per-step trajectory, control and target table.
std::string PerStepTableCsv(std::string_view header, const std::vector<double>& times,
                            const std::vector<std::vector<Eigen::Vector2d>>& rows);

}  // namespace trackcover::sim
