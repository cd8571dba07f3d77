// The steps every artefact run shares (internal to src/analysis/artefacts; callers include a
// kind's header, artefact_runs.h or registry.h): write a generated scene into the output folder and load it
// back, render the ground truth and the rasterized variants, masks and differences of grey images, the images
// beside the JSON, and the number formatting of file names.
//
// Conventions as run_context.h: channel 0 is the value measured; pixel positions are file
// pixels (x from the left, y from the top).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/image/image.h"
#include "src/core/scene/scene.h"
#include "src/render/render.h"

namespace shadelab::artefacts {

using nlohmann::json;
inline constexpr double kPi = 3.14159265358979323846;

// `name` inside the run's output folder.
std::string pathIn(const RunContext& c, const std::string& name);

// Writes the generated glTF into the output folder as NAME.gltf and loads it back as a user's
// file would be.
Scene writeAndLoad(const json& gltf, const RunContext& c, const std::string& name);

// Lighting off and no lights: the colour is the interpolated vertex value itself.
generate::CommonOptions unlitCommon();

// Every render of a run goes through the front door (src/render/render.h) with this request:
// the context's viewport, threads and progress, one sample per pixel, the coverage AOV (the
// masks below need it), and `method` with its options at their defaults.
render::Request requestFor(const RunContext& c, render::Method method);

// The tracer's render of `scene` (the ground truth), with the coverage AOV.
RenderOutput renderTruth(const Scene& scene, const RunContext& c,
                         render::Geometry geometry = render::Geometry::Auto);

// The rasterizer's render of `scene` with a raster method, with the coverage AOV.
RenderOutput renderRaster(const Scene& scene, const RunContext& c, render::Method method,
                          render::Interpolation interpolation = render::Interpolation::Perspective,
                          render::PolygonMode polygons = render::PolygonMode::Native);

// The index of the coverage AOV (every render above has one).
int coverageChannel(const RenderOutput& r);

// Pixels fully covered in every render (spp 1: the centre sample hit in each).
std::vector<std::uint8_t> fullyCoveredInAll(const std::vector<const RenderOutput*>& renders);

// |a - b| of channel 0 where the mask is set, 0 elsewhere; one channel.
Image absDifference(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask);

// The largest value of a one-channel image (0 for an empty one).
double maxOf(const Image& single);

// NAME.png in the output folder, unless the context turns images off.
void writePng(const RunContext& c, const std::string& name, const Image& image);

// A heatmap of `error` (channel 0) where `mask` is set, as NAME.png; scaleMax 0: the error's max.
void writeHeat(const RunContext& c, const std::string& name, const Image& error,
               const std::vector<std::uint8_t>& mask, const std::string& title, double scaleMax = 0);

// "%.*g": the numbers in file names and tables.
std::string fmt(double v, int precision = 4);

// Bilinear sample of channel 0 at the continuous file position (fx, fy), pixel centres at +0.5.
double sampleBilinear(const Image& im, double fx, double fy);

// The field of view that frames `points` seen from eye toward target, with a margin.
double framingFovDegrees(const glm::dvec3& eye, const glm::dvec3& target,
                         const std::vector<glm::dvec3>& points, double aspect);

// Per-pixel error of `test` against `truth` where the mask is set: the worst of the first three
// channels per pixel, RMS and max over the pixels.
MethodError errorOf(const std::string& name, const Image& test, const Image& truth,
                    const std::vector<std::uint8_t>& mask);

// {"name", "rms", "max"}.
json errorJson(const MethodError& e);

// The mask shrunk by `radius` pixels (Chebyshev): interior pixels only.
std::vector<std::uint8_t> eroded(const std::vector<std::uint8_t>& mask, int w, int h, int radius);

}  // namespace shadelab::artefacts
