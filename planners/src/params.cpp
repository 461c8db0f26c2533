#include "trackcover/planners/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace trackcover::planners {
namespace {

std::optional<double> ParseDouble(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> ParseInt(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::optional<bool> ParseBool(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  return std::nullopt;
}

bool BelowMin(const ParamDecl& decl, double x) {
  return decl.min && (decl.min->exclusive ? !(x > decl.min->value) : x < decl.min->value);
}

bool AboveMax(const ParamDecl& decl, double x) {
  return decl.max && (decl.max->exclusive ? !(x < decl.max->value) : x > decl.max->value);
}

std::string Describe(const ParamDecl& decl) {
  std::string text = decl.name + " (" + ToString(decl.type);
  if (decl.type == ParamType::kChoice) {
    text += ": one of";
    for (const std::string& c : decl.choices) text += " " + c;
  }
  if (decl.min) text += (decl.min->exclusive ? ", > " : ", >= ") + ShortestText(decl.min->value);
  if (decl.max) text += (decl.max->exclusive ? ", < " : ", <= ") + ShortestText(decl.max->value);
  return text + ", default " + decl.default_value + ")";
}

// Returns an error message, or empty when `value` is acceptable for `decl`.
std::string Check(const ParamDecl& decl, const std::string& value) {
  std::optional<double> numeric;
  switch (decl.type) {
    case ParamType::kDouble:
      numeric = ParseDouble(value);
      if (!numeric) return "expected a number, got '" + value + "'";
      break;
    case ParamType::kInt: {
      const auto i = ParseInt(value);
      if (!i) return "expected an integer, got '" + value + "'";
      numeric = static_cast<double>(*i);
      break;
    }
    case ParamType::kBool:
      if (!ParseBool(value)) return "expected true or false, got '" + value + "'";
      return "";
    case ParamType::kChoice:
      if (std::find(decl.choices.begin(), decl.choices.end(), value) == decl.choices.end()) {
        return "expected " + Describe(decl) + ", got '" + value + "'";
      }
      return "";
  }
  if (BelowMin(decl, *numeric) || AboveMax(decl, *numeric)) {
    return "expected " + Describe(decl) + ", got " + value;
  }
  return "";
}

}  // namespace

std::string ShortestText(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string ToString(ParamType type) {
  switch (type) {
    case ParamType::kDouble:
      return "number";
    case ParamType::kInt:
      return "integer";
    case ParamType::kBool:
      return "boolean";
    case ParamType::kChoice:
      return "choice";
  }
  return "unknown";
}

sim::SourceLocation ParamLocation(const sim::Scenario& scenario, const std::string& name) {
  for (const sim::PlannerParam& param : scenario.planner.params) {
    if (param.key == name) return param.where;
  }
  return scenario.planner.where;
}

const std::string& ParamValues::Raw(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("undeclared planner parameter " + name);
  return it->second;
}
double ParamValues::Double(const std::string& name) const {
  return *ParseDouble(Raw(name));
}
int ParamValues::Int(const std::string& name) const {
  return static_cast<int>(*ParseInt(Raw(name)));
}
bool ParamValues::Bool(const std::string& name) const {
  return *ParseBool(Raw(name));
}
const std::string& ParamValues::Choice(const std::string& name) const {
  return Raw(name);
}

ParamValues ValidateParams(const std::string& planner, const std::vector<ParamDecl>& decls,
                           const std::vector<sim::PlannerParam>& given) {
  ParamValues values;
  for (const ParamDecl& decl : decls) values.Set(decl.name, decl.default_value);
  for (const sim::PlannerParam& param : given) {
    const auto decl = std::find_if(decls.begin(), decls.end(),
                                   [&](const ParamDecl& d) { return d.name == param.key; });
    const std::string path = "planner.params." + param.key;
    if (decl == decls.end()) {
      std::string known;
      for (const ParamDecl& d : decls) known += "\n  " + Describe(d) + ": " + d.doc;
      if (known.empty()) known = " (none)";
      throw sim::ScenarioError(param.where, path,
                               "planner '" + planner + "' has no parameter '" + param.key +
                                   "'; its parameters are:" + known);
    }
    const std::string error = Check(*decl, param.value);
    if (!error.empty()) throw sim::ScenarioError(param.where, path, error);
    values.Set(param.key, param.value);
  }
  return values;
}

}  // namespace trackcover::planners
