#include "src/analysis/report/tradeoff.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "src/analysis/compare/flip.h"
#include "src/analysis/compare/idiff.h"
#include "src/analysis/generate/scenes.h"
#include "src/analysis/report/pareto.h"
#include "src/analysis/report/requests.h"
#include "src/analysis/report/svg_plot.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/scene/retessellate.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::report {

namespace {

using Clock = std::chrono::steady_clock;

struct Timing {
  double median = 0, min = 0, max = 0;
  int runs = 0;
};

// Runs `render` `repeat` times (at least once) and keeps the last output. The median is robust
// to the one slow run a shared machine adds; min and max are the spread the plots show.
template <typename F>
Timing timed(int repeat, F&& render, RenderOutput& out) {
  std::vector<double> seconds;
  for (int r = 0; r < std::max(1, repeat); ++r) {
    const auto t0 = Clock::now();
    out = render();
    seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  const double median = n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
  return {median, seconds.front(), seconds.back(), int(n)};
}

void setTiming(TradeoffPoint& p, const Timing& t) {
  p.seconds = t.median;
  p.secondsMin = t.min;
  p.secondsMax = t.max;
  p.repeats = t.runs;
}

bool declaresExactSurface(const Scene& scene) {
  for (const Mesh& m : scene.meshes)
    if (m.surface) return true;
  return false;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// The requests of the sweep, one function per kind, shared by validateTradeoff() and
// runTradeoff() so that what is validated is what is rendered.
render::Request baseRequest(const TradeoffOptions& o, render::Method method, int spp) {
  return quietRequest(method, o.viewport, spp, o.threads);
}

// The ground truth: the tracer on the exact surfaces.
render::Request referenceRequest(const TradeoffOptions& o) {
  render::Request r = baseRequest(o, render::Method::Trace, o.referenceSpp);
  r.trace.geometry = render::Geometry::Exact;
  return r;
}

// Untimed warm-up: the first render of a process also pays for thread-pool start-up.
render::Request warmUpRequest(const TradeoffOptions& o) {
  return baseRequest(o, render::Method::Gouraud, 1);
}

// "flat" | "gouraud" | "phong", perspective-correct (the rasterizer's default).
render::Request rasterRequest(const TradeoffOptions& o, const std::string& method, int spp) {
  return baseRequest(o, render::parseMethod(method, "--methods"), spp);
}

render::Request traceRequest(const TradeoffOptions& o, render::Geometry geometry, render::Precision precision,
                             int spp) {
  render::Request r = baseRequest(o, render::Method::Trace, spp);
  r.trace.geometry = geometry;
  r.trace.precision = precision;
  return r;
}

constexpr const char* kRasterMethods[] = {"flat", "gouraud", "phong"};
constexpr render::Precision kPrecisions[] = {render::Precision::Double, render::Precision::Float};

}  // namespace

const std::vector<std::string>& tradeoffMethods() {
  static const std::vector<std::string> m{"flat", "gouraud", "phong", "trace-mesh", "trace-exact"};
  return m;
}

std::string TradeoffPoint::label() const {
  const std::string tess = tessellation              ? std::to_string(tessellation)
                           : method == "trace-exact" ? "exact"
                                                     : "own";
  std::string s = method + "/" + tess + "/spp" + std::to_string(spp);
  if (method.rfind("trace", 0) == 0) s += "/" + precision;
  return s;
}

TradeoffGroup makeSphereGallery(const std::vector<int>& tessellations, const std::string& folder) {
  TradeoffGroup g;
  g.name = kSphereGallery;
  for (int n : tessellations) {
    if (n < 3)
      throw InputError("", "--tessellations",
                       "each segment count must be >= 3 (got " + std::to_string(n) + "); write e.g. 8,16,32");
    generate::SphereOptions so;
    so.segments = n;
    so.rings = std::max(2, n / 2);
    const nlohmann::json scene = generate::makeSphereScene(so, generate::CommonOptions{});
    const std::string path = folder + "/sphere-" + std::to_string(n) + ".gltf";
    writeTextFileAtomically(path, scene.dump());
    g.paths.push_back(path);
    g.tessellations.push_back(n);
  }
  return g;
}

void measureError(const Image& ref, const Image& test, TradeoffPoint& p) {
  SHADELAB_CHECK(!compare::incompatibility(ref, test).has_value());
  const compare::DiffStats s = compare::compareImages(ref, test, compare::Thresholds{});
  p.rms = s.rmsError;
  p.max = s.maxError;
  p.flipMean = compare::computeFlip(ref, test).mean;
}

void validateTradeoff(const TradeoffOptions& o, const std::string& sppOption,
                      const std::string& repeatOption) {
  for (const std::string& m : o.methods)
    if (std::find(tradeoffMethods().begin(), tradeoffMethods().end(), m) == tradeoffMethods().end())
      throw InputError("", "--methods",
                       "unknown method '" + m + "'; use flat, gouraud, phong, trace-mesh, trace-exact");
  if (o.repeat < 1 || o.repeat > 1000)
    throw InputError("", repeatOption, "must be 1 to 1000 timed runs (got " + std::to_string(o.repeat) + ")");
  for (int n : o.tessellations)
    if (n < 3)
      throw InputError("", "--tessellations",
                       "each segment count must be >= 3 (got " + std::to_string(n) + "); write e.g. 8,16,32");
  validateRequest(referenceRequest(o), "--reference-spp");
  validateRequest(warmUpRequest(o), sppOption);
  for (int spp : o.spps) {
    for (const char* m : kRasterMethods) validateRequest(rasterRequest(o, m, spp), sppOption);
    for (render::Geometry g : {render::Geometry::Mesh, render::Geometry::Exact})
      for (render::Precision p : kPrecisions) validateRequest(traceRequest(o, g, p, spp), sppOption);
  }
}

TradeoffResult runTradeoff(const TradeoffGroup& group, const TradeoffOptions& o,
                           const std::function<void(const std::string&)>& progress) {
  SHADELAB_CHECK(!group.paths.empty());
  SHADELAB_CHECK_EQ(group.paths.size(), group.tessellations.size());
  validateTradeoff(o);

  TradeoffResult result;
  result.group = group.name;
  result.viewport = o.viewport;
  result.referenceSpp = o.referenceSpp;
  const auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  LoadOptions lo;
  lo.viewport = o.viewport;
  if (group.name != kSphereGallery) lo.sceneStatePath = o.sceneStatePath;

  std::vector<Scene> scenes;
  for (const std::string& p : group.paths) scenes.push_back(loadScene(p, lo));
  std::vector<int> tessellations = group.tessellations;
  if (!group.retessellations.empty()) {
    SHADELAB_CHECK_EQ(scenes.size(), 1u);
    if (hasRetessellatableSurface(scenes.front())) {
      for (int n : group.retessellations) {
        RetessellationReport r;
        scenes.push_back(retessellate(scenes.front(), n, &r));
        tessellations.push_back(n);
        if (n == group.retessellations.front())
          for (const std::string& kept : r.kept) say("not re-tessellated: " + kept);
      }
      say("exact surfaces re-tessellated at " + std::to_string(group.retessellations.size()) +
          " segment counts");
    } else {
      say("no sphere, cylinder or torus surface declared: only the file's own tessellation");
    }
  }

  result.repeat = o.repeat;
  result.referenceExact = declaresExactSurface(scenes.front());
  RenderOutput reference;
  result.referenceSeconds =
      timed(
          1, [&] { return render::render(scenes.front(), referenceRequest(o)); }, reference)
          .median;
  say("reference: tracer " +
      std::string(result.referenceExact ? "exact" : "on the triangles (no exact surface)") + " spp " +
      std::to_string(o.referenceSpp) + " " + fmt("%.1f ms", result.referenceSeconds * 1e3));

  (void)render::render(scenes.front(), warmUpRequest(o));
  const auto has = [&](const char* m) {
    return std::find(o.methods.begin(), o.methods.end(), m) != o.methods.end();
  };
  const auto record = [&](TradeoffPoint p, const RenderOutput& out) {
    measureError(reference.color, out.color, p);
    say(p.label() + ": " + fmt("%.2f ms", p.seconds * 1e3) + fmt(" (%.2f", p.secondsMin * 1e3) +
        fmt("..%.2f)", p.secondsMax * 1e3) + fmt("  rms %.5f", p.rms));
    result.points.push_back(p);
  };

  for (std::size_t i = 0; i < scenes.size(); ++i) {
    for (int spp : o.spps) {
      for (const char* m : kRasterMethods) {
        if (!has(m)) continue;
        const render::Request request = rasterRequest(o, m, spp);
        TradeoffPoint p;
        p.method = m;
        p.tessellation = tessellations[i];
        p.spp = spp;
        p.precision = "float";
        RenderOutput out;
        setTiming(p, timed(
                         o.repeat, [&] { return render::render(scenes[i], request); }, out));
        record(p, out);
      }
      const auto trace = [&](const char* m, render::Geometry geometry, int tess) {
        for (render::Precision prec : kPrecisions) {
          const render::Request request = traceRequest(o, geometry, prec, spp);
          TradeoffPoint p;
          p.method = m;
          p.tessellation = tess;
          p.spp = spp;
          p.precision = prec == render::Precision::Double ? "double" : "float";
          RenderOutput out;
          setTiming(p, timed(
                           o.repeat, [&] { return render::render(scenes[i], request); }, out));
          record(p, out);
        }
      };
      if (has("trace-mesh")) trace("trace-mesh", render::Geometry::Mesh, tessellations[i]);
      // Without an exact surface the exact trace is the mesh trace again: no row for it.
      if (has("trace-exact") && i == 0 && result.referenceExact)
        trace("trace-exact", render::Geometry::Exact, 0);
    }
  }

  std::vector<CostError> ce;
  for (const TradeoffPoint& p : result.points) ce.push_back({p.seconds, p.rms});
  result.front = paretoFront(ce);
  return result;
}

std::string formatTradeoffTable(const TradeoffResult& r) {
  std::string s = "scene " + r.group + "  " + std::to_string(r.viewport.width) + "x" +
                  std::to_string(r.viewport.height) + "  reference: tracer " +
                  (r.referenceExact ? "exact" : "on the triangles (no exact surface declared)") + " spp " +
                  std::to_string(r.referenceSpp) + fmt(" (%.1f ms)\n", r.referenceSeconds * 1e3);
  s += "  times: median of " + std::to_string(r.repeat) + (r.repeat == 1 ? " run" : " runs") +
       " per choice, range min..max; errors within 0.1 % are ties on the front\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-12s %5s %4s %-6s %10s %19s %10s %10s %10s\n", "method", "tess", "spp",
                "prec", "ms", "range ms", "rms", "max", "flip");
  s += line;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const TradeoffPoint& p = r.points[i];
    const bool front = std::find(r.front.begin(), r.front.end(), i) != r.front.end();
    char range[32];
    std::snprintf(range, sizeof range, "%.2f..%.2f", p.secondsMin * 1e3, p.secondsMax * 1e3);
    std::snprintf(line, sizeof line, "%c %-12s %5s %4d %-6s %10.2f %19s %10.6f %10.6f %10.6f\n",
                  front ? '*' : ' ', p.method.c_str(),
                  p.tessellation ? std::to_string(p.tessellation).c_str() : "-", p.spp, p.precision.c_str(),
                  p.seconds * 1e3, range, p.rms, p.max, p.flipMean);
    s += line;
  }
  s += "Pareto front (cheapest choice for a given RMS error, by increasing cost):\n";
  for (std::size_t i : r.front) {
    const TradeoffPoint& p = r.points[i];
    std::snprintf(line, sizeof line, "  %-32s %10.2f ms  rms %.6f (%.2f/255)\n", p.label().c_str(),
                  p.seconds * 1e3, p.rms, p.rms * 255.0);
    s += line;
  }
  return s;
}

