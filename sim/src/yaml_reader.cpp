#include "yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace trackcover::sim {
namespace {

enum class NumberParse { kOk, kNotNumber, kNonFinite, kOutOfRange };

// YAML ints and floats in decimal. std::from_chars, not yaml-cpp's as<double>, because it is
// locale-independent and rejects trailing garbage; hex/octal/underscore forms are not accepted.
NumberParse ParseNumberText(std::string_view text, double* out) {
  static constexpr std::array<std::string_view, 12> kSpecial = {".inf",  ".Inf",  ".INF",  "+.inf",
                                                                "+.Inf", "+.INF", "-.inf", "-.Inf",
                                                                "-.INF", ".nan",  ".NaN",  ".NAN"};
  if (std::find(kSpecial.begin(), kSpecial.end(), text) != kSpecial.end()) {
    return NumberParse::kNonFinite;
  }
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') {
    digits.remove_prefix(1);
    if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) {
      return NumberParse::kNotNumber;
    }
  }
  if (digits.empty()) return NumberParse::kNotNumber;
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  auto [ptr, ec] = std::from_chars(digits.data(), end, value, std::chars_format::general);
  if (ptr != end) return NumberParse::kNotNumber;
  if (ec == std::errc::result_out_of_range) return NumberParse::kOutOfRange;
  if (ec != std::errc()) return NumberParse::kNotNumber;
  if (!std::isfinite(value)) return NumberParse::kNonFinite;  // "inf", "nan" spelled plainly
  *out = value;
  return NumberParse::kOk;
}

// yaml-cpp's (YAML 1.1) boolean spellings; named in messages so "yes" is not called a string.
bool IsBooleanText(std::string_view text) {
  static constexpr std::array<std::string_view, 22> kBooleans = {
      "y",    "Y",    "yes",   "Yes",   "YES",   "n",  "N",  "no", "No",  "NO",  "true",
      "True", "TRUE", "false", "False", "FALSE", "on", "On", "ON", "off", "Off", "OFF"};
  return std::find(kBooleans.begin(), kBooleans.end(), text) != kBooleans.end();
}

std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 40;  // keep messages one line even for long scalars
  if (text.size() > kMax) return "'" + std::string(text.substr(0, kMax)) + "...'";
  return "'" + std::string(text) + "'";
}

void SkipSpaces(std::string_view s, std::size_t& i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
}

// An unsigned decimal without exponent: 2, 0.5, .5, 2.
std::optional<double> ReadDecimal(std::string_view s, std::size_t& i) {
  const std::size_t begin = i;
  std::size_t j = i;
  bool any_digit = false;
  while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j, any_digit = true;
  if (j < s.size() && s[j] == '.') {
    ++j;
    while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j, any_digit = true;
  }
  if (!any_digit) return std::nullopt;
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(s.data() + begin, s.data() + j, value, std::chars_format::fixed);
  if (ec != std::errc() || ptr != s.data() + j || !std::isfinite(value)) return std::nullopt;
  i = j;
  return value;
}

SourceLocation LocationOf(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return SourceLocation{file, 0, 0};
  return SourceLocation{file, mark.line + 1, mark.column + 1};
}

// Counts a text's documents with yaml-cpp's event parser, stopping where it stops making
// progress: yaml-cpp 0.7 (Debian 12) turns a token no node can start with, such as a lone ',',
// into an endless run of empty documents at that token, and YAML::LoadAll then allocates
// until the machine runs out of memory (yaml-cpp issue 1040, fixed upstream in 2024).
class DocumentStarts final : public YAML::EventHandler {
 public:
  // Per document: its first token (to see progress) and its root node (for messages).
  struct Start {
    YAML::Mark token;
    std::optional<YAML::Mark> root;
  };
  std::vector<Start> documents;

