#include "src/analysis/report/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab::report {
namespace {

TEST(SvgPlot, LinearTicksAreNiceAndCoverTheRange) {
  EXPECT_EQ(niceTicks(0.0, 1.0, false, 5), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  const auto t = niceTicks(-3.0, 17.0, false, 4);
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.front(), -3.0);
  EXPECT_LE(t.back(), 17.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 5.0);
}

TEST(SvgPlot, LogTicksAreDecades) {
  EXPECT_EQ(niceTicks(1e-4, 1.0, true), (std::vector<double>{1e-4, 1e-3, 1e-2, 1e-1, 1.0}));
  EXPECT_EQ(niceTicks(1.0, 10.0, true), (std::vector<double>{1, 2, 5, 10}));
  EXPECT_TRUE(niceTicks(0.0, 1.0, true).empty());  // log of a non-positive bound
}

TEST(SvgPlot, RendersEverySeriesAndSkipsUnplottablePoints) {
  Plot p;
  p.title = "error <vs> N";
  p.x = {"segments", true, 0.0, 0.0};
  p.y = {"RMS", true, 0.0, 0.0};
  p.series.push_back({"gouraud", {4, 8, 16}, {0.1, 0.03, 0.008}, {}, {}, true, true, false, ""});
  p.series.push_back({"bound", {4, 8, 16, 32}, {0.2, 0.05, -1.0, NAN}, {}, {}, true, false, true, ""});
  const std::string svg = renderSvg(p);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("error &lt;vs&gt; N"), std::string::npos);  // escaped
  EXPECT_NE(svg.find("data-name=\"gouraud\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find("2 points outside"), std::string::npos);
  // Three markers for gouraud, none for the dashed bound.
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    ++circles;
  EXPECT_EQ(circles, 3u);
}

// Error bars span [xLow, xHigh] at the point's height, with end caps, and widen the x range so
// a bar is never cut off by the frame.
TEST(SvgPlot, HorizontalErrorBarsSpanTheirRange) {
  Plot p;
  p.x = {"ms", false, 0.0, 0.0};
  p.y = {"RMS", false, 0.0, 0.0};
  p.series.push_back({"timed", {2.0, 4.0}, {1.0, 2.0}, {1.0, 3.5}, {3.0, 9.0}, false, true, false, ""});
  p.series.push_back({"plain", {3.0}, {1.5}, {}, {}, false, true, false, ""});
  const std::string svg = renderSvg(p);
  std::size_t bars = 0;
  for (std::size_t at = svg.find("class=\"error-bar\""); at != std::string::npos;
       at = svg.find("class=\"error-bar\"", at + 1))
    ++bars;
  EXPECT_EQ(bars, 2u);  // the plain series has none
  // The frame runs from x = 72 to width - 16 = 624; the widest bar ends at the range's top (9
  // plus the 5 % margin), so inside the frame, and its start (1) after the frame's left.
  const std::size_t first = svg.find("class=\"error-bar\" d=\"M");
  ASSERT_NE(first, std::string::npos);
  const double x0 = std::stod(svg.substr(first + std::string("class=\"error-bar\" d=\"M").size()));
  EXPECT_GT(x0, 72.0);
  EXPECT_LT(x0, 624.0);
}

TEST(SvgPlot, TickLabelsAreShort) {
  EXPECT_EQ(formatTick(0.0), "0");
  EXPECT_EQ(formatTick(0.25), "0.25");
  EXPECT_EQ(formatTick(1e-5), "1e-05");
  EXPECT_EQ(formatTick(2e6), "2e+06");
}

}  // namespace
}  // namespace shadelab::report
