#include "src/analysis/suite/junit.h"

#include <cstdio>

namespace shadelab::suite {

std::string xmlEscape(const std::string& text) {
  std::string s;
  for (char c : text) {
    switch (c) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      case '\'': s += "&apos;"; break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        if ((unsigned char)c >= 0x20 || c == '\t' || c == '\n' || c == '\r') s += c;
    }
  }
  return s;
}

std::string junitXml(const std::vector<CaseRecord>& records) {
  int failures = 0, skipped = 0;
  double seconds = 0;
  for (const CaseRecord& r : records) {
    failures += isRegression(r.status);
    skipped += r.status == Status::Skip;
    seconds += r.seconds;
  }
  char buffer[256];
  std::snprintf(
      buffer, sizeof buffer,
      "<testsuites tests=\"%zu\" failures=\"%d\" errors=\"0\" skipped=\"%d\">\n"
      "  <testsuite name=\"shadelab-suite\" tests=\"%zu\" failures=\"%d\" errors=\"0\" skipped=\"%d\" "
      "time=\"%.2f\">\n",
      records.size(), failures, skipped, records.size(), failures, skipped, seconds);
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += buffer;
  for (const CaseRecord& r : records) {
    const std::size_t dot = r.name.rfind('.');
    const std::string classname = dot == std::string::npos ? "shadelab-suite" : r.name.substr(0, dot);
    const std::string name = dot == std::string::npos ? r.name : r.name.substr(dot + 1);
    std::snprintf(buffer, sizeof buffer, "%.2f", r.seconds);
    s += "    <testcase classname=\"" + xmlEscape(classname) + "\" name=\"" + xmlEscape(name) + "\" time=\"" +
         buffer + "\"";
    const std::string status = statusName(r.status);
    if (isRegression(r.status)) {
      s += ">\n      <failure type=\"" + status + "\" message=\"" + xmlEscape(status + ": " + r.message) +
           "\">" + xmlEscape(r.details) + "</failure>\n    </testcase>\n";
    } else if (r.status == Status::Skip) {
      s += ">\n      <skipped message=\"" + xmlEscape(r.message) + "\"/>\n    </testcase>\n";
    } else if (r.status == Status::ExpectedFail || r.status == Status::Flake) {
      s += ">\n      <system-out>" + xmlEscape(status + " (" + statusName(r.first) + "): " + r.message) +
           "</system-out>\n    </testcase>\n";
    } else {
      s += "/>\n";
    }
  }
  s += "  </testsuite>\n</testsuites>\n";
  return s;
}

}  // namespace shadelab::suite
