#include "src/analysis/report/report_assets.h"

#include "report_assets_data.h"  // generated from assets/ (src/analysis/CMakeLists.txt)

namespace shadelab::report {

std::string_view reportCss() {
  return assets::kReportCss;
}
std::string_view reportScript() {
  return assets::kReportScript;
}

}  // namespace shadelab::report