std::string tradeoffJson(const std::vector<TradeoffResult>& results) {
  nlohmann::json doc = nlohmann::json::array();
  for (const TradeoffResult& r : results) {
    nlohmann::json g;
    g["scene"] = r.group;
    g["width"] = r.viewport.width;
    g["height"] = r.viewport.height;
    g["reference"] = {{"method", r.referenceExact ? "trace-exact" : "trace-mesh"},
                      {"spp", r.referenceSpp},
                      {"seconds", r.referenceSeconds}};
    g["repeat"] = r.repeat;
    nlohmann::json pts = nlohmann::json::array();
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const TradeoffPoint& p = r.points[i];
      pts.push_back({{"method", p.method},
                     {"tessellation", p.tessellation},
                     {"spp", p.spp},
                     {"precision", p.precision},
                     {"seconds", p.seconds},
                     {"seconds_min", p.secondsMin},
                     {"seconds_max", p.secondsMax},
                     {"repeats", p.repeats},
                     {"rms", p.rms},
                     {"max", p.max},
                     {"flip_mean", p.flipMean},
                     {"on_front", std::find(r.front.begin(), r.front.end(), i) != r.front.end()}});
    }
    g["points"] = pts;
    g["front"] = r.front;
    doc.push_back(g);
  }
  return nlohmann::json{{"tradeoff", doc}}.dump(2) + "\n";
}

