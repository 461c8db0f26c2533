#pragma once
// A strict reader over yaml-cpp: every value knows its file, key path and mark, so each
// ScenarioError can say where the offending node is and what was expected instead.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::sim {

class YamlMap;

// Shortest text that reads back to the same double, for messages ("0.1", not "0.10000000001").
std::string DescribeNumber(double value);

// The angle forms accepted in strings: "pi", "-pi/3", "2pi/3", "2*pi/3", "-0.5pi", "30deg",
// "-60 deg". Evaluated in that order of operations so "-pi/3" is exactly -M_PI / 3.
std::optional<double> ParseAngleExpression(std::string_view text);
inline constexpr const char* kAngleForms =
    "a number in radians or a string like pi, -pi/3, 2pi/3, 2*pi/3, -0.5pi, 30deg, -60 deg";

// One node with its provenance. Cheap to copy (yaml-cpp nodes are shared handles).
class YamlValue {
 public:
  // `mark` overrides the node's own mark; used for null values, whose mark yaml-cpp puts on the
  // next token rather than on the key that introduced them.
  YamlValue(YAML::Node node, std::string file, std::string path, YAML::Mark mark);

  const std::string& Path() const { return path_; }
  const std::string& File() const { return file_; }
  SourceLocation Where() const;
  [[noreturn]] void Fail(const std::string& message) const;
  // What the node is, for "expected X, got Y": "the string 'abc'", "a list of 3 items", ...
  std::string Describe() const;

  bool IsNull() const { return !node_.IsDefined() || node_.IsNull(); }
  bool IsMap() const { return node_.IsMap(); }
  bool IsList() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  const YAML::Node& Raw() const { return node_; }

  std::string AsString() const;      // any non-null scalar, quoted or plain
  std::string AsScalarText() const;  // same, but says "a scalar" in errors
  double AsNumber() const;           // a plain YAML int or float, finite
  double AsAngle() const;            // a number (radians) or an angle expression string
  std::uint64_t AsUnsigned() const;  // a plain non-negative integer literal
  std::vector<YamlValue> AsList() const;
  // Exactly `size` items; `what` names them in the error ("[x, y] positions").
  std::vector<YamlValue> AsList(std::size_t size, const std::string& what) const;
  Eigen::Vector2d AsVector2() const;
  // `rows` lists of `cols` numbers each.
  Eigen::MatrixXd AsMatrix(int rows, int cols) const;

  // A child value with path "path[index]" or "path.key".
  YamlValue Item(std::size_t index, const YAML::Node& node) const;
  YamlValue Member(const std::string& key, const YAML::Node& node, const YAML::Mark& mark) const;

 private:
  bool IsQuoted() const { return node_.Tag() == "!"; }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Mark mark_;
};

// A map whose keys are all known up front: construction rejects duplicate and unknown keys
// (listing the allowed ones), Required/Optional consume keys, Finish checks that every key
// present was read, so no value is ever silently ignored.
class YamlMap {
 public:
  YamlMap(const YamlValue& value, std::vector<std::string> allowed);
  // Any scalar keys (free-form maps such as planner params); duplicates are still rejected.
  // Also the first stage of a variant map: read its discriminator, then Restrict.
  static YamlMap AnyKeys(const YamlValue& value);

  const YamlValue& Self() const { return self_; }
  bool Has(std::string_view key) const;
  YamlValue Required(std::string_view key);
  std::optional<YamlValue> Optional(std::string_view key);
  // Narrows the allowed keys once a discriminator is read (e.g. `model: lti`); `context` names
  // it in the error ("for model: lti").
  void Restrict(std::vector<std::string> allowed, const std::string& context);
  // All entries in document order (consumes them).
  std::vector<std::pair<std::string, YamlValue>> Entries();
  void Finish() const;

 private:
  struct Entry {
    std::string key;
    YamlValue value;
    YAML::Mark key_mark;
    bool consumed = false;
  };
  YamlMap(const YamlValue& value, std::vector<std::string> allowed, bool any_keys);
  std::string AllowedList() const;
  Entry* Find(std::string_view key);
  const Entry* Find(std::string_view key) const;

  YamlValue self_;
  std::vector<std::string> allowed_;
  bool any_keys_ = false;
  std::vector<Entry> entries_;
};

// Parses a whole text into its single document; syntax errors become ScenarioError.
YamlValue ParseYamlDocument(const std::string& text, const std::string& file);

}  // namespace trackcover::sim
