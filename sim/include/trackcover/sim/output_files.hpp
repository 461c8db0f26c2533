#pragma once
// Output plumbing shared by every writer: exact, locale-free number text; files that appear
// whole or not at all; and a small JSON object builder.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trackcover::sim {

// An output that is not written: a value that is NaN or infinite, or a file the system would
// not take (full disk, permissions). The message names the file and, for a value, its column
// or key. main() reports it as "error: ..." with exit 1 (docs/hardening.md).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Shortest text that reads back to the same double. NaN or infinity throws OutputError naming
// `what` (a column or key, if given): no output file ever carries them.
std::string FormatNumber(double value, std::string_view what = {});

// The text of `file` from `build`, with `file` named in any OutputError it throws; build every
// file of a run this way before writing any, so a bad value writes nothing.
std::string BuildOutput(const std::filesystem::path& file,
                        const std::function<std::string()>& build);

// Writes to a temporary name in the same directory (PATH.tmp.PID), fsyncs and renames it over
// `path`, so a crash or a full disk never leaves a half-written file; on failure the temporary
// is removed and OutputError names `path` and the system's reason. A SIGINT or SIGTERM waits
// until the temporary is gone; one that came before the call throws Interrupted
// (sim/temporaries.hpp) and writes nothing.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Keys keep insertion order, so the text is deterministic. A NaN or infinite value throws
// OutputError naming its key.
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

// A JSON string for any bytes: '"', '\' and control characters escaped, well-formed UTF-8
// copied, and each maximal ill-formed subsequence replaced by U+FFFD, so the text is always
// valid JSON and a valid UTF-8 string reads back exactly.
std::string JsonQuote(std::string_view text);

// `text` with each maximal ill-formed UTF-8 subsequence replaced by U+FFFD.
std::string ValidUtf8(std::string_view text);
// ValidUtf8(text) with every control character (newline, tab, DEL, ...) a space: a name put on
// one line of a script or a Markdown heading.
std::string OneLine(std::string_view text);

// `text` single-quoted for sh (every byte but NUL kept), e.g. in a popen command.
std::string ShellQuote(std::string_view text);
// `text` as one word of a command line a person copies into bash: as it is when it holds only
// [A-Za-z0-9_./,:=+@%-] (ordinary paths and values), single-quoted when it is otherwise one
// line of valid UTF-8, and $'...' with \xHH escapes when it holds control characters or
// invalid UTF-8 (so the text stays one valid line and the shell reads back the same bytes).
std::string ShellWord(std::string_view text);

// "step,time,<entity>,<a>,<b>" rows, one per entity per step: rows[k][e] at times[k]. The one
// writer of every per-step trajectory, control and target table. A NaN or infinite value
// throws OutputError naming its column, step and entity.
std::string PerStepTableCsv(std::string_view header, const std::vector<double>& times,
                            const std::vector<std::vector<Eigen::Vector2d>>& rows);

}  // namespace trackcover::sim
