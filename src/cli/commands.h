// The subcommands of `shadelab`. Each file cmd_<name>.cpp registers one subcommand on the app
// and runs it from its callback; the command only parses options, calls the libraries and
// prints. app.cpp turns exceptions into messages and exit codes:
//   InputError -> "shadelab <cmd>: error: <file>: <json path>: <what>", exit 2
//   other std::exception -> the same, exit 2
// Commands with richer codes (diff: idiff's 0..4) set CommandResult::exitCode themselves.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "src/core/camera/camera.h"
#include "src/core/scene/scene.h"
#include "src/render/render.h"

namespace shadelab::cli {

struct CommandResult {
  int exitCode = 0;
};

void addSceneCommand(CLI::App& app, CommandResult& result);
// `scene wrap MESH`: a user's mesh with the kinds' options (cmd_scene_wrap.cpp).
void addSceneWrapCommand(CLI::App* scene, CommandResult& result);
void addInspectCommand(CLI::App& app, CommandResult& result);
void addRenderCommand(CLI::App& app, CommandResult& result);
// idiff's single-dash option names (-fail, -o, -abs, -scale, ...) rewritten to shadelab diff's
// for a "diff" command line (argv[1] == "diff"); any other command line is returned unchanged.
std::vector<std::string> idiffSpellings(std::vector<std::string> args);
void addDiffCommand(CLI::App& app, CommandResult& result);
void addArtefactsCommand(CLI::App& app, CommandResult& result);
void addReportCommand(CLI::App& app, CommandResult& result);
void addTradeoffCommand(CLI::App& app, CommandResult& result);
void addVerifyCommand(CLI::App& app, CommandResult& result);
// `suite`: the parent of the conformance-suite commands (cmd_suite.cpp).
void addSuiteCommand(CLI::App& app, CommandResult& result);
// `suite generate -o DIR`: writes the corpus (cmd_suite_generate.cpp).
void addSuiteGenerateCommand(CLI::App* suite, CommandResult& result);
// `suite run CASELIST -o RESULTS` and `suite merge DIR... -o ALL` (cmd_suite_run.cpp).
void addSuiteRunCommands(CLI::App* suite, CommandResult& result);

// Options every rendering command shares. The scene help text of every command that loads one.
inline constexpr const char* kSceneFileHelp =
    "Scene file: .gltf or .glb (docs/SCENE_FORMAT.md), or a mesh .obj, .ply, .stl, .off (docs/MESH_INPUT.md)";
inline constexpr const char* kSceneStateHelp =
    "A .gltf/.glb whose camera (--camera or the first), lights, scene state and, for a mesh file, first "
    "material are used instead of the scene's own; its meshes are ignored (docs/MESH_INPUT.md)";
struct ViewOptions {
  std::string size = "512x512";
  std::string camera;
  std::string sceneState{};  // --scene-state: LoadOptions::sceneStatePath
  int threads = 0;
};
void addViewOptions(CLI::App* command, ViewOptions& view);

// The rasterizer's options, as render and inspect share them: --interp, --eval, --polygons,
// --subpixel-bits, --edge-ownership, --fog-interpolation, --window-offset. add() declares them
// on a command's option group; apply() sets on a request those the command line gave
// (throwing InputError for a malformed --window-offset), leaving the others to the default.
class RasterFlags {
 public:
  void add(CLI::Option_group* group);
  void apply(render::RasterSettings& settings) const;

  std::string interp = "perspective", eval = "incremental", polygons = "native";
  int subpixelBits = 8;
  std::string ownership = "left-bottom", fogInterpolation = "coordinate", windowOffset;

 private:
  CLI::Option *interp_ = nullptr, *eval_ = nullptr, *polygons_ = nullptr, *subpixelBits_ = nullptr,
              *ownership_ = nullptr, *fogInterpolation_ = nullptr, *windowOffset_ = nullptr;
};

// "WxH" -> Viewport; throws InputError naming `option`.
Viewport parseSize(const std::string& text, const std::string& option = "--size");

// "8,16,32" -> {8, 16, 32}: whole numbers >= minimum; throws InputError naming `option`.
std::vector<int> parseWholeNumberList(const std::string& text, const std::string& option, int minimum);

// Loads a scene for a command, printing the loader's warnings to stderr.
Scene loadSceneForCommand(const std::string& path, const ViewOptions& view);

// In app.h's RunMode::ParseOnly, ends the command here (app.cpp then exits 0); otherwise does
// nothing. Each command calls it once its options are validated, before it reads or writes a file.
void stopAfterValidation();

// Limits TBB to n threads for the command's lifetime (n <= 0: no limit).
std::shared_ptr<void> limitThreads(int n);

}  // namespace shadelab::cli
