// Text helpers shared by the report's writers (report_html.cpp, report_markdown.cpp): how a
// number is printed and how text is escaped for HTML. Presentation only.
#pragma once

#include <string>

namespace shadelab::report {

// printf-formatted; an infinity prints as "inf" / "-inf" (a PSNR of identical images).
std::string num(double v, const char* format = "%.5f");
// Counts print as whole numbers, measures with five decimals.
std::string figureNum(double v);
// <, >, & and " as entities.
std::string htmlEscape(const std::string& s);

}  // namespace shadelab::report
