#include "src/analysis/report/report_markdown.h"

#include <filesystem>
#include <sstream>

#include "src/analysis/report/report_text.h"
#include "src/core/util/atomic_file.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

void figuresMarkdown(std::ostringstream& md, const ReportPage& page) {
  md << "\nArtefact figures:\n\n";
  for (const SceneFigure& f : page.figures) {
    md << "- **" << f.id << "**: ";
    if (!f.applies) {
      md << f.note << "\n";
      continue;
    }
    for (std::size_t i = 0; i < f.values.size(); ++i)
      md << (i ? ", " : "") << f.values[i].first << " " << figureNum(f.values[i].second);
    md << " (" << f.note << ")";
    if (!f.image.empty()) md << "\n\n  ![" << f.id << "](" << f.image << ")\n";
    md << "\n";
  }
}

void artefactsMarkdown(std::ostringstream& md, const ArtefactSection& a) {
  md << "## Artefacts\n\n[artefacts page](" << a.html
     << ") (with every image); three of `shadelab artefacts`' "
     << "kinds at " << a.viewport.width << "x" << a.viewport.height << ", written to `" << a.folder
     << "/`.\n\n";
  md << "![perspective error against depth ratio](" << a.perspectiveSvg << ")\n\n"
     << "| floor length | r | measured | (sqrt(r)-1)/(sqrt(r)+1) | \\|perspective - truth\\| |\n"
        "| ---: | ---: | ---: | ---: | ---: |\n";
  for (const artefacts::PerspectivePoint& p : a.perspective.series)
    md << "| " << num(p.length, "%g") << " | " << num(p.r, "%.4g") << " | " << num(p.measured) << " | "
       << num(p.bound) << " | " << num(p.perspectiveVsTruth, "%.2e") << " |\n";
  md << "\n![value at the quad's centre against rotation](" << a.orientationSvg << ")\n\n"
     << "| method | centre spread | max spread | mean spread |\n| --- | ---: | ---: | ---: |\n";
  for (const artefacts::OrientationMethod& m : a.orientation.methods)
    md << "| " << m.name << " | " << num(m.centreSpread) << " | " << num(m.maxSpread) << " | "
       << num(m.meanSpread) << " |\n";
  md << "\n![Hausdorff distance against tessellation](" << a.silhouetteSvg << ")\n\n"
     << "| N | R (px) | R(1-cos(pi/N)) | hull inset | raster | tracer on the mesh |\n"
        "| ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const artefacts::SilhouettePoint& p : a.silhouette.series)
    md << "| " << p.segments << " | " << num(p.radiusPixels, "%.1f") << " | " << num(p.bound, "%.3f") << " | "
       << num(p.hullInset, "%.3f") << " | " << num(p.raster, "%.3f") << " | " << num(p.tracerMesh, "%.3f")
       << " |\n";
  md << "\n";
}

}  // namespace

std::string reportMarkdown(const ReportSummary& summary) {
  const int W = summary.viewport.width, H = summary.viewport.height;
  std::ostringstream md;
  md << "# shadelab report\n\n"
     << summary.pages.size() << " scene(s) at " << W << "x" << H
     << ". Ground truth: the Embree tracer on the exact surfaces, spp " << summary.referenceSpp
     << "; the rasterizer at spp " << summary.rasterSpp
     << ". Errors are colour values in [0, 1] (1/255 = 0.0039). Open `index.html` for the interactive "
        "pages.\n\n";
  if (summary.gallery) {
    const GallerySweep& g = *summary.gallery;
    md << "![error against tessellation](" << g.tessellationSvg << ")\n\n![time against error]("
       << g.tradeoffSvg << ")\n\n";
    if (!g.result.front.empty()) {
      md << "Pareto front: the cheapest choice for a given RMS error (wall time on the machine that wrote "
            "this, median of "
         << g.result.repeat
         << " runs; errors within 0.1 % count as equal).\n\n"
            "| choice | ms | range ms | RMS | RMS x 255 |\n| --- | ---: | ---: | ---: | ---: |\n";
      for (std::size_t i : g.result.front) {
        const TradeoffPoint& p = g.result.points[i];
        md << "| " << p.label() << " | " << num(p.seconds * 1e3, "%.2f") << " | "
           << num(p.secondsMin * 1e3, "%.2f") << ".." << num(p.secondsMax * 1e3, "%.2f") << " | "
           << num(p.rms) << " | " << num(p.rms * 255.0, "%.2f") << " |\n";
      }
      md << "\n";
    }
  }
  // One line per scene first, so a reader finds the scene before scrolling through them all.
  if (!summary.pages.empty()) {
    const auto columns = summary.pages.front().compared();
    md << "RMS error against the ground truth, in 8-bit steps (x 255):\n\n| scene |";
    for (const ReportImage& im : columns) md << " " << im.id << " |";
    md << "\n| --- |";
    for (std::size_t i = 0; i < columns.size(); ++i) md << " ---: |";
    md << "\n";
    for (const ReportPage& p : summary.pages) {
      md << "| [" << p.name << "](#" << p.name << ") |";
      for (const ReportImage& im : p.compared()) md << " " << num(im.rms * 255.0, "%.2f") << " |";
      md << "\n";
    }
    md << "\n";
  }
  for (const ReportPage& p : summary.pages) {
    const auto images = p.images();
    md << "## " << p.name << "\n\n[interactive page](" << p.html << ")\n\n|";
    for (const ReportImage& im : images) md << " " << im.id << " |";
    md << "\n|";
    for (std::size_t i = 0; i < images.size(); ++i) md << " --- |";
    md << "\n|";
    for (const ReportImage& im : images) md << " ![" << im.id << "](" << im.file << ") |";
    md << "\n|";
    for (const ReportImage& im : images)
      md << " "
         << (im.heatmap.empty() ? std::string("reference") : "![error of " + im.id + "](" + im.heatmap + ")")
         << " |";
    md << "\n\n| image | mean | RMS | max | PSNR (dB) | FLIP mean | ΔE2000 mean |\n| --- | ---: | ---: | "
          "---: | ---: | ---: | ---: |\n";
    for (const ReportImage& im : p.compared()) {
      md << "| " << im.title << " | " << num(im.mean) << " | " << num(im.rms) << " | " << num(im.max) << " | "
         << num(im.psnr, "%.2f") << " | " << num(im.flipMean) << " | " << num(im.deltaE, "%.3f") << " |\n";
    }
    figuresMarkdown(md, p);
    // A gallery sphere's plot is the gallery's, shown once at the top.
    if (p.tradeoff) md << "\n![time against error](" << p.tradeoffSvg << ")\n";
    md << "\n";
  }
  if (summary.artefacts.ran) artefactsMarkdown(md, summary.artefacts);
  return md.str();
}

void writeMarkdown(const ReportSummary& summary, const std::string& dir) {
  writeTextFileAtomically((fs::path(dir) / "README.md").string(), reportMarkdown(summary));
}

}  // namespace shadelab::report
