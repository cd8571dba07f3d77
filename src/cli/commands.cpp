// The helpers the commands share (commands.h). The executable's main() is main.cpp; app.cpp builds
// the command line and maps exceptions to exit codes.
#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <oneapi/tbb/global_control.h>

#include "src/cli/commands.h"
#include "src/analysis/generate/options.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

void addViewOptions(CLI::App* command, ViewOptions& view) {
  command->add_option("--size", view.size, "Image size WxH in pixels")->capture_default_str();
  command->add_option("--camera", view.camera,
                      "Name of the camera node to use (default: the first camera depth-first; with "
                      "--scene-state, a camera of that file)");
  command->add_option("--scene-state", view.sceneState, kSceneStateHelp);
  command
      ->add_option("--threads", view.threads,
                   "Worker threads (0: all cores); output is identical for any count")
      ->capture_default_str();
}

Viewport parseSize(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw InputError("", option, "'" + text + "' is not a size; write WxH, for example 512x512");
  try {
    validateViewport({w, h});
  } catch (const InputError&) {
    throw InputError(
        "", option,
        "'" + text + "': width and height must be 1 to " + std::to_string(kMaxViewportSide) + " pixels");
  }
  return {w, h};
}

std::vector<int> parseWholeNumberList(const std::string& text, const std::string& option, int minimum) {
  std::vector<int> out;
  for (double v : generate::parseNumberList(text, option)) {
    // The range test comes first: converting a value outside int's range is undefined.
    if (v < minimum || v > 1e9 || v != std::floor(v))
      throw InputError(
          "", option,
          "'" + text + "' must list whole numbers >= " + std::to_string(minimum) + ", e.g. 8,16,32");
    out.push_back(int(v));
  }
  return out;
}

Scene loadSceneForCommand(const std::string& path, const ViewOptions& view) {
  LoadOptions options;
  options.cameraName = view.camera;
  options.viewport = parseSize(view.size);
  options.sceneStatePath = view.sceneState;
  Scene scene = loadScene(path, options);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
  return scene;
}

std::shared_ptr<void> limitThreads(int n) {
  if (n <= 0) return nullptr;
  return std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::size_t(n));
}

}  // namespace shadelab::cli
