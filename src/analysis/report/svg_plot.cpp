#include "src/analysis/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace shadelab::report {

namespace {

// A colour-blind-safe palette (Okabe-Ito order).
const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                          "#E69F00", "#56B4E9", "#000000", "#F0E442"};

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool usable(double v, bool log) {
  return std::isfinite(v) && (!log || v > 0.0);
}

bool hasXBars(const Series& s) {
  return s.xLow.size() == s.x.size() && s.xHigh.size() == s.x.size() && !s.x.empty();
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
};

Range dataRange(const Plot& plot, bool xAxis) {
  const Axis& axis = xAxis ? plot.x : plot.y;
  Range r;
  if (axis.min < axis.max) return {axis.min, axis.max};
  for (const Series& s : plot.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!usable(s.x[i], plot.x.log) || !usable(s.y[i], plot.y.log)) continue;
      const double v = xAxis ? s.x[i] : s.y[i];
      r.lo = std::min(r.lo, v);
      r.hi = std::max(r.hi, v);
      if (xAxis && hasXBars(s)) {
        for (double b : {s.xLow[i], s.xHigh[i]}) {
          if (!usable(b, plot.x.log)) continue;
          r.lo = std::min(r.lo, b);
          r.hi = std::max(r.hi, b);
        }
      }
    }
  }
  if (!(r.lo <= r.hi)) return axis.log ? Range{1.0, 10.0} : Range{0.0, 1.0};
  if (axis.log) {
    if (r.lo == r.hi) return {r.lo / 2.0, r.hi * 2.0};
    return {std::pow(10.0, std::floor(std::log10(r.lo))), std::pow(10.0, std::ceil(std::log10(r.hi)))};
  }
  if (r.lo == r.hi) return {r.lo - 1.0, r.hi + 1.0};
  const double margin = 0.05 * (r.hi - r.lo);
  return {r.lo - margin, r.hi + margin};
}

}  // namespace

std::string formatTick(double v) {
  char buf[32];
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a >= 1e-3 && a < 1e5)
    std::snprintf(buf, sizeof buf, "%g", v);
  else
    std::snprintf(buf, sizeof buf, "%.0e", v);
  return buf;
}

std::vector<double> niceTicks(double lo, double hi, bool log, int target) {
  std::vector<double> ticks;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  if (log) {
    if (lo <= 0.0) return ticks;
    const int d0 = int(std::floor(std::log10(lo))), d1 = int(std::ceil(std::log10(hi)));
    const bool fine = d1 - d0 <= 2;
    const int step = std::max(1, (d1 - d0) / std::max(1, target));
    for (int d = d0; d <= d1; d += step) {
      for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
      }
    }
    return ticks;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  // Ticks as integer multiples of the step (not accumulated), so 0.6 prints as 0.6.
  const long long k0 = (long long)std::ceil(lo / step - 1e-9), k1 = (long long)std::floor(hi / step + 1e-9);
  for (long long k = k0; k <= k1; ++k) {
    const double v = step >= 1.0 ? double(k) * step : double(k) / std::round(1.0 / step);
    ticks.push_back(v);
  }
  return ticks;
}

std::string renderSvg(const Plot& plot) {
  const double left = 72, right = 16, top = plot.title.empty() ? 16 : 36, bottom = 52;
  const double w = plot.width - left - right, h = plot.height - top - bottom;
  const Range rx = dataRange(plot, true), ry = dataRange(plot, false);
  auto map = [](double v, const Range& r, bool log) {
    return log ? (std::log10(v) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo))
               : (v - r.lo) / (r.hi - r.lo);
  };
  auto px = [&](double v) { return left + w * map(v, rx, plot.x.log); };
  auto py = [&](double v) { return top + h * (1.0 - map(v, ry, plot.y.log)); };

  std::ostringstream s;
  s.precision(6);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\"" << plot.height
    << "\" viewBox=\"0 0 " << plot.width << " " << plot.height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!plot.title.empty())
    s << "<text x=\"" << plot.width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">"
      << escapeXml(plot.title) << "</text>\n";
  // Grid and ticks.
  for (double t : niceTicks(rx.lo, rx.hi, plot.x.log)) {
    const double x = px(t);
    s << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << top + h
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << x << "\" y=\"" << top + h + 16 << "\" text-anchor=\"middle\">"
      << formatTick(t) << "</text>\n";
  }
  for (double t : niceTicks(ry.lo, ry.hi, plot.y.log)) {
    const double y = py(t);
    s << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << left + w << "\" y2=\"" << y
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
      << formatTick(t) << "</text>\n";
  }
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"none\" stroke=\"#333\"/>\n";
  s << "<text x=\"" << left + w / 2 << "\" y=\"" << plot.height - 12 << "\" text-anchor=\"middle\">"
    << escapeXml(plot.x.label) << "</text>\n";
  s << "<text transform=\"translate(16," << top + h / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << escapeXml(plot.y.label) << "</text>\n";

  int skipped = 0;
  for (std::size_t si = 0; si < plot.series.size(); ++si) {
    const Series& ser = plot.series[si];
    const std::string color = ser.color.empty() ? kPalette[si % 8] : ser.color;
    std::ostringstream path;
    path.precision(6);
    const std::size_t n = std::min(ser.x.size(), ser.y.size());
    bool pen = false;
    s << "<g class=\"series\" data-name=\"" << escapeXml(ser.name) << "\">\n";
    for (std::size_t i = 0; i < n; ++i) {
      if (!usable(ser.x[i], plot.x.log) || !usable(ser.y[i], plot.y.log)) {
        ++skipped;
        pen = false;
        continue;
      }
      const double x = px(ser.x[i]), y = py(ser.y[i]);
      if (hasXBars(ser) && usable(ser.xLow[i], plot.x.log) && usable(ser.xHigh[i], plot.x.log)) {
        const double x0 = px(ser.xLow[i]), x1 = px(ser.xHigh[i]);
        s << "<path class=\"error-bar\" d=\"M" << x0 << " " << y << " L" << x1 << " " << y << " M" << x0
          << " " << y - 3 << " L" << x0 << " " << y + 3 << " M" << x1 << " " << y - 3 << " L" << x1 << " "
          << y + 3 << "\" stroke=\"" << color << "\" stroke-width=\"1\" fill=\"none\"/>\n";
      }
      path << (pen ? " L" : " M") << x << " " << y;
      pen = true;
      if (ser.markers)
        s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"3\" fill=\"" << color << "\"/>\n";
    }
    if (ser.lines && !path.str().empty())
      s << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.5\""
        << (ser.dashed ? " stroke-dasharray=\"5,4\"" : "") << "/>\n";
    s << "</g>\n";
    // Legend entry.
    const double ly = top + 8 + 16 * double(si);
    const double lx = plot.legendLeft ? left + 10 : left + w - plot.legendWidth;
    s << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 20 << "\" y2=\"" << ly
      << "\" stroke=\"" << color << "\" stroke-width=\"2\"" << (ser.dashed ? " stroke-dasharray=\"5,4\"" : "")
      << "/>\n<text x=\"" << lx + 25 << "\" y=\"" << ly + 4 << "\">" << escapeXml(ser.name) << "</text>\n";
  }
  if (skipped) s << "<!-- " << skipped << " points outside the axes' domain were skipped -->\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace shadelab::report
