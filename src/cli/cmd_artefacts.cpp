// shadelab artefacts KIND -o DIR: renders one classic artefact of interpolated shading against
// the ground truth and measures it (artefacts/artefact_runs.h). Writes DIR/KIND.json, the
// scenes and images behind the numbers, and prints a short table. The render parameters
// (--size, --threads: render::validate's limits, as `shadelab render`) and the kind's options
// are validated before the output folder is created or anything is rendered. A kind that ran
// but could not measure (tvertex: a seam too short in the image to sample) exits 2 after
// writing KIND.json, which says so.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include "src/analysis/artefacts/artefact_runs.h"
#include "src/cli/commands.h"
#include "src/analysis/generate/options.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct ArtefactsArgs {
  std::string kind, output, size = "256x256";
  int threads = 0;
  bool noImages = false;
  // perspective
  std::string lengths;
  double cameraHeight = 1.0, cameraBack = 0.5;
  // orientation
  int angles = 12;
  std::string values;
  // silhouette
  std::string segments;
  // highlight
  std::string shininess;
  // machband
  int machSegments = 12;
  double rowOffset = 0.3, dogSigma = 1.5;
  // normals
  int quads = 8;
  double depth = 0.25;
  // fog
  std::string yaw, fogRange;
  // attenuation
  std::string cells, attenuation;
  double lightHeight = 0.4;
  // tvertex
  double tPosition = 0.5, cameraRoll = 0.0;
  int subpixelBits = 8;
  // Each kind-specific option and the kinds it applies to, to refuse the others' options.
  std::vector<std::pair<CLI::Option*, std::vector<std::string>>> kindOptions;
};

