#pragma once
// Typed, validated, string-settable planner parameters: each planner declares its parameters
// once (name, type, default, range, doc); scenario files and --param set them by name.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

enum class ParamType { kDouble, kInt, kBool, kChoice };

// A bound of a numeric parameter: a plain number is inclusive (>= min, <= max); Exclusive(0.0)
// says > 0, for a value that must be positive (a weight, a tolerance).
struct ParamBound {
  ParamBound(double bound, bool is_exclusive = false)  // NOLINT: implicit from a number
      : value(bound), exclusive(is_exclusive) {}
  double value;
  bool exclusive;
};
inline ParamBound Exclusive(double bound) {
  return ParamBound(bound, true);
}

struct ParamDecl {
  std::string name;
  ParamType type = ParamType::kDouble;
  std::string default_value;
  std::optional<ParamBound> min;  // numeric types only
  std::optional<ParamBound> max;
  std::vector<std::string> choices;  // kChoice only
  std::string doc;
};

// Validated values, every declared parameter present (defaults filled in).
class ParamValues {
 public:
  double Double(const std::string& name) const;
  int Int(const std::string& name) const;
  bool Bool(const std::string& name) const;
  const std::string& Choice(const std::string& name) const;
  const std::map<std::string, std::string>& All() const { return values_; }
  void Set(const std::string& name, std::string value) { values_[name] = std::move(value); }

 private:
  const std::string& Raw(const std::string& name) const;
  std::map<std::string, std::string> values_;
};

// Checks `given` against `decls`: unknown names, unparsable values and out-of-range values
// throw sim::ScenarioError at the parameter's location, listing what is accepted.
ParamValues ValidateParams(const std::string& planner, const std::vector<ParamDecl>& decls,
                           const std::vector<sim::PlannerParam>& given);

std::string ToString(ParamType type);
// The shortest text that reads back as `x` ("1e-09", "0.5", "1000000"), for messages.
std::string ShortestText(double x);

// Where parameter `name` was set (the file's line, or the command line), else the planner's.
sim::SourceLocation ParamLocation(const sim::Scenario& scenario, const std::string& name);

}  // namespace trackcover::planners
