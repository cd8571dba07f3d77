// shadelab-gl: a scene drawn through the system's OpenGL driver (headless EGL, src/gl/egl_context.h)
// with OpenGL 2.1 fixed-function state exactly as docs/SCENE_FORMAT.md maps it
// (src/gl/scene_draw.h), written as a top-down RGB PNG for `shadelab verify` or `shadelab suite
// run --renderer gl` (docs/SUITE.md).
//
//   shadelab-gl SCENE -o OUT.png [--size WxH] [--method flat|gouraud] [--camera NAME]
//               [--scene-state FILE] [--egl auto|surfaceless|device|default]
//               [--transforms eye|application] [--polygons polygon|triangles] [--repeat N]
//   shadelab-gl --caselist FILE -o DIR     every case of a caselist (src/core/scene/caselist.h)
//                                          into DIR/NAME.png, in one process and one context
//
// It prints GL_VENDOR, GL_RENDERER and GL_VERSION, then one line per image written.
// Exit codes: 0 every image written; 1 (batch) some cases could not be drawn, each named on
// stderr with why (the others are written); 2 bad input, a scene GL cannot draw (single
// scene), or no EGL on this machine (one line saying why).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "src/core/image/image_io.h"
#include "src/core/scene/caselist.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "src/core/util/frame_times.h"
#include "src/gl/egl_context.h"
#include "src/gl/scene_draw.h"

