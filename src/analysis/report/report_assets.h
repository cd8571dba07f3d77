// The report pages' style and script. They live as files, assets/report.css and
// assets/report.js, and are embedded at build time (assets/embed_assets.cmake writes them into
// a generated header), so each page carries them inline and works opened from file:// with no
// other file.
#pragma once

#include <string_view>

namespace shadelab::report {

std::string_view reportCss();     // assets/report.css: every page's <style>
std::string_view reportScript();  // assets/report.js: a scene page's <script>, after its data
                                  // (W, H, IMAGES; report_html.cpp)

}  // namespace shadelab::report
