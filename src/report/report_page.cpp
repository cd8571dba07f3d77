#include "report/report_page.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "compare/heatmap.h"
#include "compare/idiff.h"
#include "compare/metrics.h"
#include "generate/gltf_writer.h"
#include "image/image_io.h"
#include "raster/rasterizer.h"
#include "scene/gltf_loader.h"
#include "tracer/tracer.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

std::string num(double v, const char* f = "%.5f") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string dataUri(const std::string& pngPath) {
  std::ifstream in(pngPath, std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "data:image/png;base64," + generate::base64Encode(bytes);
}

double metricValue(const compare::MetricResult& m, const std::string& key) {
  for (const auto& [k, v] : m.values)
    if (k == key) return v;
  return NAN;
}

struct SceneInput {
  std::string name, path;
};

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;background:#fafafa;color:#222}
table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}
th{background:#eee}td:first-child{text-align:left}
.grid{display:flex;flex-wrap:wrap;gap:12px}.grid figure{margin:0}.grid img{image-rendering:pixelated}
#view{position:relative;display:inline-block;cursor:crosshair;border:1px solid #888;line-height:0}
#view img{image-rendering:pixelated;display:block}#ib{position:absolute;left:0;top:0}
#wipeLine{position:absolute;top:0;bottom:0;width:1px;background:#f0f;pointer-events:none}
#readout{font-family:monospace;white-space:pre;margin-top:6px})";

// The interactive comparison: wipe between two selected images, zoom, per-image readout.
const char* kScript = R"(
const sel = (id) => document.getElementById(id);
const pix = {};
function loadPixels(name) {
  const im = new Image();
  im.onload = () => {
    const c = document.createElement('canvas');
    c.width = W; c.height = H;
    const g = c.getContext('2d');
    g.drawImage(im, 0, 0);
    pix[name] = g.getImageData(0, 0, W, H).data;
    // Heatmaps carry a legend below the map: the wipe shows the W x H map only.
    if (im.naturalWidth !== W || im.naturalHeight !== H) { IMAGES[name] = c.toDataURL(); choose(); }
  };
  im.src = IMAGES[name];
}
function layout() {
  const z = Math.max(1, Math.min(32, +sel('zoom').value || 1));
  for (const id of ['ia', 'ib']) { sel(id).style.width = (W * z) + 'px'; sel(id).style.height = (H * z) + 'px'; }
  const w = +sel('wipe').value;
  sel('ib').style.clipPath = 'inset(0 0 0 ' + w + '%)';
  sel('wipeLine').style.left = (W * z * w / 100) + 'px';
}
function choose() {
  sel('ia').src = IMAGES[sel('a').value];
  sel('ib').src = IMAGES[sel('b').value];
  sel('nameA').textContent = sel('a').value;
  sel('nameB').textContent = sel('b').value;
}
function readout(ev) {
  const z = Math.max(1, Math.min(32, +sel('zoom').value || 1));
  // The left image's box, not the view's: the view's border would shift every pixel by one.
  const r = sel('ia').getBoundingClientRect();
  const x = Math.floor((ev.clientX - r.left) / z), y = Math.floor((ev.clientY - r.top) / z);
  if (x < 0 || y < 0 || x >= W || y >= H) return;
  let t = 'pixel (' + x + ', ' + y + ') from the top left, 8-bit values / 255\n';
  for (const name of Object.keys(IMAGES)) {
    const d = pix[name];
    if (!d) continue;
    const i = 4 * (y * W + x);
    const v = [d[i], d[i + 1], d[i + 2]].map((c) => (c / 255).toFixed(3));
    t += name.padEnd(27) + ' ' + v.join('  ') + '\n';
  }
  sel('readout').textContent = t;
}
for (const name of Object.keys(IMAGES)) loadPixels(name);
sel('a').onchange = sel('b').onchange = choose;
sel('wipe').oninput = sel('zoom').oninput = layout;
sel('view').onmousemove = readout;
choose(); layout();
)";

}  // namespace

