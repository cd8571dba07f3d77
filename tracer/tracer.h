// The ground truth: an Embree 3 per-pixel ray tracer of the exact local lighting model.
//
// For every sample it intersects the scene (triangles, or the exact surfaces of
// docs/SCENE_FORMAT.md §2.2), re-solves the hit in double precision, and evaluates the shared
// lighting model (shading/lighting_model.h, prepared once per render by
// shading/prepared_lighting.h and evaluated over batches of hits) with the true normal; area
// lights are integrated adaptively to a tolerance. Samples are the camera.h pattern (pixel
// centre, or the stratified k x k grid), box-filtered.
//
// Files: embree_scene.h (device, geometry, double hit decisions), exact_surfaces.h (sphere,
// cylinder, torus, bilinear patch in double), shading.h (hit -> colour), shade_batch.h (a
// batch of hits, vectorised), area_light.h (adaptive integration), primary_rays.h (ray
// generation), primary_hits.h (Embree streams, hits resolved in double), film.h (box filter and
// AOV writes, by the rules src/core/image/aov_resolve.h shares with the rasterizer),
// render_loop.h + tracer.cpp (tiles, threads, summary, inspect).
//
// Depth range: a sample sees a surface only at eye-plane depth t in [znear, zfar], decided in
// double (GL's near and far clip planes for perspective). Precision::Float evaluates the
// lighting model and fog in float; hits are still solved in double. Geometry::Exact and Auto
// are the same: exact where a mesh declares a surface, triangles elsewhere.
// Shadows (TraceOptions::shadows): an occluded light keeps its ambient term and loses its
// diffuse and specular ones; area lights test visibility per integration point.
//
// AOVs (RenderOutput in image.h): Z is the mean |pEye| over the samples that hit (+inf if none);
// N the normalised mean of the hit samples' shading normals (after two-sided negation; zero if
// none); primid the concatenated-mesh triangle index of the first sample in samplePattern()
// order that hit (the centre sample for spp 1; -1 if none), for exact surfaces the first
// triangle of the mesh (bilinear: of the quad; subdivision: of the cage face); coverage the
// fraction of samples that hit; windowdepth the mean over all samples of the window z that
// camera.clipFromEye gives the hit point (GL's depth-buffer value, clamped to [0, 1]), 1 for a
// sample that hits nothing (the cleared depth).
//
// What it does not do: global illumination, reflections, refraction, textures; shadows only on
// request (the local model has none).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "src/core/image/aov.h"
#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::tracer {

enum class Geometry { Auto, Exact, Mesh };  // Auto: exact where the scene declares a surface
enum class Precision { Double, Float };     // the scalar type of the lighting evaluation

struct TraceOptions {
  Viewport viewport;
  int spp = 1;
  Geometry geometry = Geometry::Auto;
  Precision precision = Precision::Double;
  int threads = 0;  // 0: all cores (the caller sets TBB's global limit)
  AovRequest aovs;
  double areaTolerance = 1e-4;
  bool shadows = false;
  int subdivisionLevel = 16;  // Embree subdivision tessellation rate for Catmull-Clark cages
  bool progress = true;       // a progress bar on a terminal for long renders
  // Tests and tools: when set, receives every pixel's colour before rounding to float (W * H
  // entries, file rows top first), so closed forms can be checked in double.
  std::vector<glm::dvec3>* colorDouble = nullptr;
};

// Throws InputError, naming the option and the fix, for options render() refuses (size, spp,
// area tolerance, subdivision level). render() and inspectPixel() call it first.
void validateTraceOptions(const TraceOptions& options);

// Throws InputError for options it refuses, and std::runtime_error naming Embree's error code
// and message when Embree reported an error while building or tracing (a bug or an exhausted
// machine, not bad input).
RenderOutput render(const Scene& scene, const TraceOptions& options);

// Every term of the model at the centre sample of pixel (x, y) (x from the left, y the file
// row from the top), as human-readable text: the hit (primitive, eye-space position and
// normal), then per light att, spot, ambient, diffuse, specular, and the fog. Throws as
// render() does.
std::string inspectPixel(const Scene& scene, const TraceOptions& options, int x, int y);

// The ground truth at one window-space sample point (x_w, y_w; pixels, y up, so a pixel centre
// is (i + 0.5, j + 0.5)), traced and shaded as render() traces and shades a sample: the colour
// (the background when nothing is hit) rounded to float as the image stores it, so at a pixel
// centre with spp 1 it equals render()'s pixel. windowDepth is the hit's window z (the
// windowdepth AOV's value, 1 when nothing is hit). Throws as render() does, and InputError
// naming --pixel for a point outside the viewport.
struct SampleTruth {
  bool hit = false;
  glm::vec3 color{0.0f};
  std::int64_t primid = -1;
  std::string meshName;
  glm::dvec3 pEye{0.0};
  double windowDepth = 1.0;
};
SampleTruth traceWindowSample(const Scene& scene, const TraceOptions& options, double xWindow,
                              double yWindow);

}  // namespace shadelab::tracer
