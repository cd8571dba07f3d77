#include "src/analysis/report/report.h"

#include <chrono>

#include "src/analysis/report/report_folder.h"
#include "src/analysis/report/report_html.h"
#include "src/analysis/report/report_markdown.h"

namespace shadelab::report {

ReportSummary writeReport(const std::vector<std::string>& scenes, const std::string& dir,
                          const ReportOptions& options,
                          const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  // Everything that can be refused is refused here, before any output.
  checkReportDestination(dir);
  const ReportPlan plan = planReport(scenes, options);
  // Then the whole report into a folder beside DIR, which takes DIR's place once complete.
  StagedFolder folder(dir);
  ReportSummary summary = buildReport(plan, folder.path(), progress);
  writeHtmlPages(summary, folder.path());
  writeMarkdown(summary, folder.path());
  folder.commit();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace shadelab::report
