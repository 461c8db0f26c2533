#pragma once
// Fixed-point text for the report tables (markdown), shared by the report's writers.
#include <cstdio>
#include <string>

namespace trackcover::eval {

inline std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace trackcover::eval
