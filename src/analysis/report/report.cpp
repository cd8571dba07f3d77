#include "src/analysis/report/report.h"

#include <chrono>
#include <filesystem>

#include "src/analysis/report/report_html.h"
#include "src/analysis/report/report_markdown.h"
#include "src/core/util/error.h"

namespace shadelab::report {

namespace fs = std::filesystem;

ReportSummary writeReport(const std::vector<std::string>& scenes, const std::string& dir,
                          const ReportOptions& options, const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const ReportPlan plan = planReport(scenes, options);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "-o", "cannot create the output folder: " + ec.message());
  ReportSummary summary = buildReport(plan, dir, progress);
  writeHtmlPages(summary, dir);
  writeMarkdown(summary, dir);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace shadelab::report