ReportSummary writeReport(const std::vector<std::string>& sceneArgs, const std::string& dir,
                          const ReportOptions& o, const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto say = [&](const std::string& s) { if (progress) progress(s); };
  if (o.referenceSpp < 1) throw InputError("", "--reference-spp", "must be >= 1");
  if (o.spp < 1) throw InputError("", "--spp", "must be >= 1");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "-o", "cannot create the output folder: " + ec.message());

  std::vector<SceneInput> scenes;
  TradeoffGroup gallery;
  const bool isGallery = sceneArgs.empty();
  if (isGallery) {
    fs::create_directories(fs::path(dir) / "scenes");
    gallery = makeSphereGallery(o.galleryTessellations, (fs::path(dir) / "scenes").string());
    for (std::size_t i = 0; i < gallery.paths.size(); ++i)
      scenes.push_back({"sphere-" + std::to_string(gallery.tessellations[i]), gallery.paths[i]});
  } else {
    for (const std::string& s : sceneArgs) {
      if (!fs::exists(s)) throw InputError(s, "SCENE", "no such file; give .gltf/.glb scenes, or none for the default gallery");
      std::string stem = fs::path(s).stem().string();
      for (char& c : stem)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
      std::string name = stem;
      for (int k = 2; std::any_of(scenes.begin(), scenes.end(), [&](const SceneInput& e) { return e.name == name; }); ++k)
        name = stem + "-" + std::to_string(k);
      scenes.push_back({name, s});
    }
  }

  LoadOptions lo;
  lo.viewport = o.viewport;
  ReportSummary summary;
  const int W = o.viewport.width, H = o.viewport.height;

  TradeoffOptions sweep = o.sweep;
  sweep.viewport = o.viewport;
  sweep.referenceSpp = o.referenceSpp;
  sweep.tessellations = o.galleryTessellations;

  for (const SceneInput& in : scenes) {
    say(in.name + ": rendering");
    const Scene scene = loadScene(in.path, lo);
    ReportPage page;
    page.name = in.name;
    page.html = in.name + ".html";
    fs::create_directories(fs::path(dir) / in.name);

    tracer::TraceOptions to;
    to.viewport = o.viewport;
    to.spp = o.referenceSpp;
    to.progress = false;
    const RenderOutput truth = tracer::render(scene, to);

    struct Variant {
      const char* id;
      const char* title;
      raster::Shading shading;
      raster::Interpolation interp;
    };
    const Variant variants[] = {
        {"flat", "flat", raster::Shading::Flat, raster::Interpolation::Perspective},
        {"gouraud-perspective", "Gouraud, perspective-correct", raster::Shading::Gouraud, raster::Interpolation::Perspective},
        {"gouraud-screen", "Gouraud, screen-space", raster::Shading::Gouraud, raster::Interpolation::Screen},
        {"phong-perspective", "Phong, perspective-correct", raster::Shading::Phong, raster::Interpolation::Perspective},
        {"phong-screen", "Phong, screen-space", raster::Shading::Phong, raster::Interpolation::Screen},
    };
    std::vector<Image> renders;
    std::vector<compare::MetricResult> absMaps;
    ReportImage t;
    t.id = "truth";
    t.title = "ground truth (tracer, exact surfaces, spp " + std::to_string(o.referenceSpp) + ")";
    t.file = in.name + "/truth.png";
    page.images.push_back(t);
    writeImage((fs::path(dir) / t.file).string(), truth.color);
    double scaleMax = 0;
    for (const Variant& v : variants) {
      raster::RasterOptions ro;
      ro.viewport = o.viewport;
      ro.shading = v.shading;
      ro.interpolation = v.interp;
      ro.spp = o.spp;
      ro.progress = false;
      RenderOutput out = raster::render(scene, ro);
      const compare::DiffStats s = compare::compareImages(truth.color, out.color, compare::Thresholds{});
      ReportImage im;
      im.id = v.id;
      im.title = v.title;
      im.file = in.name + "/" + v.id + ".png";
      im.heatmap = in.name + "/" + v.id + "-error.png";
      im.mean = s.meanError;
      im.rms = s.rmsError;
      im.max = s.maxError;
      im.psnr = s.psnr;
      const compare::MetricResult flip = compare::computeMetric("flip", truth.color, out.color, {}, s);
      const compare::MetricResult de = compare::computeMetric("deltae2000", truth.color, out.color, {}, s);
      im.flipMean = metricValue(flip, "mean");
      im.deltaE = metricValue(de, "mean");
      absMaps.push_back(compare::computeMetric("abs", truth.color, out.color, {}, s));
      if (std::isfinite(s.maxError)) scaleMax = std::max(scaleMax, double(s.maxError));
      writeImage((fs::path(dir) / im.file).string(), out.color);
      page.images.push_back(im);
    }
    // One scale per scene, so the heatmaps of the methods can be compared with each other.
    for (std::size_t i = 0; i < absMaps.size(); ++i) {
      compare::HeatmapOptions ho;
      ho.scaleMax = scaleMax > 0 ? scaleMax : 1.0;
      ho.title = "abs error";
      writeImage((fs::path(dir) / page.images[i + 1].heatmap).string(), compare::renderHeatmap(absMaps[i].errorMap, ho));
    }

    if (o.tradeoff && !isGallery) {
      say(in.name + ": trade-off sweep");
      TradeoffGroup g{in.name, {in.path}, {0}, {}};
      const TradeoffResult r = runTradeoff(g, sweep);
      page.tradeoffSvg = in.name + "/tradeoff.svg";
      writeTextFileAtomically((fs::path(dir) / page.tradeoffSvg).string(), tradeoffSvg(r));
    }
    if (o.tradeoff && isGallery) page.tradeoffSvg = "tradeoff.svg";

    // ---- the scene page ----
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab report: "
      << htmlEscape(in.name) << "</title>\n<style>" << kStyle << "</style></head><body>\n";
    h << "<p><a href=\"index.html\">&larr; index</a></p>\n<h1>" << htmlEscape(in.name) << "</h1>\n";
    h << "<p>Scene <code>" << htmlEscape(in.path) << "</code>, " << W << "x" << H
      << ", rasterizer spp " << o.spp << ". Errors against the ground truth, colour values in [0, 1].</p>\n";
    h << "<h2>Metrics</h2>\n<table><tr><th>image</th><th>mean</th><th>RMS</th><th>max</th><th>PSNR (dB)</th>"
         "<th>FLIP mean</th><th>&Delta;E2000 mean</th></tr>\n";
    for (std::size_t i = 1; i < page.images.size(); ++i) {
      const ReportImage& im = page.images[i];
      h << "<tr><td>" << htmlEscape(im.title) << "</td><td>" << num(im.mean) << "</td><td>" << num(im.rms)
        << "</td><td>" << num(im.max) << "</td><td>" << num(im.psnr, "%.2f") << "</td><td>" << num(im.flipMean)
        << "</td><td>" << num(im.deltaE, "%.3f") << "</td></tr>\n";
    }
    h << "</table>\n<h2>Compare</h2>\n<p>Wipe: left <select id=\"a\">";
    for (const ReportImage& im : page.images) h << "<option value=\"" << im.id << "\">" << im.id << "</option>";
    h << "</select> right <select id=\"b\">";
    for (std::size_t i = 0; i < page.images.size(); ++i)
      h << "<option value=\"" << page.images[i].id << "\"" << (i == 2 ? " selected" : "") << ">"
        << page.images[i].id << "</option>";
    h << "</select> <input type=\"range\" id=\"wipe\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"wipe position\">"
         " zoom <input type=\"number\" id=\"zoom\" min=\"1\" max=\"32\" value=\"2\" style=\"width:4em\"> "
         "(left of the line: <b id=\"nameA\"></b>, right: <b id=\"nameB\"></b>)</p>\n";
    h << "<div id=\"view\"><img id=\"ia\" alt=\"left image\"><img id=\"ib\" alt=\"right image\"><div id=\"wipeLine\"></div></div>\n";
    h << "<div id=\"readout\">move the cursor over the image</div>\n";
    h << "<h2>Images and error heatmaps</h2>\n<div class=\"grid\">\n";
    for (const ReportImage& im : page.images) {
      h << "<figure><a href=\"" << im.file << "\"><img src=\"" << im.file << "\" width=\"" << W << "\" alt=\""
        << htmlEscape(im.title) << "\"></a><figcaption>" << htmlEscape(im.title) << "</figcaption></figure>\n";
    }
    h << "</div>\n<div class=\"grid\">\n";
    for (std::size_t i = 1; i < page.images.size(); ++i) {
      const ReportImage& im = page.images[i];
      h << "<figure><a href=\"" << im.heatmap << "\"><img src=\"" << im.heatmap << "\" alt=\"error of "
        << htmlEscape(im.title) << "\"></a><figcaption>|truth - " << htmlEscape(im.id) << "|</figcaption></figure>\n";
    }
    h << "</div>\n";
    if (!page.tradeoffSvg.empty())
      h << "<h2>Time against error</h2>\n<p><img src=\"" << page.tradeoffSvg << "\" alt=\"trade-off plot\"></p>\n";
    h << "<script>\nconst W = " << W << ", H = " << H << ";\nconst IMAGES = {\n";
    for (const ReportImage& im : page.images)
      h << "  \"" << im.id << "\": \"" << dataUri((fs::path(dir) / im.file).string()) << "\",\n";
    for (std::size_t i = 1; i < page.images.size(); ++i)
      h << "  \"" << page.images[i].id << "-error\": \"" << dataUri((fs::path(dir) / page.images[i].heatmap).string())
        << "\",\n";
    h << "};\n" << kScript << "</script>\n</body></html>\n";
    // Heatmaps are larger than W x H (their legend); the wipe shows them scaled to the image box.
    writeTextFileAtomically((fs::path(dir) / page.html).string(), h.str());
    summary.pages.push_back(page);
  }

  // ---- gallery plots ----
  std::string tessSvg;
  TradeoffResult galleryResult;
  if (o.tradeoff && isGallery) {
    say("gallery: trade-off sweep");
    galleryResult = runTradeoff(gallery, sweep);
    const TradeoffResult& r = galleryResult;
    writeTextFileAtomically((fs::path(dir) / "tradeoff.svg").string(), tradeoffSvg(r));
    tessSvg = "tessellation.svg";
    writeTextFileAtomically((fs::path(dir) / tessSvg).string(), errorVsTessellationSvg(r));
    writeTextFileAtomically((fs::path(dir) / "tradeoff.json").string(), tradeoffJson({r}));
  }

  // ---- index ----
  std::ostringstream idx;
  idx << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab report</title>\n<style>"
      << kStyle << "</style></head><body>\n<h1>shadelab report</h1>\n<p>" << scenes.size() << " scene(s), " << W
      << "x" << H << ". RMS error of each method against the exact ray-traced ground truth (spp "
      << o.referenceSpp << ").</p>\n<table><tr><th>scene</th>";
  for (std::size_t i = 1; !summary.pages.empty() && i < summary.pages[0].images.size(); ++i)
    idx << "<th>" << summary.pages[0].images[i].id << "</th>";
  idx << "</tr>\n";
  for (const ReportPage& p : summary.pages) {
    idx << "<tr><td><a href=\"" << p.html << "\">" << htmlEscape(p.name) << "</a></td>";
    for (std::size_t i = 1; i < p.images.size(); ++i) idx << "<td>" << num(p.images[i].rms) << "</td>";
    idx << "</tr>\n";
  }
  idx << "</table>\n";
  if (!tessSvg.empty())
    idx << "<h2>Error against tessellation</h2><p><img src=\"" << tessSvg << "\" alt=\"error against tessellation\"></p>\n"
        << "<h2>Time against error</h2><p><img src=\"tradeoff.svg\" alt=\"trade-off\"></p>\n";
  if (!galleryResult.front.empty()) {
    idx << "<h2>Pareto front</h2>\n<p>The cheapest choice for a given RMS error (wall time, this machine).</p>\n"
           "<table><tr><th>choice</th><th>ms</th><th>RMS</th><th>RMS x 255</th></tr>\n";
    for (std::size_t i : galleryResult.front) {
      const TradeoffPoint& p = galleryResult.points[i];
      idx << "<tr><td>" << p.label() << "</td><td>" << num(p.seconds * 1e3, "%.2f") << "</td><td>" << num(p.rms)
          << "</td><td>" << num(p.rms * 255.0, "%.2f") << "</td></tr>\n";
    }
    idx << "</table>\n";
  }
  idx << "</body></html>\n";
  writeTextFileAtomically((fs::path(dir) / "index.html").string(), idx.str());

  // ---- README.md ----
  std::ostringstream md;
  md << "# shadelab report\n\n" << scenes.size() << " scene(s) at " << W << "x" << H
     << ". Ground truth: the Embree tracer on the exact surfaces, spp " << o.referenceSpp
     << "; the rasterizer at spp " << o.spp
     << ". Errors are colour values in [0, 1] (1/255 = 0.0039). Open `index.html` for the interactive pages.\n\n";
  if (!tessSvg.empty()) md << "![error against tessellation](tessellation.svg)\n\n![time against error](tradeoff.svg)\n\n";
  if (!galleryResult.front.empty()) {
    md << "Pareto front: the cheapest choice for a given RMS error (wall time on the machine that wrote this).\n\n"
          "| choice | ms | RMS | RMS x 255 |\n| --- | ---: | ---: | ---: |\n";
    for (std::size_t i : galleryResult.front) {
      const TradeoffPoint& p = galleryResult.points[i];
      md << "| " << p.label() << " | " << num(p.seconds * 1e3, "%.2f") << " | " << num(p.rms) << " | "
         << num(p.rms * 255.0, "%.2f") << " |\n";
    }
    md << "\n";
  }
  for (const ReportPage& p : summary.pages) {
    md << "## " << p.name << "\n\n[interactive page](" << p.html << ")\n\n|";
    for (const ReportImage& im : p.images) md << " " << im.id << " |";
    md << "\n|";
    for (std::size_t i = 0; i < p.images.size(); ++i) md << " --- |";
    md << "\n|";
    for (const ReportImage& im : p.images) md << " ![" << im.id << "](" << im.file << ") |";
    md << "\n|";
    for (const ReportImage& im : p.images)
      md << " " << (im.heatmap.empty() ? std::string("reference") : "![error of " + im.id + "](" + im.heatmap + ")") << " |";
    md << "\n\n| image | mean | RMS | max | PSNR (dB) | FLIP mean | ΔE2000 mean |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (std::size_t i = 1; i < p.images.size(); ++i) {
      const ReportImage& im = p.images[i];
      md << "| " << im.title << " | " << num(im.mean) << " | " << num(im.rms) << " | " << num(im.max) << " | "
         << num(im.psnr, "%.2f") << " | " << num(im.flipMean) << " | " << num(im.deltaE, "%.3f") << " |\n";
    }
    if (!p.tradeoffSvg.empty() && p.tradeoffSvg != "tradeoff.svg") md << "\n![time against error](" << p.tradeoffSvg << ")\n";
    md << "\n";
  }
  writeTextFileAtomically((fs::path(dir) / "README.md").string(), md.str());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace shadelab::report
