// shadelab render: one scene, one method, one image (plus AOVs).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "src/cli/commands.h"
#include "src/core/image/image_io.h"
#include "raster/rasterizer.h"
#include "tracer/tracer.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {
struct RenderArgs {
  std::string scene, output, method = "trace";
  ViewOptions view;
  int spp = 1;
  std::string aovs;
  // tracer
  std::string geometry = "auto", precision = "double";
  double areaTolerance = 1e-4;
  bool shadows = false;
  int subdivisionLevel = 16;
  // rasterizer
  std::string interp = "perspective", eval = "incremental", polygons = "native";
  int subpixelBits = 8;
};
}  // namespace

void addRenderCommand(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a scene with the ground-truth tracer (--method trace) or the rasterizer "
      "(flat, gouraud, phong)");
  cmd->add_option("scene", args->scene, "Scene file (.gltf or .glb)")->required();
  cmd->add_option("-o,--output", args->output, "Output image (.exr float, or .png 8-bit)")->required();
  cmd->add_option("--method", args->method, "trace | flat | gouraud | phong")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "flat", "gouraud", "phong"}));
  addViewOptions(cmd, args->view);
  cmd->add_option("--spp", args->spp,
                  "Samples per pixel: 1 (the pixel centre) or k*k (a stratified k x k grid)")
      ->capture_default_str();
  cmd->add_option("--aov", args->aovs,
                  "Extra outputs written to <output stem>.aov.exr: depth,normal,primid,coverage");
  auto* trace = cmd->add_option_group("tracer", "Options of --method trace");
  trace->add_option("--geometry", args->geometry,
                    "exact (declared surfaces), mesh (the triangles), auto (exact where declared)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "exact", "mesh"}));
  trace->add_option("--precision", args->precision, "Scalar type of the lighting evaluation")
      ->capture_default_str()
      ->check(CLI::IsMember({"double", "float"}));
  trace->add_option("--area-tolerance", args->areaTolerance,
                    "Absolute tolerance of the adaptive area-light integration")
      ->capture_default_str();
  trace->add_flag("--shadows", args->shadows,
                  "Cast shadow rays (not part of the local model; off for the ground truth)");
  trace->add_option("--subdivision-level", args->subdivisionLevel,
                    "Embree tessellation rate for subdivision surfaces")
      ->capture_default_str();
  auto* raster = cmd->add_option_group("rasterizer", "Options of --method flat|gouraud|phong");
  raster->add_option("--interp", args->interp,
                     "perspective (GL's hyperbolic interpolation) or screen (affine in window space)")
      ->capture_default_str()
      ->check(CLI::IsMember({"perspective", "screen"}));
  raster->add_option("--eval", args->eval,
                     "incremental (DDA along edges and spans) or direct (plane equations per pixel)")
      ->capture_default_str()
      ->check(CLI::IsMember({"incremental", "direct"}));
  raster->add_option("--polygons", args->polygons,
                     "native (scan-convert polygons whole) or triangulate (draw the fan)")
      ->capture_default_str()
      ->check(CLI::IsMember({"native", "triangulate"}));
  raster->add_option("--subpixel-bits", args->subpixelBits, "Vertex snapping precision in bits")
      ->capture_default_str()
      ->check(CLI::Range(0, 16));

  cmd->callback([args, &result] {
    if (!isValidSampleCount(args->spp))
      throw InputError("", "--spp", std::to_string(args->spp) +
                                        " samples: use 1 or a square k*k up to 4096 (4, 9, 16, ...)");
    auto threads = limitThreads(args->view.threads);
    const Scene scene = loadSceneForCommand(args->scene, args->view);
    const Viewport viewport = parseSize(args->view.size);
    const AovRequest aovs = parseAovList(args->aovs);
    RenderOutput out;
    if (args->method == "trace") {
      tracer::TraceOptions o;
      o.viewport = viewport;
      o.spp = args->spp;
      o.geometry = args->geometry == "exact"  ? tracer::Geometry::Exact
                   : args->geometry == "mesh" ? tracer::Geometry::Mesh
                                              : tracer::Geometry::Auto;
      o.precision = args->precision == "float" ? tracer::Precision::Float : tracer::Precision::Double;
      o.threads = args->view.threads;
      o.aovs = aovs;
      if (!(args->areaTolerance > 0.0) || args->areaTolerance > 1.0)
        throw InputError("", "--area-tolerance", "must be in (0, 1]");
      o.areaTolerance = args->areaTolerance;
      o.shadows = args->shadows;
      o.subdivisionLevel = args->subdivisionLevel;
      // Asked for exact surfaces on a scene that declares none: the triangles are all there is.
      if (o.geometry == tracer::Geometry::Exact &&
          std::none_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.surface.has_value(); }))
        std::fprintf(stderr,
                     "warning: %s declares no exact surface (docs/SCENE_FORMAT.md section 2.2); --geometry exact "
                     "traces its triangles\n",
                     args->scene.c_str());
      out = tracer::render(scene, o);
    } else {
      raster::RasterOptions o;
      o.viewport = viewport;
      o.shading = args->method == "flat"      ? raster::Shading::Flat
                  : args->method == "gouraud" ? raster::Shading::Gouraud
                                              : raster::Shading::Phong;
      o.interpolation = args->interp == "screen" ? raster::Interpolation::Screen
                                                 : raster::Interpolation::Perspective;
      o.evaluation = args->eval == "direct" ? raster::Evaluation::Direct
                                            : raster::Evaluation::Incremental;
      o.polygons = args->polygons == "triangulate" ? raster::PolygonMode::Triangulate
                                                   : raster::PolygonMode::Native;
      o.spp = args->spp;
      o.subpixelBits = args->subpixelBits;
      o.threads = args->view.threads;
      o.aovs = aovs;
      out = raster::render(scene, o);
    }
    const std::string side = writeRenderOutput(args->output, out);
    if (!out.summary.empty()) std::fprintf(stderr, "%s\n", out.summary.c_str());
    std::fprintf(stderr, "wrote %s%s%s\n", args->output.c_str(), side.empty() ? "" : " and ",
                 side.c_str());
    result.exitCode = 0;
  });
}

}  // namespace shadelab::cli
