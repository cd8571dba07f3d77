// shadelab inspect: what a scene holds, or every term of the model at one pixel.
#include <cstdio>

#include "src/cli/commands.h"
#include "src/core/util/error.h"
#include "src/render/render.h"
#include "src/render/scene_summary.h"

namespace shadelab::cli {

void addInspectCommand(CLI::App& app, CommandResult& result) {
  struct Args {
    std::string scene, pixel;
    ViewOptions view;
    std::string geometry = "auto";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("inspect",
                         "Print a scene's counts, camera, eye-space lights, materials, feature mask and "
                         "warnings; with --pixel, every term of the lighting model at that pixel");
  cmd->add_option("scene", args->scene, "Scene file (.gltf or .glb)")->required();
  addViewOptions(cmd, args->view);
  cmd->add_option("--pixel", args->pixel,
                  "X,Y: explain the centre sample of pixel X (from the left), Y (file row from the top)");
  cmd->add_option("--geometry", args->geometry, "With --pixel: exact, mesh or auto")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "exact", "mesh"}));
  cmd->callback([args, &result] {
    const Viewport vp = parseSize(args->view.size);
    render::Request request;
    request.method = render::Method::Trace;
    request.viewport = vp;
    request.threads = args->view.threads;
    request.progress = false;
    request.trace.geometry = args->geometry == "exact"  ? render::Geometry::Exact
                             : args->geometry == "mesh" ? render::Geometry::Mesh
                                                        : render::Geometry::Auto;
    render::validate(request);
    int x = -1, y = -1;
    if (!args->pixel.empty()) {
      char comma = 0, extra = 0;
      if (std::sscanf(args->pixel.c_str(), "%d%c%d%c", &x, &comma, &y, &extra) != 3 || comma != ',')
        throw InputError("", "--pixel", "'" + args->pixel + "' is not X,Y (for example 256,100)");
      if (x < 0 || y < 0 || x >= vp.width || y >= vp.height)
        throw InputError("", "--pixel",
                         "pixel " + args->pixel + " is outside the " + std::to_string(vp.width) + "x" +
                             std::to_string(vp.height) + " image");
    }
    const Scene scene = loadSceneForCommand(args->scene, args->view);
    if (args->pixel.empty()) {
      std::fputs(describeScene(scene, vp).c_str(), stdout);
      result.exitCode = 0;
      return;
    }
    std::fputs(render::inspectPixel(scene, request, x, y).c_str(), stdout);
    result.exitCode = 0;
  });
}

}  // namespace shadelab::cli
