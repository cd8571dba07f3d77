#include "src/render/render.h"

#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::render {

const char* methodName(Method method) {
  switch (method) {
    case Method::Trace: return "trace";
    case Method::Flat: return "flat";
    case Method::Gouraud: return "gouraud";
    case Method::Phong: return "phong";
  }
  return "?";
}

Method parseMethod(const std::string& name, const std::string& option) {
  for (Method m : {Method::Trace, Method::Flat, Method::Gouraud, Method::Phong})
    if (name == methodName(m)) return m;
  throw InputError("", option, "unknown method '" + name + "'; use trace, flat, gouraud or phong");
}

bool isRasterMethod(Method method) {
  return method != Method::Trace;
}

namespace {

// The command-line spelling of each method option that is set, for the refusal message.
template <typename Settings>
std::string firstSetOption(const Settings& s);

template <>
std::string firstSetOption(const TraceSettings& s) {
  if (s.geometry) return "--geometry";
  if (s.precision) return "--precision";
  if (s.areaTolerance) return "--area-tolerance";
  if (s.shadows) return "--shadows";
  return "--subdivision-level";
}

template <>
std::string firstSetOption(const RasterSettings& s) {
  if (s.interpolation) return "--interp";
  if (s.evaluation) return "--eval";
  if (s.polygons) return "--polygons";
  if (s.subpixelBits) return "--subpixel-bits";
  if (s.ownership) return "--edge-ownership";
  if (s.fogInterpolation) return "--fog-interpolation";
  return "--window-offset";
}

}  // namespace

void validate(const Request& r) {
  validateViewport(r.viewport);
  validateSampleCount(r.spp);
  if (r.threads < 0 || r.threads > kMaxThreads)
    throw InputError("", "--threads",
                     std::to_string(r.threads) + ": use 0 (all cores) or a count from 1 to " +
                         std::to_string(kMaxThreads));
  const std::string method = methodName(r.method);
  if (isRasterMethod(r.method)) {
    if (r.trace.any())
      throw InputError("", firstSetOption(r.trace),
                       "applies to --method trace only, not to " + method + "; drop it");
    raster::validateOptions(rasterOptions(r));
  } else {
    SHADELAB_CHECK(r.sampleHitCounts == nullptr);  // the tracer generates no fragments
    SHADELAB_CHECK(r.onlyRows.empty());
    if (r.raster.any())
      throw InputError("", firstSetOption(r.raster),
                       "applies to --method flat, gouraud and phong only, not to trace; drop it");
    tracer::validateTraceOptions(traceOptions(r));
  }
}

tracer::TraceOptions traceOptions(const Request& r) {
  tracer::TraceOptions o;
  o.viewport = r.viewport;
  o.spp = r.spp;
  o.threads = r.threads;
  o.aovs = r.aovs;
  o.progress = r.progress;
  o.geometry = r.trace.geometry.value_or(o.geometry);
  o.precision = r.trace.precision.value_or(o.precision);
  o.areaTolerance = r.trace.areaTolerance.value_or(o.areaTolerance);
  o.shadows = r.trace.shadows.value_or(o.shadows);
  o.subdivisionLevel = r.trace.subdivisionLevel.value_or(o.subdivisionLevel);
  return o;
}

raster::RasterOptions rasterOptions(const Request& r) {
  raster::RasterOptions o;
  o.viewport = r.viewport;
  o.spp = r.spp;
  o.threads = r.threads;
  o.aovs = r.aovs;
  o.progress = r.progress;
  o.shading = r.method == Method::Flat    ? raster::Shading::Flat
              : r.method == Method::Phong ? raster::Shading::Phong
                                          : raster::Shading::Gouraud;
  o.interpolation = r.raster.interpolation.value_or(o.interpolation);
  o.evaluation = r.raster.evaluation.value_or(o.evaluation);
  o.polygons = r.raster.polygons.value_or(o.polygons);
  o.subpixelBits = r.raster.subpixelBits.value_or(o.subpixelBits);
  o.ownership = r.raster.ownership.value_or(o.ownership);
  o.fogInterpolation = r.raster.fogInterpolation.value_or(o.fogInterpolation);
  o.windowOffset = r.raster.windowOffset.value_or(o.windowOffset);
  o.sampleHitCounts = r.sampleHitCounts;
  o.onlyRows = r.onlyRows;
  return o;
}

RenderOutput render(const Scene& scene, const Request& request) {
  validate(request);
  if (isRasterMethod(request.method)) return raster::render(scene, rasterOptions(request));
  return tracer::render(scene, traceOptions(request));
}

raster::SampleEnvelope conformanceEnvelope(const Scene& scene, const Request& request,
                                           const raster::EnvelopeFreedoms& freedoms) {
  validate(request);
  if (!isRasterMethod(request.method))
    throw InputError("", "--method", "the envelope judges rasterized images: use flat, gouraud or phong");
  if (request.raster.any())
    throw InputError(
        "", firstSetOption(request.raster),
        "the envelope rasterizes the scene its own way (every conforming rasterization); drop it");
  SHADELAB_CHECK(request.sampleHitCounts == nullptr);
  raster::RasterOptions options = rasterOptions(request);
  options.aovs = AovRequest{};
  return raster::buildSampleEnvelope(scene, options, freedoms);
}

std::string inspectPixel(const Scene& scene, const Request& request, int x, int y) {
  validate(request);
  if (isRasterMethod(request.method))
    throw InputError("", "--method", "pixel explanations need --method trace");
  return tracer::inspectPixel(scene, traceOptions(request), x, y);
}

RasterSampleReport inspectRasterSample(const Scene& scene, const Request& request, double xWindow,
                                       double yWindow) {
  validate(request);
  if (!isRasterMethod(request.method))
    throw InputError("", "--method", "a rasterizer explanation needs --method flat, gouraud or phong");
  RasterSampleReport report;
  raster::RasterOptions options = rasterOptions(request);
  options.progress = false;
  options.sampleHitCounts = nullptr;
  report.probe = raster::probeSample(scene, options, {xWindow, yWindow});
  // The ground truth there: the same view, the tracer's defaults.
  Request truth;
  truth.method = Method::Trace;
  truth.viewport = request.viewport;
  truth.threads = request.threads;
  truth.progress = false;
  validate(truth);
  report.truth = tracer::traceWindowSample(scene, traceOptions(truth), xWindow, yWindow);
  return report;
}

}  // namespace shadelab::render
