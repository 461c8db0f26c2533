#include "trackcover/sim/output_files.hpp"

#include <unistd.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace trackcover::sim {

std::string FormatNumber(double value) {
  if (!std::isfinite(value)) {
    throw std::runtime_error("refusing to write a non-finite number (NaN or infinity)");
  }
  if (value == 0.0) return "0";  // also maps -0 to 0, so signs of zeros never differ
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    throw std::system_error(errno, std::generic_category(), "cannot create " + temp.string());
  }
  const bool wrote = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!wrote || !flushed || !closed) {
    const int error = errno;
    std::filesystem::remove(temp);
    throw std::system_error(error, std::generic_category(), "cannot write " + path.string());
  }
  std::filesystem::rename(temp, path);
}

std::string JsonQuote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

JsonObject& JsonObject::Add(std::string_view key, double value) {
  return AddRaw(key, FormatNumber(value));
}
JsonObject& JsonObject::Add(std::string_view key, int value) {
  return AddRaw(key, std::to_string(value));
}
JsonObject& JsonObject::Add(std::string_view key, long long value) {
  return AddRaw(key, std::to_string(value));
}
JsonObject& JsonObject::Add(std::string_view key, unsigned long long value) {
  return AddRaw(key, std::to_string(value));
}
JsonObject& JsonObject::Add(std::string_view key, bool value) {
  return AddRaw(key, value ? "true" : "false");
}
JsonObject& JsonObject::Add(std::string_view key, std::string_view value) {
  return AddRaw(key, JsonQuote(value));
}
JsonObject& JsonObject::Add(std::string_view key, std::optional<double> value) {
  return AddRaw(key, value ? FormatNumber(*value) : "null");
}
JsonObject& JsonObject::Add(std::string_view key, const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ", ";
    text += FormatNumber(values[i]);
  }
  return AddRaw(key, text + "]");
}
JsonObject& JsonObject::Add(std::string_view key, const JsonObject& value) {
  return AddRaw(key, value.Text(false));
}
JsonObject& JsonObject::AddRaw(std::string_view key, std::string json_text) {
  fields_.emplace_back(std::string(key), std::move(json_text));
  return *this;
}

std::string JsonObject::Text(bool indent) const {
  std::string out = "{";
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (i > 0) out += indent ? "," : ", ";
    if (indent) out += "\n  ";
    out += JsonQuote(fields_[i].first) + ": " + fields_[i].second;
  }
  out += indent ? (fields_.empty() ? "}\n" : "\n}\n") : "}";
  return out;
}

std::string PerStepTableCsv(std::string_view header, const std::vector<double>& times,
                            const std::vector<std::vector<Eigen::Vector2d>>& rows) {
  std::string out(header);
  out += "\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string prefix = std::to_string(k) + "," + FormatNumber(times[k]) + ",";
    for (std::size_t e = 0; e < rows[k].size(); ++e) {
      out += prefix + std::to_string(e) + "," + FormatNumber(rows[k][e].x()) + "," +
             FormatNumber(rows[k][e].y()) + "\n";
    }
  }
  return out;
}

}  // namespace trackcover::sim