  void OnDocumentStart(const YAML::Mark& mark) override { documents.push_back({mark, {}}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(mark);
  }
  void OnMapEnd() override {}

 private:
  void Node(const YAML::Mark& mark) {
    if (!documents.empty() && !documents.back().root) documents.back().root = mark;
  }
};

struct DocumentScan {
  std::size_t count = 0;
  YAML::Mark second_root;              // with count > 1: where the second document is
  std::optional<YAML::Mark> stuck_at;  // set: the parser made no progress here
};

DocumentScan ScanDocuments(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  DocumentScan scan;
  while (parser.HandleNextDocument(starts)) {
    const auto& d = starts.documents;
    // Every document consumes at least one token, so a real next one starts further on.
    if (d.size() >= 2 && d[d.size() - 1].token.pos == d[d.size() - 2].token.pos) {
      scan.stuck_at = d.back().token;
      return scan;
    }
  }
  scan.count = starts.documents.size();
  if (scan.count > 1) {
    const DocumentStarts::Start& second = starts.documents[1];
    scan.second_root = second.root.value_or(second.token);
  }
  return scan;
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

std::string DescribeNumber(double value) {
  std::array<char, 64> buffer{};
  auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) return "?";
  return std::string(buffer.data(), ptr);
}

std::optional<double> ParseAngleExpression(std::string_view s) {
  std::size_t i = 0;
  SkipSpaces(s, i);
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    negative = s[i] == '-';
    ++i;
    SkipSpaces(s, i);
  }
  const std::optional<double> coefficient = ReadDecimal(s, i);
  SkipSpaces(s, i);
  double value = 0.0;
  if (s.substr(i, 3) == "deg") {
    if (!coefficient) return std::nullopt;
    i += 3;
    value = *coefficient * std::numbers::pi / 180.0;
  } else {
    if (coefficient && i < s.size() && s[i] == '*') {
      ++i;
      SkipSpaces(s, i);
    }
    if (s.substr(i, 2) != "pi") return std::nullopt;
    i += 2;
    // Multiply then divide, left to right, so the result equals the C++ expression written
    // the same way (e.g. 2 * M_PI / 3).
    value = coefficient ? *coefficient * std::numbers::pi : std::numbers::pi;
    SkipSpaces(s, i);
    if (i < s.size() && s[i] == '/') {
      ++i;
      SkipSpaces(s, i);
      const std::optional<double> denominator = ReadDecimal(s, i);
      if (!denominator || *denominator == 0.0) return std::nullopt;
      value /= *denominator;
    }
  }
  SkipSpaces(s, i);
  if (i != s.size()) return std::nullopt;
  return negative ? -value : value;
}

// ---------------------------------------------------------------------------------------------

YamlValue::YamlValue(YAML::Node node, std::string file, std::string path, YAML::Mark mark)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), mark_(mark) {
  // yaml-cpp gives an untagged node "?" (plain) or "!" (quoted), and a null one "". An explicit
  // tag (!!int, !!str, !custom) is refused whatever it says: a value's type is its key's, and
  // yaml-cpp would otherwise ignore the tag (`!!int 0.1` reading as 0.1).
  const std::string& tag = node_.IsDefined() ? node_.Tag() : std::string();
  if (!tag.empty() && tag != "?" && tag != "!") {
    constexpr std::string_view kCore = "tag:yaml.org,2002:";
    const std::string shown = tag.rfind(kCore, 0) == 0 ? "!!" + tag.substr(kCore.size()) : tag;
    Fail("explicit YAML tags are not supported, got " + Quote(shown) +
         ": remove it (each key's type is fixed by the schema)");
  }
}

SourceLocation YamlValue::Where() const {
  return LocationOf(file_, mark_);
}

void YamlValue::Fail(const std::string& message) const {
  throw ScenarioError(Where(), path_, message);
}

std::string YamlValue::Describe() const {
  if (IsNull()) return "nothing (null)";
  if (IsMap()) return "a map";
  if (IsList()) {
    const std::size_t n = node_.size();
    return "a list of " + std::to_string(n) + (n == 1 ? " item" : " items");
  }
  const std::string& text = node_.Scalar();
  if (IsQuoted()) return text.empty() ? "the empty string" : "the string " + Quote(text);
  double value = 0.0;
  switch (ParseNumberText(text, &value)) {
    case NumberParse::kOk:
      return "the number " + text;
    case NumberParse::kNonFinite:
      return "the non-finite number " + Quote(text);
    case NumberParse::kOutOfRange:
      return "the out-of-range number " + Quote(text);
    case NumberParse::kNotNumber:
      break;
  }
  if (IsBooleanText(text)) return "the boolean " + Quote(text);
  return "the string " + Quote(text);
}

std::string YamlValue::AsString() const {
  if (!IsScalar()) Fail("expected a string, got " + Describe());
  return node_.Scalar();
}

std::string YamlValue::AsScalarText() const {
  if (!IsScalar()) Fail("expected a scalar (number, string or boolean), got " + Describe());
  return node_.Scalar();
}

