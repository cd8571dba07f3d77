#include "src/analysis/report/report_text.h"

#include <cmath>
#include <cstdio>

namespace shadelab::report {

std::string num(double v, const char* f) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string figureNum(double v) {
  return std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e9 ? num(v, "%.0f") : num(v);
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

}  // namespace shadelab::report
