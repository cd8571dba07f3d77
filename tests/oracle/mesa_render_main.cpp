// shadelab-mesa: draws a scene file through Mesa's fixed-function OpenGL 2.1 (OSMesa, the
// oracle's renderer, mesa_renderer.h) and writes the image, so a user or `make demo` has a
// real GL implementation's picture to hand to `shadelab verify` or `shadelab diff`.
//
//   shadelab-mesa SCENE -o OUT.png [--method flat|gouraud] [--size WxH] [--camera NAME]
//                 [--transforms eye|application] [--flip-y] [--srgb] [--repeat N]
//
// --transforms application draws as an application does (model-space meshes under the view
// and model matrices, lights specified under the view matrix: mesa_renderer.h); the default,
// eye, draws the eye-space scene under the identity modelview.
// GALLIUM_DRIVER=softpipe in the environment selects softpipe instead of llvmpipe.
// --repeat N draws N frames in one context from vertex buffer objects (renderFramesWithMesa)
// and prints their times as `shadelab render --repeat` does, for `make bench`.
// --flip-y writes the rows bottom-first, as glReadPixels returns them, and --srgb encodes the
// values with the sRGB transfer function (two classic ways a capture goes wrong, for demos).
// Exit codes: 0 written, 2 bad input or a scene GL cannot draw (the message says why).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "src/analysis/compare/image_inputs.h"
#include "src/core/image/image_io.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "src/core/util/frame_times.h"
#include "tests/oracle/mesa_renderer.h"

namespace {

int usage(const char* why) {
  std::fprintf(
      stderr,
      "shadelab-mesa: %s\nusage: shadelab-mesa SCENE -o OUT.png [--method flat|gouraud] [--size WxH] "
      "[--camera NAME] [--transforms eye|application] [--flip-y] [--srgb] [--repeat N]\n",
      why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shadelab;
  std::string scenePath, output, method = "gouraud", camera, transforms = "eye";
  int width = 512, height = 512;
  bool flipY = false, srgb = false;
  int repeat = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&](const char* what) -> std::string {
      if (i + 1 >= argc) {
        usage((a + " needs " + what).c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      usage("draws SCENE with Mesa's fixed-function GL (llvmpipe; GALLIUM_DRIVER=softpipe for softpipe)");
      return 0;
    } else if (a == "-o" || a == "--output") {
      output = next("a file name");
    } else if (a == "--method") {
      method = next("flat or gouraud");
    } else if (a == "--transforms") {
      transforms = next("eye or application");
    } else if (a == "--camera") {
      camera = next("a camera node name");
    } else if (a == "--size") {
      const std::string s = next("WxH");
      char x = 0, extra = 0;
      if (std::sscanf(s.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || x != 'x' || width < 1 ||
          height < 1 || width > 16384 || height > 16384)
        return usage(("--size '" + s + "' is not WxH with sides from 1 to 16384").c_str());
    } else if (a == "--repeat") {
      const std::string s = next("a frame count");
      char extra = 0;
      if (std::sscanf(s.c_str(), "%d%c", &repeat, &extra) != 1 || repeat < 1 || repeat > 100000)
        return usage(("--repeat '" + s + "' is not a frame count from 1 to 100000").c_str());
    } else if (a == "--flip-y") {
      flipY = true;
    } else if (a == "--srgb") {
      srgb = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (scenePath.empty()) {
      scenePath = a;
    } else {
      return usage(("unexpected argument " + a).c_str());
    }
  }
  if (scenePath.empty() || output.empty()) return usage("SCENE and -o OUT are required");
  if (transforms != "eye" && transforms != "application")
    return usage(("--transforms " + transforms + ": use eye or application").c_str());
  if (repeat > 0 && transforms != "eye")
    return usage("--repeat draws eye-space buffers only: drop --transforms");
  if (method != "flat" && method != "gouraud")
    return usage(("--method " + method + ": GL draws flat or gouraud (Phong is not fixed-function)").c_str());
  try {
    LoadOptions load;
    load.cameraName = camera;
    load.viewport = {width, height};
    const Scene scene = loadScene(scenePath, load);
    Image image;
    if (repeat > 0) {
      oracle::MesaFrames frames =
          oracle::renderFramesWithMesa(scene, load.viewport, method == "flat", repeat);
      std::fprintf(stderr, "shadelab-mesa: %s\n", describeFrameTimes(frames.frameSeconds).c_str());
      image = std::move(frames.image);
    } else {
      oracle::MesaDrawOptions options;
      options.flat = method == "flat";
      options.transforms = transforms == "application" ? oracle::MesaTransforms::Application
                                                       : oracle::MesaTransforms::EyeSpace;
      image = oracle::renderWithMesa(scene, load.viewport, options);
    }
    if (flipY) compare::flipRows(image);
    if (srgb) compare::encodeSrgb(image);
    writeImage(output, image);
    std::fprintf(stderr, "shadelab-mesa: %s (%s) wrote %s\n", oracle::mesaDescription().c_str(),
                 method.c_str(), output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadelab-mesa: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
