// shadelab render: one scene, one method, one image (plus AOVs).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/cli/commands.h"
#include "src/core/image/image_io.h"
#include "src/core/util/error.h"
#include "src/core/util/frame_times.h"
#include "src/render/render.h"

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
  RasterFlags raster;
  int repeat = 1;
};

bool sameBits(const Image& a, const Image& b) {
  // (memcmp's pointers must not be null, even for no bytes: an empty image has none.)
  return a.data().size() == b.data().size() &&
         (a.data().empty() ||
          std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)) == 0);
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render",
                         "Render a scene with the ground-truth tracer (--method trace) or the rasterizer "
                         "(flat, gouraud, phong)");
  cmd->add_option("scene", args->scene, kSceneFileHelp)->required();
  cmd->add_option("-o,--output", args->output, "Output image (.exr float, or .png 8-bit)")->required();
  cmd->add_option("--method", args->method, "trace | flat | gouraud | phong")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "flat", "gouraud", "phong"}));
  addViewOptions(cmd, args->view);
  cmd->add_option("--spp", args->spp,
                  "Samples per pixel: 1 (the pixel centre) or k*k (a stratified k x k grid)")
      ->capture_default_str();
  cmd->add_option("--aov", args->aovs,
                  "Extra outputs written to <output stem>.aov.exr: depth (eye distance), normal, primid, "
                  "coverage, windowdepth (GL's depth buffer, window z in [0, 1])");
  auto* trace = cmd->add_option_group("tracer", "Options of --method trace (refused with the others)");
  CLI::Option* geometry =
      trace
          ->add_option("--geometry", args->geometry,
                       "exact (declared surfaces), mesh (the triangles), auto (exact where declared)")
          ->capture_default_str()
          ->check(CLI::IsMember({"auto", "exact", "mesh"}));
  CLI::Option* precision =
      trace->add_option("--precision", args->precision, "Scalar type of the lighting evaluation")
          ->capture_default_str()
          ->check(CLI::IsMember({"double", "float"}));
  CLI::Option* areaTolerance = trace
                                   ->add_option("--area-tolerance", args->areaTolerance,
                                                "Absolute tolerance of the adaptive area-light integration")
                                   ->capture_default_str();
  CLI::Option* shadows = trace->add_flag(
      "--shadows", args->shadows, "Cast shadow rays (not part of the local model; off for the ground truth)");
  CLI::Option* subdivisionLevel = trace
                                      ->add_option("--subdivision-level", args->subdivisionLevel,
                                                   "Embree tessellation rate for subdivision surfaces")
                                      ->capture_default_str();
  auto* raster =
      cmd->add_option_group("rasterizer", "Options of --method flat|gouraud|phong (refused with trace)");
  args->raster.add(raster);
  cmd->add_option(
         "--repeat", args->repeat,
         "Render N frames of the same scene in one process (for timing warm frames: the first frame and "
         "the min/median of the others are printed; every frame must be bit-identical); the last is "
         "written")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));

  cmd->callback([=, &result] {
    // The whole request first: nothing is loaded, rendered or written before it is valid.
    render::Request request;
    request.method = render::parseMethod(args->method);
    request.viewport = parseSize(args->view.size);
    request.spp = args->spp;
    request.threads = args->view.threads;
    request.aovs = parseAovList(args->aovs);
    if (geometry->count())
      request.trace.geometry = args->geometry == "exact"  ? render::Geometry::Exact
                               : args->geometry == "mesh" ? render::Geometry::Mesh
                                                          : render::Geometry::Auto;
    if (precision->count())
      request.trace.precision =
          args->precision == "float" ? render::Precision::Float : render::Precision::Double;
    if (areaTolerance->count()) request.trace.areaTolerance = args->areaTolerance;
    if (shadows->count()) request.trace.shadows = args->shadows;
    if (subdivisionLevel->count()) request.trace.subdivisionLevel = args->subdivisionLevel;
    args->raster.apply(request.raster);
    render::validate(request);
    stopAfterValidation();

    auto threads = limitThreads(request.threads);
    const Scene scene = loadSceneForCommand(args->scene, args->view);
    // Asked for exact surfaces on a scene that declares none: the triangles are all there is.
    if (request.trace.geometry == render::Geometry::Exact &&
        std::none_of(scene.meshes.begin(), scene.meshes.end(),
                     [](const Mesh& m) { return m.surface.has_value(); }))
      std::fprintf(stderr,
                   "warning: %s declares no exact surface (docs/SCENE_FORMAT.md section 2.2); --geometry "
                   "exact traces its "
                   "triangles\n",
                   args->scene.c_str());
    // Frames after the first are timing runs: no progress bar, and each must equal the first
    // bit for bit (the renderers are deterministic; a difference is a bug worth stopping on).
    std::vector<double> seconds;
    RenderOutput out;
    for (int frame = 0; frame < args->repeat; ++frame) {
      const auto start = std::chrono::steady_clock::now();
      RenderOutput next = render::render(scene, request);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (frame > 0 && !(sameBits(next.color, out.color) && sameBits(next.aovs, out.aovs)))
        throw std::runtime_error("internal error: frame " + std::to_string(frame + 1) +
                                 " of --repeat differs from the first");
      out = std::move(next);
      request.progress = false;
    }
    const std::string side = writeRenderOutput(args->output, out);
    if (!out.summary.empty()) std::fprintf(stderr, "%s\n", out.summary.c_str());
    if (args->repeat > 1) std::fprintf(stderr, "%s\n", describeFrameTimes(seconds).c_str());
    std::fprintf(stderr, "wrote %s%s%s\n", args->output.c_str(), side.empty() ? "" : " and ", side.c_str());
    result.exitCode = 0;
  });
}

}  // namespace shadelab::cli