std::string tradeoffSvg(const TradeoffResult& r) {
  Plot plot;
  plot.title = "time against RMS error: " + r.group;
  plot.x = Axis{"wall time (ms, median of " + std::to_string(r.repeat) + "; bars: min..max)", true, 0.0, 0.0};
  plot.y = Axis{r.referenceExact ? "RMS error vs exact trace" : "RMS error vs trace of the triangles", true,
                0.0, 0.0};
  std::map<std::string, Series> byMethod;
  std::vector<std::string> order;
  for (const TradeoffPoint& p : r.points) {
    const std::string key = p.method.rfind("trace", 0) == 0 ? p.method + " " + p.precision : p.method;
    if (!byMethod.count(key)) {
      order.push_back(key);
      byMethod[key].name = key;
      byMethod[key].lines = false;
    }
    // The rasterizer's RMS can be exactly 0 only if it equals the reference; keep it visible.
    byMethod[key].x.push_back(p.seconds * 1e3);
    byMethod[key].xLow.push_back(p.secondsMin * 1e3);
    byMethod[key].xHigh.push_back(p.secondsMax * 1e3);
    byMethod[key].y.push_back(std::max(p.rms, 1e-9));
  }
  for (const std::string& k : order) plot.series.push_back(byMethod[k]);
  Series front{"Pareto front", {}, {}, {}, {}, true, true, false, "#000000"};
  for (std::size_t i : r.front) {
    front.x.push_back(r.points[i].seconds * 1e3);
    front.y.push_back(std::max(r.points[i].rms, 1e-9));
  }
  plot.series.push_back(front);
  return renderSvg(plot);
}

std::string errorVsTessellationSvg(const TradeoffResult& r) {
  Plot plot;
  plot.title = "RMS error against tessellation (spp " +
               std::to_string(r.points.empty() ? 1 : r.points.front().spp) + "): " + r.group;
  plot.x = Axis{"segments around the sphere", true, 0.0, 0.0};
  plot.y = Axis{r.referenceExact ? "RMS error vs exact trace" : "RMS error vs trace of the triangles", true,
                0.0, 0.0};
  const int spp = r.points.empty() ? 1 : r.points.front().spp;
  std::map<std::string, Series> byMethod;
  std::vector<std::string> order;
  for (const TradeoffPoint& p : r.points) {
    if (p.spp != spp || p.tessellation == 0 || (p.precision == "float" && p.method == "trace-mesh")) continue;
    if (!byMethod.count(p.method)) {
      order.push_back(p.method);
      byMethod[p.method].name = p.method;
    }
    byMethod[p.method].x.push_back(p.tessellation);
    byMethod[p.method].y.push_back(std::max(p.rms, 1e-9));
  }
  for (const std::string& k : order) plot.series.push_back(byMethod[k]);
  return renderSvg(plot);
}

}  // namespace shadelab::report
