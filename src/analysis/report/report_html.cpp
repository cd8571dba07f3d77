#include "src/analysis/report/report_html.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "src/analysis/generate/gltf_writer.h"
#include "src/analysis/report/report_assets.h"
#include "src/analysis/report/report_text.h"
#include "src/core/util/atomic_file.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

// A PNG of the report folder as a data: URI, so that a page opened from file:// can read its
// pixels from a canvas without taint.
std::string dataUri(const std::string& pngPath) {
  std::ifstream in(pngPath, std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "data:image/png;base64," + generate::base64Encode(bytes);
}

void figuresHtml(std::ostringstream& h, const ReportPage& page, bool artefactsPage) {
  h << "<h2>Artefact figures</h2>\n<p>The measures of the "
    << (artefactsPage ? "<a href=\"artefacts.html\">artefacts page</a>"
                      : "artefacts page (not written: --no-artefacts)")
    << " that apply to this scene, from the renders above.</p>\n";
  for (const SceneFigure& f : page.figures) {
    h << "<h3 id=\"figure-" << f.id << "\">" << htmlEscape(f.title) << "</h3>\n<p>"
      << (f.applies ? "" : "<i>") << htmlEscape(f.note) << (f.applies ? "" : "</i>") << "</p>\n";
    if (!f.applies) continue;
    h << "<table>";
    for (const auto& [k, v] : f.values)
      h << "<tr><td>" << htmlEscape(k) << "</td><td>" << figureNum(v) << "</td></tr>";
    h << "</table>\n";
    if (!f.image.empty())
      h << "<p><a href=\"" << f.image << "\"><img src=\"" << f.image << "\" alt=\"" << htmlEscape(f.title)
        << "\"></a></p>\n";
  }
}

// ---- the artefacts page ----

std::string imgIfExists(const std::string& dir, const std::string& rel, const std::string& alt, int width) {
  if (!fs::exists(fs::path(dir) / rel)) return "";
  return "<a href=\"" + rel + "\"><img src=\"" + rel + "\"" +
         (width > 0 ? " width=\"" + std::to_string(width) + "\"" : std::string()) + " alt=\"" +
         htmlEscape(alt) + "\"></a>";
}

}  // namespace