std::string kindList() {
  std::string s;
  for (const std::string& k : artefacts::artefactKinds()) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// Returns the exit code: Failure when the kind could not measure what it is for (tvertex: a
// seam that is not measurable), after KIND.json and the table say so.
ExitCode run(const ArtefactsArgs& a) {
  bool known = false;
  for (const std::string& k : artefacts::artefactKinds()) known = known || k == a.kind;
  if (!known) throw InputError("", "KIND", "unknown kind '" + a.kind + "'; choose one of: " + kindList());
  for (const auto& [option, kinds] : a.kindOptions) {
    if (option->count() == 0 || std::find(kinds.begin(), kinds.end(), a.kind) != kinds.end()) continue;
    std::string list;
    for (const std::string& k : kinds) list += (list.empty() ? "" : " and ") + k;
    throw InputError("", option->get_name(), "applies to " + list + " only, not to " + a.kind + "; drop it");
  }
  // The render parameters first, with the limits of `shadelab render` (render::validate).
  artefacts::RunContext context;
  context.viewport = parseSize(a.size);
  context.threads = a.threads;
  context.writeImages = !a.noImages;
  context.outDir = a.output;
  artefacts::validate(context);

  nlohmann::json j;
  std::string table, notMeasured;
  // The kind's options are validated whole with the context before the output folder exists:
  // bad input leaves nothing behind.
  auto measure = [&](const auto& options, auto runKind) {
    artefacts::validate(options, context);
    stopAfterValidation();
    std::error_code ec;
    std::filesystem::create_directories(a.output, ec);
    if (!std::filesystem::is_directory(a.output))
      throw InputError(a.output, "-o", "cannot create the output folder: " + ec.message());
    auto limit = limitThreads(a.threads);
    const auto r = runKind(options, context);
    j = r.toJson();
    table = r.table();
  };
  if (a.kind == "perspective") {
    artefacts::PerspectiveOptions o;
    if (!a.lengths.empty()) o.lengths = generate::parseNumberList(a.lengths, "--lengths");
    o.cameraHeight = a.cameraHeight;
    o.cameraBack = a.cameraBack;
    measure(o, artefacts::runPerspective);
  } else if (a.kind == "orientation") {
    artefacts::OrientationOptions o;
    o.angles = a.angles;
    if (!a.values.empty()) o.values = generate::parseNumberList(a.values, "--values");
    measure(o, artefacts::runOrientation);
  } else if (a.kind == "silhouette") {
    artefacts::SilhouetteOptions o;
    if (!a.segments.empty()) o.segments = parseWholeNumberList(a.segments, "--segments", 1);
    measure(o, artefacts::runSilhouette);
  } else if (a.kind == "highlight") {
    artefacts::HighlightOptions o;
    if (!a.segments.empty()) o.segments = parseWholeNumberList(a.segments, "--segments", 1);
    if (!a.shininess.empty()) o.shininess = generate::parseNumberList(a.shininess, "--shininess");
    measure(o, artefacts::runHighlight);
  } else if (a.kind == "machband") {
    artefacts::MachbandOptions o;
    o.segments = a.machSegments;
    o.rowOffset = a.rowOffset;
    o.dogSigma = a.dogSigma;
    measure(o, artefacts::runMachband);
  } else if (a.kind == "normals") {
    artefacts::NormalsOptions o;
    o.quads = a.quads;
    o.depth = a.depth;
    measure(o, artefacts::runNormals);
  } else if (a.kind == "fog") {
    artefacts::FogOptions o;
    if (!a.yaw.empty()) o.yawDegrees = generate::parseNumberList(a.yaw, "--yaw");
    if (!a.fogRange.empty()) {
      const auto v = generate::parseNumberList(a.fogRange, "--fog-range", 2, "2,8");
      o.start = v[0], o.end = v[1];
    }
    measure(o, artefacts::runFog);
  } else if (a.kind == "attenuation") {
    artefacts::AttenuationOptions o;
    if (!a.cells.empty()) o.cells = parseWholeNumberList(a.cells, "--cells", 1);
    if (!a.attenuation.empty())
      o.attenuation = generate::parseVec3(a.attenuation, "--attenuation", "0.2,0,2");
    o.lightHeight = a.lightHeight;
    measure(o, artefacts::runAttenuation);
  } else if (a.kind == "tvertex") {
    artefacts::TVertexRunOptions o;
    o.tPosition = a.tPosition;
    o.subpixelBits = a.subpixelBits;
    o.cameraRollDegrees = a.cameraRoll;
    measure(o, artefacts::runTVertex);
    if (!j["seam"]["measurable"].get<bool>())
      notMeasured = "the seam is not measurable: " + std::to_string(j["seam"]["samples"].get<int>()) +
                    " samples along it (need " + std::to_string(artefacts::kMinSeamSamples) +
                    "); a larger --size shows more of it";
  }
  j["size"] = {context.viewport.width, context.viewport.height};
  const std::string path = (std::filesystem::path(a.output) / (a.kind + ".json")).string();
  writeTextFileAtomically(path, j.dump(2) + "\n");
  std::printf("%s", table.c_str());
  std::printf("wrote %s\n", path.c_str());
  if (notMeasured.empty()) return ExitCode::Ok;
  std::fprintf(stderr, "shadelab artefacts: error: %s: %s\n", a.kind.c_str(), notMeasured.c_str());
  return ExitCode::Failure;
}

}  // namespace

