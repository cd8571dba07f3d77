// shadelab tradeoff SCENE...: the cost-accuracy sweep of report/tradeoff.h. Parses, runs one
// sweep per scene (the name `sphere-gallery` is the generated sphere at --tessellations; a
// file is swept at its own mesh and its declared surfaces re-tessellated at --tessellations),
// prints the table and Pareto front, and writes the JSON and SVG atomically. Everything the
// sweeps need is checked before the first render: every render request (validateTradeoff:
// size, --spp, --reference-spp, --threads), and every scene file (it exists and loads).
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "src/cli/commands.h"
#include "src/analysis/generate/options.h"
#include "src/analysis/report/tradeoff.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct TradeoffArgs {
  std::vector<std::string> scenes;
  std::string size = "256x256", sceneState;
  std::string tessellations = "8,16,32,64", spps = "1,4", methods;
  int repeat = 5, referenceSpp = 16, threads = 0;
  std::string json, svg;
  bool quiet = false, noRetessellate = false;
};

std::string svgPathFor(const std::string& svg, std::size_t index, std::size_t count) {
  if (count == 1) return svg;
  std::filesystem::path p(svg);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(index + 1) + p.extension().string()))
      .string();
}

}  // namespace

void addTradeoffCommand(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<TradeoffArgs>();
  CLI::App* cmd = app.add_subcommand("tradeoff",
                                     "Sweep method x tessellation x spp x precision; time and error against "
                                     "an exact high-spp trace; Pareto front");
  cmd->add_option("scenes", args->scenes,
                  "Scene files (.gltf/.glb, or meshes .obj/.ply/.stl/.off: docs/MESH_INPUT.md), or "
                  "sphere-gallery (the generated sphere at --tessellations)")
      ->required();
  cmd->add_option("--size", args->size, "Image size WxH (default 256x256)");
  cmd->add_option(
      "--scene-state", args->sceneState,
      std::string(kSceneStateHelp) + "; applied to each scene file, not to the generated spheres");
  cmd->add_option(
      "--tessellations", args->tessellations,
      "Segment counts N: the sphere-gallery's spheres (rings N/2), and a file's sphere, cylinder and torus "
      "surfaces re-tessellated (default 8,16,32,64)");
  cmd->add_flag("--no-retessellate", args->noRetessellate, "Sweep a file at its own tessellation only");
  cmd->add_option("--spp", args->spps, "Samples per pixel list, default 1,4");
  cmd->add_option("--methods", args->methods,
                  "Subset of flat,gouraud,phong,trace-mesh,trace-exact (default all)");
  cmd->add_option("--repeat", args->repeat,
                  "Timed runs per choice: the median is the cost, min..max the error bar (default 5)");
  cmd->add_option("--reference-spp", args->referenceSpp,
                  "Samples per pixel of the exact reference trace (default 16)");
  cmd->add_option("--threads", args->threads, "Threads (default: all cores)");
  cmd->add_option("--json", args->json, "Write every point and the front as JSON");
  cmd->add_option("--svg", args->svg,
                  "Write the time-error plot (several scenes: OUT-1.svg, OUT-2.svg, ...)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines on stderr");
  cmd->callback([args, &result] {
    report::TradeoffOptions o;
    o.viewport = parseSize(args->size);
    o.tessellations = parseWholeNumberList(args->tessellations, "--tessellations", 3);
    o.spps = parseWholeNumberList(args->spps, "--spp", 1);
    if (!args->methods.empty()) {
      o.methods.clear();
      std::string m = args->methods;
      for (std::size_t pos = 0; pos <= m.size();) {
        const std::size_t comma = std::min(m.find(',', pos), m.size());
        o.methods.push_back(m.substr(pos, comma - pos));
        pos = comma + 1;
      }
    }
    o.repeat = args->repeat;
    o.referenceSpp = args->referenceSpp;
    o.threads = args->threads;
    o.sceneStatePath = args->sceneState;
    // Nothing renders until every request and every scene is known to be good.
    report::validateTradeoff(o, "--spp");
    stopAfterValidation();
    for (const std::string& s : args->scenes) {
      if (s == report::kSphereGallery) continue;
      if (!std::filesystem::exists(s))
        throw InputError(
            s, "SCENE",
            "no such file; give a .gltf/.glb scene, a mesh (.obj, .ply, .stl, .off) or sphere-gallery");
      LoadOptions lo;
      lo.viewport = o.viewport;
      lo.sceneStatePath = o.sceneStatePath;
      (void)loadScene(s, lo);
    }
    auto threads = limitThreads(args->threads);

    const std::filesystem::path tmp =
        std::filesystem::temp_directory_path() / ("shadelab-tradeoff-" + std::to_string(::getpid()));
    std::vector<report::TradeoffResult> results;
    try {
      for (const std::string& s : args->scenes) {
        report::TradeoffGroup g;
        if (s == report::kSphereGallery) {
          std::filesystem::create_directories(tmp);
          g = report::makeSphereGallery(o.tessellations, tmp.string());
        } else {
          g.name = std::filesystem::path(s).filename().string();
          g.paths = {s};
          g.tessellations = {0};
          if (!args->noRetessellate) g.retessellations = o.tessellations;
        }
        results.push_back(report::runTradeoff(g, o, [&](const std::string& line) {
          if (!args->quiet) std::fprintf(stderr, "tradeoff %s: %s\n", g.name.c_str(), line.c_str());
        }));
        std::fputs(report::formatTradeoffTable(results.back()).c_str(), stdout);
      }
    } catch (...) {
      std::filesystem::remove_all(tmp);
      throw;
    }
    std::filesystem::remove_all(tmp);
    if (!args->json.empty()) writeTextFileAtomically(args->json, report::tradeoffJson(results));
    for (std::size_t i = 0; !args->svg.empty() && i < results.size(); ++i)
      writeTextFileAtomically(svgPathFor(args->svg, i, results.size()), report::tradeoffSvg(results[i]));
    result.exitCode = 0;
  });
}

}  // namespace shadelab::cli
