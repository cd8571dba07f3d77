// shadelab verify SCENE IMAGE: is IMAGE a legitimate GL 2.1 rendering of SCENE with the given
// method, and if not, what went wrong. Everything is computed by src/analysis/verify/; this
// file reads the image (converting it as diff does: --flip-y, --channels, --input-srgb),
// prints, writes the JSON and the heatmap, and sets the exit code.
//
// Exit codes: 0 conformant, 1 conformant only within --tolerate, 2 not conformant (or bad
// input: a bad option, a broken scene), 3 IMAGE has fewer than three channels, or more
// without --channels RGB, 4 IMAGE cannot be read. The image's size is the render size.
#include <cstdio>
#include <memory>

#include "src/analysis/compare/heatmap.h"
#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/verify/verify.h"
#include "src/cli/commands.h"
#include "src/core/image/image_io.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct VerifyArgs {
  std::string scene, image, method, json, heatmap, camera, sceneState, channels = "all",
                                                                       envelope = "traversal";
  int spp = 1, threads = 0, top = 5;
  long minSupport = verify::kDefaultMinSupport;
  double tolerate = 0.0;
  bool flipY = false, inputSrgb = false, allowAffine = false, noDiagnosis = false, quiet = false,
       noFloatError = false;
};

int run(const VerifyArgs& a) {
  verify::VerifyOptions options;
  options.envelope.method = render::parseMethod(a.method);
  options.envelope.spp = a.spp;
  options.envelope.threads = a.threads;
  options.envelope.allowAffine = a.allowAffine;
  options.envelope.kind = verify::parseEnvelopeKind(a.envelope);
  options.envelope.floatPipeline = !a.noFloatError;
  options.envelope.progress = !a.quiet;
  options.tolerancePercent = a.tolerate;
  options.diagnose = !a.noDiagnosis;
  options.diagnosis.minSupport = a.minSupport;
  verify::validateDiagnosisRule(options.diagnosis);
  if (!(a.tolerate >= 0.0 && a.tolerate <= 100.0))
    throw InputError("", "--tolerate", "must be a percentage from 0 to 100");
  if (a.channels != "all" && a.channels != "RGB")
    throw InputError("", "--channels", "'" + a.channels + "': use all (R, G, B only) or RGB (drop alpha)");

  stopAfterValidation();
  Image image;
  try {
    image = readImage(a.image);
  } catch (const InputError& e) {
    std::fprintf(stderr, "shadelab verify: error: %s\n", e.what());
    return 4;
  }
  if (a.channels == "RGB") {
    if (image.channels() < 3) {
      std::fprintf(stderr, "shadelab verify: error: %s has %d channel(s); verify needs R, G, B\n",
                   a.image.c_str(), image.channels());
      return 3;
    }
    image = compare::colourChannels(image, a.image);
  } else if (image.channels() != 3) {
    std::fprintf(
        stderr,
        "shadelab verify: error: %s has %d channel(s); verify judges R, G, B: pass --channels RGB to "
        "drop an alpha channel\n",
        a.image.c_str(), image.channels());
    return 3;
  }
  if (a.flipY) compare::flipRows(image);
  if (a.inputSrgb) compare::decodeSrgb(image);
  options.envelope.viewport = Viewport{image.width(), image.height()};
  verify::validateEnvelopeOptions(options.envelope);

  auto threads = limitThreads(a.threads);
  LoadOptions load;
  load.cameraName = a.camera;
  load.viewport = options.envelope.viewport;
  load.sceneStatePath = a.sceneState;
  const Scene scene = loadScene(a.scene, load);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "shadelab: warning: %s\n", w.c_str());
  const verify::SceneReloader reload = [load,
                                        path = a.scene](const std::function<void(SceneState&)>& adjust) {
    LoadOptions again = load;
    again.adjustState = adjust;
    return loadScene(path, again);
  };

  const verify::VerifyResult result = verify::verifyImage(scene, reload, options, image);
  if (!a.quiet) std::fputs(verify::describe(result, options).c_str(), stdout);
  if (!a.heatmap.empty()) {
    compare::HeatmapOptions h;
    h.title = "8-bit steps outside the GL envelope";
    const Image map =
        compare::renderHeatmap(verify::excessImage(result.verdict, image.width(), image.height()), h);
    writeImage(a.heatmap, map);
  }
  if (!a.json.empty())
    writeTextFileAtomically(a.json, verify::toJson(result, options, a.scene, a.image).dump(2) + "\n");
  return verify::exitCode(result.verdict.outcome);
}

}  // namespace