void addArtefactsCommand(CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<ArtefactsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "artefacts", "Measure a classic artefact of interpolated shading against the ground truth");
  cmd->add_option("kind", a->kind, "What to measure: " + kindList())->required();
  cmd->add_option("-o,--output", a->output, "Output folder (created): KIND.json, scenes, images")->required();
  cmd->add_option("--size", a->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_flag("--no-images", a->noImages, "Write only KIND.json and the scenes");
  auto* p = cmd->add_option_group("perspective");
  a->kindOptions.push_back(
      {p->add_option("--lengths", a->lengths, "Floor lengths, comma-separated (default 0.5,1,2,4,8,16)"),
       {"perspective"}});
  a->kindOptions.push_back(
      {p->add_option("--camera-height", a->cameraHeight, "Eye height over the floor's near edge")
           ->capture_default_str(),
       {"perspective"}});
  a->kindOptions.push_back({p->add_option("--camera-back", a->cameraBack, "Eye distance behind the near edge")
                                ->capture_default_str(),
                            {"perspective"}});
  auto* o = cmd->add_option_group("orientation");
  a->kindOptions.push_back({o->add_option("--angles", a->angles, "Number of rotations over [0, 180) degrees")
                                ->capture_default_str(),
                            {"orientation"}});
  a->kindOptions.push_back(
      {o->add_option("--values", a->values, "The quad's four vertex values (default 1,0,1,0)"),
       {"orientation"}});
  auto* si = cmd->add_option_group("silhouette");
  a->kindOptions.push_back(
      {si->add_option("--segments", a->segments,
                      "Sphere tessellations (silhouette default 6,8,12,16,24,32,48,64; highlight 8,16,32)"),
       {"silhouette", "highlight"}});
  auto* hi = cmd->add_option_group("highlight");
  a->kindOptions.push_back(
      {hi->add_option("--shininess", a->shininess, "Specular exponents (default 10,50,200)"), {"highlight"}});
  auto* t = cmd->add_option_group("tvertex");
  a->kindOptions.push_back(
      {t->add_option("--t-position", a->tPosition, "Where the T vertex lies on the edge, (0, 1)")
           ->capture_default_str(),
       {"tvertex"}});
  a->kindOptions.push_back({t->add_option("--subpixel-bits", a->subpixelBits,
                                          "Rasterizer vertex snapping bits (0 to 16, as render)")
                                ->capture_default_str(),
                            {"tvertex"}});
  a->kindOptions.push_back({t->add_option("--camera-roll", a->cameraRoll,
                                          "Roll of the camera (degrees): the seam off the pixel rows")
                                ->capture_default_str(),
                            {"tvertex"}});
  auto* mb = cmd->add_option_group("machband");
  a->kindOptions.push_back(
      {mb->add_option("--sphere-segments", a->machSegments, "Sphere tessellation")->capture_default_str(),
       {"machband"}});
  a->kindOptions.push_back(
      {mb->add_option("--row-offset", a->rowOffset, "Profile row above the centre, in projected radii")
           ->capture_default_str(),
       {"machband"}});
  a->kindOptions.push_back(
      {mb->add_option("--dog-sigma", a->dogSigma, "Difference-of-Gaussians sigma (pixels)")
           ->capture_default_str(),
       {"machband"}});
  auto* nm = cmd->add_option_group("normals");
  a->kindOptions.push_back(
      {nm->add_option("--quads", a->quads, "Facets of the strip")->capture_default_str(), {"normals"}});
  a->kindOptions.push_back(
      {nm->add_option("--depth", a->depth, "Ridge height of the strip")->capture_default_str(), {"normals"}});
  auto* fg = cmd->add_option_group("fog");
  a->kindOptions.push_back(
      {fg->add_option("--yaw", a->yaw, "Camera yaw angles in degrees (default 0,10,20,30)"), {"fog"}});
  a->kindOptions.push_back(
      {fg->add_option("--fog-range", a->fogRange, "Linear fog start,end (default 2,8)"), {"fog"}});
  auto* at = cmd->add_option_group("attenuation");
  a->kindOptions.push_back(
      {at->add_option("--cells", a->cells, "Grid resolutions (default 2,4,8,16)"), {"attenuation"}});
  a->kindOptions.push_back(
      {at->add_option("--attenuation", a->attenuation, "k0,k1,k2 (default 0.2,0,2)"), {"attenuation"}});
  a->kindOptions.push_back(
      {at->add_option("--light-height", a->lightHeight, "Point light height over the plane")
           ->capture_default_str(),
       {"attenuation"}});
  cmd->callback([a, &result] { result.exitCode = int(run(*a)); });
}

}  // namespace shadelab::cli