namespace shadelab {
namespace {

struct Options {
  std::string scene, output, size = "512x512", method = "gouraud", camera, sceneState, caselist;
  std::string egl = "auto", transforms = "eye", polygons = "polygon";
  int repeat = 0;
  bool quiet = false;
};

Viewport parseSize(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 || h < 1 || w > 16384 ||
      h > 16384)
    throw InputError("", "--size", "'" + s + "' is not WIDTHxHEIGHT with sides from 1 to 16384");
  return {w, h};
}

std::string errorLine(const std::exception& e) {
  if (const auto* in = dynamic_cast<const InputError*>(&e)) {
    std::string s;
    if (!in->file().empty()) s += in->file() + ": ";
    if (!in->where().empty()) s += in->where() + ": ";
    return s + in->problem();
  }
  return e.what();
}

// One scene into `out`, in the current context resized to `size`.
void drawOne(gl::EglContext& context, const std::string& scenePath, const std::string& out, Viewport size,
             bool flat, const Options& o, int repeat) {
  LoadOptions load;
  load.cameraName = o.camera;
  load.viewport = size;
  load.sceneStatePath = o.sceneState;
  const Scene scene = loadScene(scenePath, load);
  context.resize(size);
  gl::DrawOptions draw;
  draw.flat = flat;
  draw.transforms = o.transforms == "application" ? gl::Transforms::Application : gl::Transforms::EyeSpace;
  draw.polygonsAsTriangles = o.polygons == "triangles";
  gl::setUpState(scene, size, draw);
  if (repeat > 0) {
    gl::BufferCache cache;
    std::vector<double> seconds;
    for (int f = 0; f < repeat; ++f) {
      const auto start = std::chrono::steady_clock::now();
      gl::drawFrame(scene, draw, &cache);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::fprintf(stderr, "shadelab-gl: %s\n", describeFrameTimes(seconds).c_str());
    writeImage(out, gl::readColor(size));
    return;
  }
  gl::drawFrame(scene, draw);
  writeImage(out, gl::readColor(size));
}

int run(const Options& o) {
  if (o.method != "flat" && o.method != "gouraud")
    throw InputError("", "--method", "'" + o.method + "': GL draws flat or gouraud (Phong is not fixed-function)");
  gl::EglPlatform platform{};
  if (!gl::parseEglPlatform(o.egl, &platform))
    throw InputError("", "--egl", "'" + o.egl + "': choose auto, surfaceless, device or default");
  if (o.repeat > 0 && o.transforms != "eye")
    throw InputError("", "--repeat", "frames are drawn from eye-space buffers only: drop --transforms");
  if (o.caselist.empty() == o.scene.empty())
    throw InputError("", "SCENE", o.scene.empty() ? "give a SCENE file or --caselist FILE"
                                                  : "give a SCENE file or --caselist FILE, not both");
  const Viewport size = parseSize(o.size);
  Caselist list;
  if (!o.caselist.empty()) {
    list = readCaselist(o.caselist);
    std::error_code ec;
    std::filesystem::create_directories(o.output, ec);
    if (!std::filesystem::is_directory(o.output))
      throw InputError(o.output, "-o", "cannot create the output folder (" + ec.message() + ")");
  }

  // Before any context: a machine without EGL says so in one line (exit 2, caught in main).
  gl::EglContext context(platform, list.cases.empty() ? size : Viewport{list.cases[0].width, list.cases[0].height});
  const gl::DriverStrings driver = gl::driverStrings();
  std::printf("GL_VENDOR: %s\nGL_RENDERER: %s\nGL_VERSION: %s\nEGL platform: %s\n", driver.vendor.c_str(),
              driver.renderer.c_str(), driver.version.c_str(), context.platformDescription().c_str());
  std::fflush(stdout);

  if (o.caselist.empty()) {
    drawOne(context, o.scene, o.output, size, o.method == "flat", o, o.repeat);
    if (!o.quiet) std::printf("wrote %s\n", o.output.c_str());
    return 0;
  }
  int failed = 0;
  for (const SuiteCase& c : list.cases) {
    const std::string out = (std::filesystem::path(o.output) / (c.name + ".png")).string();
    try {
      drawOne(context, c.scenePath, out, {c.width, c.height}, c.method == "flat", o, 0);
      if (!o.quiet) std::printf("wrote %s\n", out.c_str());
    } catch (const gl::EglUnavailable&) {
      throw;
    } catch (const std::exception& e) {
      ++failed;
      std::fprintf(stderr, "shadelab-gl: %s: case %s (line %d): %s\n", list.path.c_str(), c.name.c_str(), c.line,
                   errorLine(e).c_str());
    }
    std::fflush(stdout);
  }
  if (failed)
    std::fprintf(stderr, "shadelab-gl: %d of %zu cases not drawn\n", failed, list.cases.size());
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace shadelab

int main(int argc, char** argv) {
  using namespace shadelab;
  Options o;
  CLI::App app{
      "Draw a scene through this machine's OpenGL driver (headless EGL) with OpenGL 2.1 fixed-function state "
      "as docs/SCENE_FORMAT.md maps it, and write a top-down RGB PNG. GALLIUM_DRIVER=softpipe (or llvmpipe) "
      "picks Mesa's software driver.",
      "shadelab-gl"};
  app.add_option("scene", o.scene,
                 "Scene file: .gltf or .glb (docs/SCENE_FORMAT.md), or a mesh .obj, .ply, .stl, .off with "
                 "--scene-state (docs/MESH_INPUT.md)");
  app.add_option("-o,--output", o.output, "The PNG to write; with --caselist, the folder of NAME.png files")
      ->required();
  app.add_option("--caselist", o.caselist,
                 "Draw every case of this caselist (docs/SUITE.md) in one process and one context, each at its "
                 "size and method");
  app.add_option("--size", o.size, "Image size WIDTHxHEIGHT (single scene)")->capture_default_str();
  app.add_option("--method", o.method, "flat (GL_FLAT) or gouraud (GL_SMOOTH) (single scene)")
      ->capture_default_str();
  app.add_option("--camera", o.camera, "Camera node name (default: the first camera depth-first)");
  app.add_option("--scene-state", o.sceneState,
                 "A .gltf/.glb whose camera, lights, scene state and first material replace the scene's "
                 "(docs/MESH_INPUT.md)");
  app.add_option("--egl", o.egl,
                 "EGL platform: auto (surfaceless, then device, then default), surfaceless (Mesa), device "
                 "(NVIDIA and other vendors), default (eglGetDisplay)")
      ->capture_default_str();
  app.add_option("--transforms", o.transforms,
                 "eye: eye-space geometry under the identity modelview; application: model-space meshes under "
                 "the view and model matrices, as an application draws")
      ->capture_default_str();
  app.add_option("--polygons", o.polygons, "polygon: the polygons extension's polygons as GL_POLYGON; triangles: "
                                           "their fan triangles")
      ->check(CLI::IsMember({"polygon", "triangles"}))
      ->capture_default_str();
  app.add_option("--repeat", o.repeat,
                 "Draw N frames in one context from vertex buffer objects and print their times (single scene)")
      ->check(CLI::Range(1, 100000));
  app.add_flag("-q,--quiet", o.quiet, "Print only the driver's strings and errors");
  app.footer(
      "Exit codes: 0 every image written; 1 some cases of a caselist not drawn (named on stderr); 2 bad input, "
      "a scene GL cannot draw, or no EGL on this machine.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
  }
  try {
    return run(o);
  } catch (const gl::EglUnavailable& e) {
    std::fprintf(stderr, "shadelab-gl: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shadelab-gl: error: %s\n", errorLine(e).c_str());
    return 2;
  }
}