void addVerifyCommand(CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Judge another renderer's image of SCENE: is every pixel a value a conforming OpenGL 2.1 "
      "implementation "
      "may produce with this method (exit 0), and if not, which known mistake explains it (exit 2)");
  cmd->add_option("scene", a->scene, kSceneFileHelp)->required();
  cmd->add_option("image", a->image,
                  "The image to judge (PNG 8 or 16 bit, EXR, ...); its size is the render size")
      ->required();
  cmd->add_option("--method", a->method, "The method the image was drawn with: flat | gouraud | phong")
      ->required()
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  cmd->add_option("--spp", a->spp, "Samples per pixel the image was drawn with (1, or k*k box-filtered)")
      ->capture_default_str();
  cmd->add_option("--camera", a->camera,
                  "Camera node name (default: the first camera depth-first; with --scene-state, a camera of "
                  "that file)");
  cmd->add_option("--scene-state", a->sceneState, kSceneStateHelp);
  cmd->add_option("--threads", a->threads, "0 = all cores; the verdict is identical for any count")
      ->capture_default_str();
  cmd->add_option("--tolerate", a->tolerate,
                  "Percentage of violating pixels still accepted (exit 1 instead of 2)")
      ->capture_default_str();
  cmd->add_option("--json", a->json, "Write the verdict and the diagnosis as JSON");
  cmd->add_option("--heatmap", a->heatmap,
                  "Write a heatmap of the violations (8-bit steps outside the envelope)");
  cmd->add_flag("--allow-affine", a->allowAffine,
                "Also accept screen-space colour interpolation (GL_PERSPECTIVE_CORRECTION_HINT GL_FASTEST)");
  cmd->add_option("--envelope", a->envelope,
                  "How the envelope is built: traversal (every primitive within the snapping radius of each "
                  "sample, in one pass) or renders (the earlier four moved renders, for comparison)")
      ->capture_default_str()
      ->check(CLI::IsMember({"traversal", "renders"}));
  cmd->add_flag("--no-float-error", a->noFloatError,
                "Do not widen the envelope for float32 vertex arithmetic (for renderers that transform in "
                "double precision)");
  cmd->add_flag("--no-diagnosis", a->noDiagnosis,
                "Only the verdict: do not render the catalogue of mistakes");
  cmd->add_option(
         "--min-support", a->minSupport,
         "Fewest violating pixels a diagnosis may rest on: with fewer, or when no catalogue entry explains "
         "that many, the diagnosis says there is not enough evidence (an entry is named only when the image "
         "also agrees with it at three quarters of the pixels it changes)")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing; the exit code is the verdict");
  auto* in = cmd->add_option_group("input", "Images from GPUs and browsers (as diff)");
  in->add_flag("--flip-y", a->flipY, "IMAGE's rows are bottom-first (glReadPixels order): flip it first");
  in->add_option("--channels", a->channels, "all (the image must be RGB) or RGB (drop alpha)")
      ->capture_default_str();
  in->add_flag("--input-srgb", a->inputSrgb, "IMAGE is sRGB-encoded: decode it to linear first");
  cmd->callback([a, &result] { result.exitCode = run(*a); });
}

}  // namespace shadelab::cli