double YamlValue::AsNumber() const {
  if (!IsScalar() || IsQuoted()) Fail("expected a number, got " + Describe());
  double value = 0.0;
  switch (ParseNumberText(node_.Scalar(), &value)) {
    case NumberParse::kOk:
      return value;
    case NumberParse::kNonFinite:
      Fail("expected a finite number, got " + Quote(node_.Scalar()));
    case NumberParse::kOutOfRange:
      Fail("expected a number, got " + Quote(node_.Scalar()) + ", which is out of range");
    case NumberParse::kNotNumber:
      break;
  }
  Fail("expected a number, got " + Describe());
}

double YamlValue::AsAngle() const {
  if (IsScalar() && !IsQuoted()) {
    double value = 0.0;
    switch (ParseNumberText(node_.Scalar(), &value)) {
      case NumberParse::kOk:
        return value;
      case NumberParse::kNonFinite:
        Fail("expected a finite angle, got " + Quote(node_.Scalar()));
      case NumberParse::kOutOfRange:
      case NumberParse::kNotNumber:
        break;
    }
  }
  if (IsScalar()) {
    if (const auto angle = ParseAngleExpression(node_.Scalar())) return *angle;
  }
  Fail(std::string("expected an angle (") + kAngleForms + "), got " + Describe());
}

std::uint64_t YamlValue::AsUnsigned() const {
  const std::string expected = "expected a non-negative integer, got ";
  if (!IsScalar() || IsQuoted()) Fail(expected + Describe());
  std::string_view text = node_.Scalar();
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const bool all_digits = !text.empty() && std::all_of(text.begin(), text.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
  if (!all_digits) Fail(expected + Describe());
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    Fail(expected + Quote(node_.Scalar()) + ", which does not fit in 64 bits");
  }
  if (ec != std::errc() || ptr != end) Fail(expected + Describe());
  return value;
}

YamlValue YamlValue::Item(std::size_t index, const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark().is_null() ? mark_ : node.Mark();
  return YamlValue(node, file_, path_ + "[" + std::to_string(index) + "]", mark);
}

YamlValue YamlValue::Member(const std::string& key, const YAML::Node& node,
                            const YAML::Mark& key_mark) const {
  // A null value's mark lies on whatever token follows it; the key is where the user looks.
  const bool use_key = !node.IsDefined() || node.IsNull() || node.Mark().is_null();
  return YamlValue(node, file_, path_.empty() ? key : path_ + "." + key,
                   use_key ? key_mark : node.Mark());
}

std::vector<YamlValue> YamlValue::AsList() const {
  if (!IsList()) Fail("expected a list, got " + Describe());
  std::vector<YamlValue> items;
  items.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) items.push_back(Item(i, node_[i]));
  return items;
}

std::vector<YamlValue> YamlValue::AsList(std::size_t size, const std::string& what) const {
  const std::string expected = "expected a list of " + std::to_string(size) + " " + what;
  if (!IsList()) Fail(expected + ", got " + Describe());
  if (node_.size() != size) Fail(expected + ", got " + Describe());
  return AsList();
}

Eigen::Vector2d YamlValue::AsVector2() const {
  const auto items = AsList(2, "numbers");
  return Eigen::Vector2d(items[0].AsNumber(), items[1].AsNumber());
}

Eigen::MatrixXd YamlValue::AsMatrix(int rows, int cols) const {
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  const auto row_items =
      AsList(static_cast<std::size_t>(rows), "rows (a " + shape + " matrix is a list of rows)");
  Eigen::MatrixXd matrix(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const auto row = row_items[static_cast<std::size_t>(r)].AsList(
        static_cast<std::size_t>(cols), "numbers (a row of a " + shape + " matrix)");
    for (int c = 0; c < cols; ++c) matrix(r, c) = row[static_cast<std::size_t>(c)].AsNumber();
  }
  return matrix;
}

// ---------------------------------------------------------------------------------------------

YamlMap::YamlMap(const YamlValue& value, std::vector<std::string> allowed)
    : YamlMap(value, std::move(allowed), false) {}

YamlMap YamlMap::AnyKeys(const YamlValue& value) {
  return YamlMap(value, {}, true);
}