std::string artefactsPageHtml(const ArtefactSection& a, const std::string& dir) {
  // Thumbnails (each links its file); heatmaps carry a legend at least 260 px wide.
  const int thumb = std::min(a.viewport.width, 128);
  const int heatThumb = 180;
  const std::string f = a.folder + "/";
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab report: "
       "artefacts</title>\n"
       "<style>"
    << reportCss()
    << "</style></head><body>\n<p><a href=\"index.html\">&larr; index</a></p>\n"
       "<h1>Artefacts of interpolated shading</h1>\n<p>Three of <code>shadelab artefacts</code>' kinds at "
    << a.viewport.width << "x" << a.viewport.height << ", run into <code>" << a.folder
    << "/</code> (scenes, images, KIND.json) in " << num(a.seconds, "%.1f")
    << " s. Values are the interpolated parameter itself (lighting off) or pixel distances.</p>\n";

  h << "<h2 id=\"perspective\">Perspective: screen-space interpolation on a receding floor</h2>\n"
       "<p>A one-cell floor whose vertex values run 0 (near edge) to 1 (far edge); the measured error is the "
       "largest |Gouraud screen-space &minus; ground truth| over the pixels all renders cover, against the "
       "analytic "
       "bound (&radic;r &minus; 1)/(&radic;r + 1), r = w_far / w_near.</p>\n<p><img src=\""
    << a.perspectiveSvg
    << "\" alt=\"perspective error against depth ratio\"></p>\n<table><tr><th>floor length</th><th>r</th>"
       "<th>measured</th><th>bound</th><th>|perspective &minus; truth|</th><th>|screen &minus; "
       "perspective|</th>"
       "<th>pixels</th><th>truth</th><th>screen-space</th><th>perspective</th><th>|screen &minus; "
       "truth|</th></tr>\n";
  for (const artefacts::PerspectivePoint& p : a.perspective.series) {
    const std::string stem = f + perspectiveImageStem(p.length);
    h << "<tr><td>" << num(p.length, "%g") << "</td><td>" << num(p.r, "%.4g") << "</td><td>"
      << num(p.measured) << "</td><td>" << num(p.bound) << "</td><td>" << num(p.perspectiveVsTruth, "%.2e")
      << "</td><td>" << num(p.measuredRasterOnly) << "</td><td>" << p.pixels << "</td><td>"
      << imgIfExists(dir, stem + "_truth.png", "truth", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_screen.png", "screen-space", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_perspective.png", "perspective-correct", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_screen_error.png", "screen-space error", heatThumb) << "</td></tr>\n";
  }
  h << "</table>\n";

  const artefacts::OrientationResult& o = a.orientation;
  h << "<h2 id=\"orientation\">Orientation: a quad turned about the view axis</h2>\n"
       "<p>A square with vertex values ("
    <<
      [&] {
        std::string v;
        for (double x : a.orientationValues) v += (v.empty() ? "" : ", ") + num(x, "%g");
        return v;
      }()
    << ") turned through " << o.anglesDegrees.size()
    << " angles. The value at its centre should not depend on the turn; the spread is max &minus; min across "
       "the "
       "turns (centre, and the largest and mean over a grid of surface points).</p>\n<p><img src=\""
    << a.orientationSvg
    << "\" alt=\"value at the centre against rotation\"></p>\n"
       "<table><tr><th>method</th><th>centre spread</th><th>max spread</th><th>mean spread</th></tr>\n";
  for (const artefacts::OrientationMethod& m : o.methods)
    h << "<tr><td>" << htmlEscape(m.name) << "</td><td>" << num(m.centreSpread) << "</td><td>"
      << num(m.maxSpread) << "</td><td>" << num(m.meanSpread) << "</td></tr>\n";
  h << "</table>\n<p></p><table><tr><th>angle (&deg;)</th>";
  for (const artefacts::OrientationMethod& m : o.methods) h << "<th>" << htmlEscape(m.name) << " centre</th>";
  for (const artefacts::OrientationMethod& m : o.methods) h << "<th>" << htmlEscape(m.name) << "</th>";
  h << "</tr>\n";
  for (std::size_t k = 0; k < o.anglesDegrees.size(); ++k) {
    h << "<tr><td>" << num(o.anglesDegrees[k], "%g") << "</td>";
    for (const artefacts::OrientationMethod& m : o.methods)
      h << "<td>" << (k < m.centreValues.size() ? num(m.centreValues[k]) : std::string()) << "</td>";
    for (const artefacts::OrientationMethod& m : o.methods)
      h << "<td>"
        << imgIfExists(dir, f + orientationImageStem(int(k)) + "_" + m.name + ".png", m.name,
                       std::min(thumb, 64))
        << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";

  h << "<h2 id=\"silhouette\">Silhouette: a tessellated sphere's outline</h2>\n"
       "<p>Symmetric Hausdorff distance (px) between the coverage of a UV sphere of N segments (rings N/2) "
       "and the "
       "exact sphere's, against R(1 &minus; cos(&pi;/N)) with R the projected radius in pixels, and against "
       "the hull "
       "inset: R minus the distance from the projected centre to the convex hull of the projected vertices "
       "(the "
       "prediction at this finite camera distance; above the bound for coarse meshes seen from close "
       "by).</p>\n"
       "<p><img src=\""
    << a.silhouetteSvg
    << "\" alt=\"Hausdorff distance against tessellation\"></p>\n"
       "<table><tr><th>N</th><th>R (px)</th><th>R(1 &minus; cos(&pi;/N))</th><th>hull "
       "inset</th><th>raster</th>"
       "<th>tracer on the mesh</th><th>coverage pixels differing</th><th>exact</th><th>mesh</th>"
       "<th>coverage difference</th></tr>\n";
  for (const artefacts::SilhouettePoint& p : a.silhouette.series) {
    const std::string stem = f + silhouetteImageStem(p.segments);
    h << "<tr><td>" << p.segments << "</td><td>" << num(p.radiusPixels, "%.1f") << "</td><td>"
      << num(p.bound, "%.3f") << "</td><td>" << num(p.hullInset, "%.3f") << "</td><td>"
      << num(p.raster, "%.3f") << "</td><td>" << num(p.tracerMesh, "%.3f") << "</td><td>"
      << p.coverageDifference << "</td><td>" << imgIfExists(dir, stem + "_exact.png", "exact sphere", thumb)
      << "</td><td>" << imgIfExists(dir, stem + "_mesh.png", "tessellated sphere", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_coverage_difference.png", "coverage difference", heatThumb)
      << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

std::string scenePageHtml(const ReportSummary& summary, const ReportPage& page, const std::string& dir) {
  const int W = summary.viewport.width, H = summary.viewport.height;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab report: "
    << htmlEscape(page.name) << "</title>\n<style>" << reportCss() << "</style></head><body>\n";
  h << "<p><a href=\"index.html\">&larr; index</a></p>\n<h1>" << htmlEscape(page.name) << "</h1>\n";
  h << "<p>Scene <code>" << htmlEscape(page.scene) << "</code>, " << W << "x" << H << ", rasterizer spp "
    << summary.rasterSpp << ". Errors against the ground truth, colour values in [0, 1].</p>\n";
  h << "<h2>Metrics</h2>\n<table><tr><th>image</th><th>mean</th><th>RMS</th><th>max</th><th>PSNR (dB)</th>"
       "<th>FLIP mean</th><th>&Delta;E2000 mean</th></tr>\n";
  for (const ReportImage& im : page.compared()) {
    h << "<tr><td>" << htmlEscape(im.title) << "</td><td>" << num(im.mean) << "</td><td>" << num(im.rms)
      << "</td><td>" << num(im.max) << "</td><td>" << num(im.psnr, "%.2f") << "</td><td>" << num(im.flipMean)
      << "</td><td>" << num(im.deltaE, "%.3f") << "</td></tr>\n";
  }
  // The wipe starts on the truth against Gouraud, perspective-correct (what GL draws).
  h << "</table>\n<h2>Compare</h2>\n<p>Wipe: left <select id=\"a\">";
  for (const ReportImage& im : page.images())
    h << "<option value=\"" << im.id << "\">" << im.id << "</option>";
  h << "</select> right <select id=\"b\">";
  for (const ReportImage& im : page.images())
    h << "<option value=\"" << im.id << "\"" << (&im == &page.gouraud.perspective ? " selected" : "") << ">"
      << im.id << "</option>";
  h << "</select> <input type=\"range\" id=\"wipe\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"wipe "
       "position\">"
       " zoom <input type=\"number\" id=\"zoom\" min=\"1\" max=\"32\" value=\"2\" style=\"width:4em\"> "
       "(left of the line: <b id=\"nameA\"></b>, right: <b id=\"nameB\"></b>)</p>\n";
  h << "<div id=\"view\"><img id=\"ia\" alt=\"left image\"><img id=\"ib\" alt=\"right image\"><div "
       "id=\"wipeLine\"></div></div>\n";
  h << "<div id=\"readout\">move the cursor over the image</div>\n";
  h << "<h2>Images and error heatmaps</h2>\n<div class=\"grid\">\n";
  for (const ReportImage& im : page.images()) {
    h << "<figure><a href=\"" << im.file << "\"><img src=\"" << im.file << "\" width=\"" << W << "\" alt=\""
      << htmlEscape(im.title) << "\"></a><figcaption>" << htmlEscape(im.title) << "</figcaption></figure>\n";
  }
  h << "</div>\n<div class=\"grid\">\n";
  for (const ReportImage& im : page.compared()) {
    h << "<figure><a href=\"" << im.heatmap << "\"><img src=\"" << im.heatmap << "\" alt=\"error of "
      << htmlEscape(im.title) << "\"></a><figcaption>|truth - " << htmlEscape(im.id)
      << "|</figcaption></figure>\n";
  }
  h << "</div>\n";
  figuresHtml(h, page, summary.artefacts.ran);
  if (!page.tradeoffSvg.empty())
    h << "<h2>Time against error</h2>\n<p><img src=\"" << page.tradeoffSvg
      << "\" alt=\"trade-off plot\"></p>\n";
  // The page's data, then the page script (assets/report.js), which reads it. Heatmaps are
  // larger than W x H (their legend); the script shows them scaled to the image box.
  h << "<script>\nconst W = " << W << ", H = " << H << ";\nconst IMAGES = {\n";
  for (const ReportImage& im : page.images())
    h << "  \"" << im.id << "\": \"" << dataUri((fs::path(dir) / im.file).string()) << "\",\n";
  for (const ReportImage& im : page.compared())
    h << "  \"" << im.id << "-error\": \"" << dataUri((fs::path(dir) / im.heatmap).string()) << "\",\n";
  h << "};\n</script>\n<script>\n" << reportScript() << "</script>\n</body></html>\n";
  return h.str();
}

std::string indexHtml(const ReportSummary& summary) {
  const int W = summary.viewport.width, H = summary.viewport.height;
  std::ostringstream idx;
  idx << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab "
         "report</title>\n<style>"
      << reportCss() << "</style></head><body>\n<h1>shadelab report</h1>\n<p>" << summary.pages.size()
      << " scene(s), " << W << "x" << H
      << ". RMS error of each method against the exact ray-traced ground truth (spp " << summary.referenceSpp
      << ").</p>\n<table><tr><th>scene</th>";
  if (!summary.pages.empty())
    for (const ReportImage& im : summary.pages.front().compared()) idx << "<th>" << im.id << "</th>";
  idx << "</tr>\n";
  for (const ReportPage& p : summary.pages) {
    idx << "<tr><td><a href=\"" << p.html << "\">" << htmlEscape(p.name) << "</a></td>";
    for (const ReportImage& im : p.compared()) idx << "<td>" << num(im.rms) << "</td>";
    idx << "</tr>\n";
  }
  idx << "</table>\n";
  if (summary.artefacts.ran)
    idx << "<h2>Artefacts</h2>\n<p><a href=\"" << summary.artefacts.html
        << "\">The artefacts page</a>: perspective error against depth ratio, orientation dependence of a "
           "quad, "
           "silhouette distance against tessellation, each against its analytic prediction.</p>\n";
  if (summary.gallery) {
    const GallerySweep& g = *summary.gallery;
    idx << "<h2>Error against tessellation</h2><p><img src=\"" << g.tessellationSvg
        << "\" alt=\"error against tessellation\"></p>\n"
        << "<h2>Time against error</h2><p><img src=\"" << g.tradeoffSvg << "\" alt=\"trade-off\"></p>\n";
    if (!g.result.front.empty()) {
      idx << "<h2>Pareto front</h2>\n<p>The cheapest choice for a given RMS error (wall time on this "
             "machine, median of "
          << g.result.repeat
          << " runs; errors within 0.1 % count as equal).</p>\n"
             "<table><tr><th>choice</th><th>ms</th><th>range ms</th><th>RMS</th><th>RMS x 255</th></tr>\n";
      for (std::size_t i : g.result.front) {
        const TradeoffPoint& p = g.result.points[i];
        idx << "<tr><td>" << p.label() << "</td><td>" << num(p.seconds * 1e3, "%.2f") << "</td><td>"
            << num(p.secondsMin * 1e3, "%.2f") << "..." << num(p.secondsMax * 1e3, "%.2f") << "</td><td>"
            << num(p.rms) << "</td><td>" << num(p.rms * 255.0, "%.2f") << "</td></tr>\n";
      }
      idx << "</table>\n";
    }
  }
  idx << "</body></html>\n";
  return idx.str();
}

void writeHtmlPages(const ReportSummary& summary, const std::string& dir) {
  for (const ReportPage& page : summary.pages)
    writeTextFileAtomically((fs::path(dir) / page.html).string(), scenePageHtml(summary, page, dir));
  if (summary.artefacts.ran)
    writeTextFileAtomically((fs::path(dir) / summary.artefacts.html).string(),
                            artefactsPageHtml(summary.artefacts, dir));
  writeTextFileAtomically((fs::path(dir) / "index.html").string(), indexHtml(summary));
}

}  // namespace shadelab::report
