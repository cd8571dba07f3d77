#include "src/analysis/suite/suite_html.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "src/analysis/suite/junit.h"

namespace shadelab::suite {

namespace {

constexpr const char* kStyle = R"(body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}
tr.regression td{background:#fdd}tr.flake td{background:#ffd}tr.expected td{background:#eee}
section{border-top:1px solid #ccc;margin-top:1.5em}figure{display:inline-block;margin:0 1em 0 0}
figure img{image-rendering:pixelated;min-width:128px;border:1px solid #888}pre{background:#f6f6f6;padding:.5em;white-space:pre-wrap}
)";

std::string rowClass(Status s) {
  if (isRegression(s)) return "regression";
  if (s == Status::Flake) return "flake";
  if (s == Status::ExpectedFail) return "expected";
  return "ok";
}

std::string figure(const std::string& file, const std::string& caption) {
  if (file.empty()) return "";
  return "<figure><img src=\"" + xmlEscape(file) + "\" alt=\"" + xmlEscape(caption) + "\"><figcaption>" +
         xmlEscape(caption) + "</figcaption></figure>";
}

}  // namespace

int reportRank(Status s) {
  switch (s) {
    case Status::Fail:
    case Status::Crash:
    case Status::Timeout:
    case Status::Missing: return 0;
    case Status::UnexpectedPass: return 1;
    case Status::Flake: return 2;
    case Status::ExpectedFail: return 3;
    case Status::Skip: return 4;
    case Status::Pass: return 5;
  }
  return 6;
}

std::string suiteHtml(const std::vector<CaseRecord>& recordsIn) {
  std::vector<CaseRecord> records = recordsIn;
  std::stable_sort(records.begin(), records.end(), [](const CaseRecord& a, const CaseRecord& b) {
    const int ra = reportRank(a.status), rb = reportRank(b.status);
    return ra != rb ? ra < rb : a.index < b.index;
  });
  std::map<int, std::pair<Status, int>> counts;  // by rank, then status order
  for (const CaseRecord& r : records) {
    auto& c = counts[reportRank(r.status) * 16 + int(r.status)];
    c.first = r.status;
    ++c.second;
  }
  int regressions = 0;
  for (const CaseRecord& r : records) regressions += isRegression(r.status);

  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab suite: " +
                  std::to_string(regressions) + " regression(s) in " + std::to_string(records.size()) +
                  " cases</title>\n<style>" + kStyle + "</style></head><body>\n";
  h += "<h1>shadelab suite results</h1>\n<p>" + std::to_string(records.size()) + " cases, " +
       std::to_string(regressions) + " regression(s).</p>\n";
  h += "<table id=\"counts\"><thead><tr><th>status</th><th>cases</th></tr></thead><tbody>\n";
  for (const auto& [rank, c] : counts)
    h += "<tr data-status=\"" + std::string(statusName(c.first)) + "\"><td>" + statusName(c.first) +
         "</td><td class=\"count\">" + std::to_string(c.second) + "</td></tr>\n";
  h += "</tbody></table>\n";
  h += "<table id=\"results\"><thead><tr><th>case</th><th>status</th><th>violating "
       "pixels</th><th>diagnosis</th>"
       "<th>result</th></tr></thead><tbody>\n";
  for (const CaseRecord& r : records) {
    // Every case but a pass or a skip has its section below.
    const std::string name = xmlEscape(r.name);
    const std::string nameCell = r.status != Status::Pass && r.status != Status::Skip
                                     ? "<a href=\"#case-" + name + "\">" + name + "</a>"
                                     : name;
    char share[32] = "";
    if (!r.diagnosis.empty()) std::snprintf(share, sizeof share, " (%.0f%%)", 100.0 * r.diagnosisShare);
    h += "<tr class=\"" + rowClass(r.status) + "\" data-status=\"" + statusName(r.status) + "\"><td>" +
         nameCell + "</td><td>" + statusName(r.status) + "</td><td>" +
         (r.violating >= 0 ? std::to_string(r.violating) : "") + "</td><td>" +
         xmlEscape(r.diagnosis.empty() ? r.diagnosisStatus : r.diagnosis) + share + "</td><td>" +
         xmlEscape(r.message) + "</td></tr>\n";
  }
  h += "</tbody></table>\n";
  for (const CaseRecord& r : records) {
    if (r.status == Status::Pass || r.status == Status::Skip) continue;
    const std::string name = xmlEscape(r.name);
    h += "<section id=\"case-" + name + "\" data-status=\"" + statusName(r.status) + "\"><h2>" + name + ": " +
         statusName(r.status) + "</h2>\n<p>" + xmlEscape(r.scene) + ", " + std::to_string(r.width) + "x" +
         std::to_string(r.height) + ", " + xmlEscape(r.method) + ". " + xmlEscape(r.message) + "</p>\n<div>" +
         figure(r.image, "the renderer's image") + figure(r.heatmap, "violations of the GL envelope") +
         figure(r.truth, "ground truth (shadelab's rasterizer)") + "</div>\n";
    if (!r.details.empty()) h += "<pre>" + xmlEscape(r.details) + "</pre>\n";
    h += "</section>\n";
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace shadelab::suite