YamlMap::YamlMap(const YamlValue& value, std::vector<std::string> allowed, bool any_keys)
    : self_(value), allowed_(std::move(allowed)), any_keys_(any_keys) {
  if (!self_.IsMap()) {
    self_.Fail(any_keys_
                   ? "expected a map, got " + self_.Describe()
                   : "expected a map with keys " + AllowedList() + ", got " + self_.Describe());
  }
  // Iterating the map is the only way to see duplicates: yaml-cpp keeps both pairs and
  // operator[] would silently return the first.
  for (auto it = self_.Raw().begin(); it != self_.Raw().end(); ++it) {
    const YAML::Node key_node = it->first;
    const YAML::Mark key_mark = key_node.Mark().is_null() ? self_.Raw().Mark() : key_node.Mark();
    const YamlValue key_value(key_node, self_.File(), self_.Path(), key_mark);
    if (!key_node.IsScalar()) key_value.Fail("expected a string key, got " + key_value.Describe());
    const std::string key = key_node.Scalar();
    const YamlValue member = self_.Member(key, it->second, key_mark);
    if (key == "<<" && key_node.Tag() == "?") {  // a quoted "<<" is an ordinary key
      throw ScenarioError(LocationOf(self_.File(), key_mark), member.Path(),
                          "YAML merge keys ('<<') are not supported: write the keys out in full");
    }
    if (const Entry* first = Find(key)) {
      const SourceLocation where = LocationOf(self_.File(), first->key_mark);
      throw ScenarioError(
          LocationOf(self_.File(), key_mark), member.Path(),
          "duplicate key " + Quote(key) +
              (where.line > 0 ? " (first given at line " + std::to_string(where.line) + ")" : ""));
    }
    if (!any_keys_ && std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
      throw ScenarioError(LocationOf(self_.File(), key_mark), member.Path(),
                          "unknown key " + Quote(key) + " (allowed keys: " + AllowedList() + ")");
    }
    entries_.push_back(Entry{key, member, key_mark, false});
  }
}

std::string YamlMap::AllowedList() const {
  return Join(allowed_);
}

YamlMap::Entry* YamlMap::Find(std::string_view key) {
  for (auto& entry : entries_) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

const YamlMap::Entry* YamlMap::Find(std::string_view key) const {
  for (const auto& entry : entries_) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

bool YamlMap::Has(std::string_view key) const {
  return Find(key) != nullptr;
}

YamlValue YamlMap::Required(std::string_view key) {
  if (auto value = Optional(key)) return *value;
  self_.Fail("missing required key " + Quote(key));
}

std::optional<YamlValue> YamlMap::Optional(std::string_view key) {
  if (!any_keys_ && std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
    // A reader bug, not bad input: every key read must be declared.
    throw std::logic_error("YamlMap: key '" + std::string(key) + "' read but not declared");
  }
  Entry* entry = Find(key);
  if (entry == nullptr) return std::nullopt;
  entry->consumed = true;
  return entry->value;
}

void YamlMap::Restrict(std::vector<std::string> allowed, const std::string& context) {
  allowed_ = std::move(allowed);
  any_keys_ = false;
  for (const auto& entry : entries_) {
    if (std::find(allowed_.begin(), allowed_.end(), entry.key) == allowed_.end()) {
      throw ScenarioError(LocationOf(self_.File(), entry.key_mark), entry.value.Path(),
                          "unknown key " + Quote(entry.key) + " " + context +
                              " (allowed keys: " + AllowedList() + ")");
    }
  }
}

std::vector<std::pair<std::string, YamlValue>> YamlMap::Entries() {
  std::vector<std::pair<std::string, YamlValue>> out;
  out.reserve(entries_.size());
  for (auto& entry : entries_) {
    entry.consumed = true;
    out.emplace_back(entry.key, entry.value);
  }
  return out;
}

void YamlMap::Finish() const {
  for (const auto& entry : entries_) {
    if (!entry.consumed) {
      throw ScenarioError(
          LocationOf(self_.File(), entry.key_mark), entry.value.Path(),
          "unknown key " + Quote(entry.key) + " (allowed keys: " + AllowedList() + ")");
    }
  }
}

// ---------------------------------------------------------------------------------------------

YamlValue ParseYamlDocument(const std::string& text, const std::string& file) {
  YAML::Node document;
  try {
    const DocumentScan scan = ScanDocuments(text);
    if (scan.stuck_at) {
      throw ScenarioError(LocationOf(file, *scan.stuck_at), "",
                          "YAML syntax error: no YAML node can start here");
    }
    if (scan.count == 0) {
      throw ScenarioError(SourceLocation{file, 0, 0}, "", "the document is empty");
    }
    if (scan.count > 1) {
      throw ScenarioError(LocationOf(file, scan.second_root), "",
                          "expected one YAML document, found " + std::to_string(scan.count));
    }
    document = YAML::Load(text);
  } catch (const YAML::Exception& e) {  // ParserException and its kin all carry a mark
    throw ScenarioError(LocationOf(file, e.mark), "", "YAML syntax error: " + e.msg);
  }
  return YamlValue(document, file, "", document.Mark());
}

}  // namespace trackcover::sim
