// The cost-accuracy sweep behind `shadelab tradeoff` and the report's trade-off plots: renders
// one scene group with every method x tessellation x spp x precision, times each render (wall
// clock over `repeat` runs: the median is the cost, the minimum and maximum its spread) and
// measures its error against a high-spp ray-traced reference of the same group, then picks the
// Pareto front (pareto.h: cheapest choice for a given RMS, errors equal within a resolution).
//
// A group is either one scene file or the generated sphere gallery (generate/scenes.h sphere
// kind, segments N and rings N/2 for each N). A file is swept at its own tessellation and, when
// it declares sphere, cylinder or torus surfaces, at those re-tessellated with N segments
// (scene/retessellate.h). The reference is traced
// once per group from its first scene with exact geometry (the sphere's exact surface does not
// depend on the tessellation, and the generator frames every tessellation with the same camera).
// Errors are over the colour image: RMS and max as idiff computes them (compare/idiff.h), FLIP
// mean (compare/flip.h).
//
// Methods: flat, gouraud, phong (rasterizer, perspective interpolation), trace-mesh (tracer on
// the triangles, double and float precision), trace-exact (tracer on the exact surface, once per
// group, not per tessellation: its tessellation is reported as 0). trace-exact runs only when
// the group's first scene declares an exact surface; without one the reference is the tracer
// on the triangles and says so (TradeoffResult::referenceExact), and no row claims otherwise.
//
// Every render goes through the front door (src/render/render.h): validateTradeoff() checks
// every request the sweep will make (the reference, each method x spp x precision, the threads)
// before the first render, so a bad --spp is refused before the reference is traced.
//
// What it does not do: no statistics beyond median and range over the repeats, no memory
// measurement, no tessellation sweep of a file without a re-tessellatable surface (its own mesh
// only).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::report {

// The scene name that stands for the generated sphere gallery on the command lines of
// `shadelab tradeoff` and `shadelab report`.
inline const std::string kSphereGallery = "sphere-gallery";

struct TradeoffGroup {
  std::string name;                // kSphereGallery or the file name
  std::vector<std::string> paths;  // one scene per tessellation (a file: one entry)
  std::vector<int> tessellations;  // segments per path; 0 = the file's own
  // A file group: the segment counts at which its exact surfaces are also re-tessellated
  // (ignored when it declares none; the progress callback says so).
  std::vector<int> retessellations;
};

struct TradeoffOptions {
  Viewport viewport{256, 256};
  std::vector<int> tessellations{8, 16, 32, 64};  // sphere gallery only
  std::vector<int> spps{1, 4};
  std::vector<std::string> methods{"flat", "gouraud", "phong", "trace-mesh", "trace-exact"};
  int repeat = 5;  // timed runs per choice (after one untimed warm-up render of the sweep)
  int referenceSpp = 16;
  int threads = 0;  // 0: all cores; else render::Request::threads
  // LoadOptions::sceneStatePath for a file group's scene ("" = none); not for the sphere gallery.
  std::string sceneStatePath{};
};

struct TradeoffPoint {
  std::string method;    // flat | gouraud | phong | trace-mesh | trace-exact
  int tessellation = 0;  // segments (0: the file's own, or exact)
  int spp = 1;
  std::string precision;                  // tracer: double | float; rasterizer: float
  double seconds = 0;                     // median wall time over the repeats (the cost on the front)
  double secondsMin = 0, secondsMax = 0;  // its spread: fastest and slowest repeat
  int repeats = 1;
  double rms = 0, max = 0, flipMean = 0;
  std::string label() const;  // "phong/32/spp4"
};

struct TradeoffResult {
  std::string group;
  double referenceSeconds = 0;
  int referenceSpp = 16;
  bool referenceExact = true;  // false: no exact surface declared, the reference traced the triangles
  int repeat = 1;
  Viewport viewport;
  std::vector<TradeoffPoint> points;
  std::vector<std::size_t> front;  // indices into points, by increasing cost (paretoFront on seconds, rms)
};

// The method names accepted in TradeoffOptions::methods.
const std::vector<std::string>& tradeoffMethods();

// Writes the sphere gallery scenes (segments N, rings max(2, N/2), the generator's defaults
// otherwise) into `folder` and returns the group.
TradeoffGroup makeSphereGallery(const std::vector<int>& tessellations, const std::string& folder);

// RMS, max (idiff) and FLIP mean of test against ref, into point.
void measureError(const Image& ref, const Image& test, TradeoffPoint& point);

// Throws InputError for options the sweep would refuse: an unknown method, a repeat count
// outside 1..1000, a segment count of `tessellations` below 3, and every render request it makes
// (render::validate: size, samples, threads). Errors about the swept samples name `sppOption` (`shadelab
// tradeoff`
// --spp, `shadelab report` --sweep-spp), those about the repeats `repeatOption` (--repeat,
// --sweep-repeat); those about the reference name --reference-spp.
void validateTradeoff(const TradeoffOptions& options, const std::string& sppOption = "--spp",
                      const std::string& repeatOption = "--repeat");

// The sweep (validateTradeoff first). `progress(line)` (may be empty) is called after each render.
TradeoffResult runTradeoff(const TradeoffGroup& group, const TradeoffOptions& options,
                           const std::function<void(const std::string&)>& progress = {});

// Presentation: a fixed-width table (every point with its median and range, front marked with
// '*') followed by the front; the JSON document; the time-error SVG (log axes, one series per
// method, each point's time range as an error bar, the front as a black line).
std::string formatTradeoffTable(const TradeoffResult& result);
std::string tradeoffJson(const std::vector<TradeoffResult>& results);
std::string tradeoffSvg(const TradeoffResult& result);
// RMS against tessellation, one series per method (best spp-1 double point per tessellation).
std::string errorVsTessellationSvg(const TradeoffResult& result);

}  // namespace shadelab::report
