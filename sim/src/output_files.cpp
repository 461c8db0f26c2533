#include "trackcover/sim/output_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "trackcover/sim/temporaries.hpp"

namespace trackcover::sim {
namespace {

// The length of the well-formed UTF-8 sequence at text[i], or 0 with `skip` set to the length
// of its maximal ill-formed subpart (Unicode 15, section 3.9; what Python's errors="replace"
// and browsers turn into one U+FFFD each).
std::size_t Utf8Sequence(std::string_view text, std::size_t i, std::size_t& skip) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t continuations = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the first continuation byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    continuations = 1;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    continuations = 2;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no UTF-16 surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    continuations = 3;
    if (lead == 0xF0) low = 0x90;   // no overlong forms
    if (lead == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    skip = 1;
    return 0;
  }
  for (std::size_t k = 1; k <= continuations; ++k) {
    if (i + k >= text.size() || byte(i + k) < low || byte(i + k) > high) {
      skip = k;
      return 0;
    }
    low = 0x80;
    high = 0xBF;
  }
  return continuations + 1;
}

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

}  // namespace

std::string ValidUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    std::size_t skip = 0;
    if (const std::size_t n = Utf8Sequence(text, i, skip); n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out.append(kReplacement);
      i += skip;
    }
  }
  return out;
}

std::string ShellQuote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string ShellWord(std::string_view text) {
  const auto plain = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("_./,:=+@%-").find(c) != std::string_view::npos;
  };
  if (!text.empty() && std::all_of(text.begin(), text.end(), plain)) return std::string(text);
  const bool control = std::any_of(text.begin(), text.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (!control && ValidUtf8(text) == text) return ShellQuote(text);
  std::string out = "$'";
  for (std::size_t i = 0; i < text.size();) {
    std::size_t skip = 0;
    const std::size_t n = Utf8Sequence(text, i, skip);
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (n > 1 || (n == 1 && c >= 0x20 && c != 0x7f)) {
      if (c == '\\' || c == '\'') out += '\\';
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    for (std::size_t k = 0; k < (n > 0 ? n : skip); ++k) {  // a control byte or invalid bytes
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(text[i + k]));
      out += escaped;
    }
    i += n > 0 ? n : skip;
  }
  return out + "'";
}

std::string OneLine(std::string_view text) {
  std::string out = ValidUtf8(text);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return out;
}

std::string FormatNumber(double value, std::string_view what) {
  if (!std::isfinite(value)) {
    std::string message(what);
    if (!message.empty()) message += ": ";
    message += std::isnan(value) ? "NaN" : value > 0 ? "+infinity" : "-infinity";
    throw OutputError(message + " is not a finite number; outputs never hold one");
  }
  if (value == 0.0) return "0";  // also maps -0 to 0, so signs of zeros never differ
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string BuildOutput(const std::filesystem::path& file,
                        const std::function<std::string()>& build) {
  try {
    return build();
  } catch (const OutputError& e) {
    throw OutputError(file.string() + ": " + e.what());
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  // Until the temporary is renamed or removed, SIGINT/SIGTERM wait (sim/temporaries.hpp).
  const TemporaryScope scope;
  CheckInterrupted();
  const std::filesystem::path temp = TemporaryFileFor(path);
  const auto fail = [&](int error, const std::string& what) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw OutputError("cannot " + what + " " + path.string() + ": " + std::strerror(error));
  };
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) fail(errno, "create a temporary file for");
  // errno of the first failing call: fclose after a failed write may report something else.
  int error = 0;
  if (std::fwrite(content.data(), 1, content.size(), file) != content.size()) error = errno;
  if (error == 0 && std::fflush(file) != 0) error = errno;
  if (error == 0 && ::fsync(::fileno(file)) != 0) error = errno;
  if (std::fclose(file) != 0 && error == 0) error = errno;
  if (error != 0) fail(error, "write");
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) fail(ec.value(), "rename the finished temporary file to");
}

std::string JsonQuote(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) >= 0x80) {  // well-formed UTF-8 as it is, else U+FFFD
      std::size_t skip = 0;
      const std::size_t n = Utf8Sequence(text, i, skip);
      out.append(n > 0 ? text.substr(i, n) : kReplacement);
      i += n > 0 ? n : skip;
      continue;
    }
    ++i;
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
  return AddRaw(key, FormatNumber(value, "key '" + std::string(key) + "'"));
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
  return AddRaw(key, value ? FormatNumber(*value, "key '" + std::string(key) + "'") : "null");
}
JsonObject& JsonObject::Add(std::string_view key, const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ", ";
    // The context is built only for the error: histories can be long.
    text +=
        std::isfinite(values[i])
            ? FormatNumber(values[i])
            : FormatNumber(values[i], "key '" + std::string(key) + "'[" + std::to_string(i) + "]");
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
  // The header's fields name the columns in error messages.
  std::vector<std::string> columns;
  for (std::size_t start = 0; start <= header.size();) {
    const std::size_t end = std::min(header.find(',', start), header.size());
    columns.emplace_back(header.substr(start, end - start));
    start = end + 1;
  }
  columns.resize(5);
  std::string out(header);
  out += "\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    // Contexts are built only for an error: these tables have millions of cells.
    const auto where = [&](int c, const std::string& entity) {
      return "column '" + columns[c] + "' (step " + std::to_string(k) +
             (entity.empty() ? "" : ", " + columns[2] + " " + entity) + ")";
    };
    if (!std::isfinite(times[k])) FormatNumber(times[k], where(1, ""));
    const std::string prefix = std::to_string(k) + "," + FormatNumber(times[k]) + ",";
    for (std::size_t e = 0; e < rows[k].size(); ++e) {
      const Eigen::Vector2d& p = rows[k][e];
      if (!p.allFinite()) {
        const int c = std::isfinite(p.x()) ? 4 : 3;
        FormatNumber(p[c - 3], where(c, std::to_string(e)));
      }
      out +=
          prefix + std::to_string(e) + "," + FormatNumber(p.x()) + "," + FormatNumber(p.y()) + "\n";
    }
  }
  return out;
}

}  // namespace trackcover::sim
