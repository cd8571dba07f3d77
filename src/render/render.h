// The front door to both renderers: every command that renders (render, inspect, artefacts,
// report, tradeoff) describes what it wants as a render::Request, has it validated whole, and
// renders through render().
//
// A Request is the viewport, the samples, the threads, the AOVs and the progress bar, plus the
// options of one method. Options of the other method are not silently ignored: a Request that
// sets one (a trace request with an interpolation, a Gouraud request with shadows) is refused
// by validate(), naming the option as the command line spells it, as `artefacts` refuses the
// options of other kinds. validate() applies one set of limits with one set of messages (the
// renderers' own, src/core/camera/camera.h for size and samples), and throws before any work or
// any output, so a command can validate every request it will make before it starts.
//
// The feature mask is not part of a request: each renderer derives it from the scene when it
// sets up (src/core/shading/features.h).
//
// What this does not do: load scenes, write images, or time anything. Of the renderers' hooks
// only the rasterizer's fragment counter is here (Request::sampleHitCounts: `artefacts tvertex`
// measures cracks and double hits with it); tests that need others (colorDouble) call raster/
// or tracer/ directly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "raster/envelope.h"
#include "raster/pixel_probe.h"
#include "raster/rasterizer.h"
#include "tracer/tracer.h"

namespace shadelab::render {

enum class Method { Trace, Flat, Gouraud, Phong };

// The renderers' own vocabulary, re-exported so that callers above this layer name them
// through the front door.
using Interpolation = raster::Interpolation;
using Evaluation = raster::Evaluation;
using PolygonMode = raster::PolygonMode;
using EdgeOwnership = raster::EdgeOwnership;
using FogInterpolation = raster::FogInterpolation;
using Geometry = tracer::Geometry;
using Precision = tracer::Precision;
using EnvelopeFreedoms = raster::EnvelopeFreedoms;
using SampleEnvelope = raster::SampleEnvelope;

// Options of --method trace. Unset: the tracer's default.
struct TraceSettings {
  std::optional<Geometry> geometry;
  std::optional<Precision> precision;
  std::optional<double> areaTolerance;
  std::optional<bool> shadows;
  std::optional<int> subdivisionLevel;
  bool any() const { return geometry || precision || areaTolerance || shadows || subdivisionLevel; }
};

// Options of --method flat|gouraud|phong. Unset: the rasterizer's default.
struct RasterSettings {
  std::optional<Interpolation> interpolation;
  std::optional<Evaluation> evaluation;
  std::optional<PolygonMode> polygons;
  std::optional<int> subpixelBits;
  // The variant switches (raster::RasterOptions), for verify and for users reproducing a
  // mistake: edge ownership, the fog quantity interpolated, a sub-pixel window offset.
  std::optional<EdgeOwnership> ownership;
  std::optional<FogInterpolation> fogInterpolation;
  std::optional<glm::dvec2> windowOffset;
  bool any() const {
    return interpolation || evaluation || polygons || subpixelBits || ownership || fogInterpolation ||
           windowOffset;
  }
};

// The largest --threads count accepted (0 means all cores).
inline constexpr int kMaxThreads = 1024;

struct Request {
  Method method = Method::Trace;
  Viewport viewport;
  int spp = 1;
  int threads = 0;  // 0: all cores (TBB's current limit); 1 .. kMaxThreads: that many
  AovRequest aovs;
  bool progress = true;
  TraceSettings trace;
  RasterSettings raster;
  // Raster methods only (raster::RasterOptions::sampleHitCounts): when set, receives the
  // fragments generated at each sample before the depth test, row-major over the sample grid
  // in GL rows. Not an option of the command line; setting it on a trace request is a bug.
  std::vector<int>* sampleHitCounts = nullptr;
  // Raster methods only (raster::RasterOptions::onlyRows): empty, or one entry per file row, 1
  // where the image is needed (the rest may keep the background). Not an option of the
  // command line: verify's diagnosis draws its catalogue entries only where it examines them.
  std::vector<char> onlyRows;
};

// "trace", "flat", "gouraud", "phong".
const char* methodName(Method method);
// The inverse of methodName; throws InputError naming `option` for anything else.
Method parseMethod(const std::string& name, const std::string& option = "--method");
bool isRasterMethod(Method method);

// Throws InputError for a request render() would refuse: the size, the samples, the threads,
// an option of the other method, or a method option out of its range.
void validate(const Request& request);

// The renderers' own options for a validated request (validate() is called first).
tracer::TraceOptions traceOptions(const Request& request);
raster::RasterOptions rasterOptions(const Request& request);

// Validates the request, then renders `scene` with its method.
RenderOutput render(const Scene& scene, const Request& request);

// The conformance envelope of a raster request's images (raster/envelope.h): the colours a
// conforming GL 2.1 implementation may write at every pixel for this scene. The request gives
// the method (flat, gouraud or phong), viewport, samples, threads and progress; the envelope
// chooses its own rasterization, so a request that sets a raster option is refused naming it.
raster::SampleEnvelope conformanceEnvelope(const Scene& scene, const Request& request,
                                           const raster::EnvelopeFreedoms& freedoms);

// Every term of the lighting model at the centre sample of pixel (x, y), file rows from the
// top (tracer::inspectPixel); the request's method must be trace.
std::string inspectPixel(const Scene& scene, const Request& request, int x, int y);

// The rasterizer's explanation of the sample at window point (xWindow, yWindow) (pixels, y up as
// GL's rows; a pixel centre is (i + 0.5, j + 0.5)) for a request of a raster method
// (raster::probeSample: the covering primitive, its vertices, barycentrics, the interpolated
// value and the colour render() writes there), beside the ground truth at the same point (the
// tracer with its default options, tracer::traceWindowSample). Validates the request first; a
// trace request is refused naming --method.
struct RasterSampleReport {
  raster::PixelProbe probe;
  tracer::SampleTruth truth;
};
RasterSampleReport inspectRasterSample(const Scene& scene, const Request& request, double xWindow,
                                       double yWindow);

}  // namespace shadelab::render
