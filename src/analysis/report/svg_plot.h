// Plots as standalone SVG text for the reports: line and scatter series on linear or log axes,
// with ticks, labels, a legend, horizontal error bars, and optional highlighted points (a Pareto
// front).
//
// What this does not do: bar charts, text layout beyond one line per label, interactivity (the
// report's HTML adds that around the SVG).
#pragma once

#include <string>
#include <vector>

namespace shadelab::report {

struct Series {
  std::string name;
  std::vector<double> x, y;
  // Optional horizontal error bars: point i spans [xLow[i], xHigh[i]] (e.g. the min and max of
  // repeated timings). Used only when both have the size of x; they widen the x range.
  std::vector<double> xLow, xHigh;
  bool lines = true;    // connect points in order
  bool markers = true;  // draw a dot at each point
  bool dashed = false;  // e.g. an analytic curve
  std::string color;    // "" = the palette's next colour
};

struct Axis {
  std::string label;
  bool log = false;
  // Range; when min >= max the range is taken from the data (with a margin).
  double min = 0.0, max = 0.0;
};

struct Plot {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  int width = 640, height = 400;
  // The legend: one line per series in the top-right corner (top-left when legendLeft), with
  // room for legendWidth pixels of line sample and name; choose the corner the data leave free.
  int legendWidth = 150;
  bool legendLeft = false;
};

// The SVG document. Points with non-finite coordinates, or non-positive ones on a log axis,
// are skipped (and counted in a comment in the output).
std::string renderSvg(const Plot& plot);

// "Nice" tick positions covering [lo, hi]: 1-2-5 steps on linear axes, decades (and 2, 5 when
// the range is short) on log axes.
std::vector<double> niceTicks(double lo, double hi, bool log, int target = 6);

// Short tick label: 0.001, 1e-05, 250, 1.5e+06.
std::string formatTick(double v);

}  // namespace shadelab::report
