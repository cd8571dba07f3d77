// shadelab report [SCENE ...] -o DIR: the comparison report of src/analysis/report/report.h (one
// HTML page per scene with the artefact figures that apply to it, the artefacts page, an index,
// README.md). No scene: the default sphere gallery. Every option, render request and scene is
// checked before anything renders (report_summary.h planReport).
#include <cstdio>

#include "src/cli/commands.h"
#include "src/analysis/generate/options.h"
#include "src/analysis/report/report.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct ReportArgs {
  std::vector<std::string> scenes;
  std::string output, sceneState, size = "256x256", tessellations = "8,16,32", sweepSpp = "1,4";
  int referenceSpp = 16, spp = 1, threads = 0, sweepRepeat = 5;
  bool noTradeoff = false, noArtefacts = false, quiet = false;
};

}  // namespace

void addReportCommand(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report",
                                     "HTML + Markdown comparison report: ground truth, flat, Gouraud, Phong, "
                                     "heatmaps, metrics, plots, artefacts");
  cmd->add_option("scenes", args->scenes,
                  "Scene files (.gltf/.glb, or meshes .obj/.ply/.stl/.off: docs/MESH_INPUT.md) and/or "
                  "sphere-gallery (the generated spheres at --tessellations, with "
                  "the gallery's trade-off plots); none: sphere-gallery");
  cmd->add_option(
         "-o,--output", args->output,
         "Output folder, written whole: a new folder, an empty one, or an earlier report (replaced; a run "
         "that fails leaves it as it was)")
      ->required();
  cmd->add_option("--size", args->size, "Image size WxH (default 256x256)");
  cmd->add_option(
      "--scene-state", args->sceneState,
      std::string(kSceneStateHelp) + "; applied to each scene file, not to the generated spheres");
  cmd->add_option("--tessellations", args->tessellations,
                  "Segment counts: the sphere gallery's spheres, and a file's exact surfaces re-tessellated "
                  "in its trade-off sweep (default 8,16,32)");
  cmd->add_option("--reference-spp", args->referenceSpp, "Ground truth samples per pixel (default 16)");
  cmd->add_option("--spp", args->spp, "Rasterizer samples per pixel (default 1)");
  cmd->add_option("--sweep-spp", args->sweepSpp,
                  "Samples per pixel list of the trade-off sweep (default 1,4)");
  cmd->add_option("--sweep-repeat", args->sweepRepeat,
                  "Timed runs per choice of the trade-off sweep: the median is the cost, min..max the error "
                  "bar (default 5)");
  cmd->add_flag("--no-tradeoff", args->noTradeoff, "Skip the trade-off sweep and its plots");
  cmd->add_flag("--no-artefacts", args->noArtefacts,
                "Skip the artefacts page (artefacts.html, DIR/artefacts/: the perspective, orientation and "
                "silhouette runs at --size with their SVG plots); the per-scene artefact figures stay");
  cmd->add_option("--threads", args->threads, "Threads (default: all cores)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines on stderr");
  cmd->callback([args, &result] {
    auto threads = limitThreads(args->threads);
    report::ReportOptions o;
    o.viewport = parseSize(args->size);
    o.galleryTessellations = parseWholeNumberList(args->tessellations, "--tessellations", 3);
    o.referenceSpp = args->referenceSpp;
    o.spp = args->spp;
    o.threads = args->threads;
    o.sceneStatePath = args->sceneState;
    o.sweep.spps = parseWholeNumberList(args->sweepSpp, "--sweep-spp", 1);
    o.sweep.repeat = args->sweepRepeat;
    o.tradeoff = !args->noTradeoff;
    o.artefacts = !args->noArtefacts;
    stopAfterValidation();
    const report::ReportSummary s =
        report::writeReport(args->scenes, args->output, o, [&](const std::string& line) {
          if (!args->quiet) std::fprintf(stderr, "report: %s\n", line.c_str());
        });
    std::printf("report: %zu scene page(s), %s/index.html, %s/README.md (%.1f s)\n", s.pages.size(),
                args->output.c_str(), args->output.c_str(), s.seconds);
    if (s.artefacts.ran)
      std::printf("report: artefacts page %s/%s (%.1f s of the total)\n", args->output.c_str(),
                  s.artefacts.html.c_str(), s.artefacts.seconds);
    result.exitCode = 0;
  });
}

}  // namespace shadelab::cli
