#include "src/analysis/report/report_page.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "src/analysis/artefacts/measures.h"
#include "src/analysis/compare/heatmap.h"
#include "src/analysis/compare/idiff.h"
#include "src/analysis/compare/metrics.h"
#include "src/analysis/generate/gltf_writer.h"
#include "src/core/image/image_io.h"
#include "raster/rasterizer.h"
#include "src/core/scene/gltf_loader.h"
#include "tracer/tracer.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

std::string num(double v, const char* f = "%.5f") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Counts print as whole numbers, measures with five decimals.
std::string figureNum(double v) {
  return std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e9 ? num(v, "%.0f") : num(v);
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
  bool gallerySphere = false;  // one of the generated sphere gallery's scenes
};

// ---- the per-scene artefact figures ----

bool hasExactSurface(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.surface.has_value(); });
}

bool nonZeroRgb(const glm::dvec4& c) { return c.x > 0 || c.y > 0 || c.z > 0; }

// Whether any specular term can light a pixel; when not, why (for the page).
bool hasLitSpecular(const Scene& scene, std::string& why) {
  if (!scene.state.lighting) return why = "lighting is off", false;
  std::vector<const Light*> lights;
  for (const Light& l : scene.lights) lights.push_back(&l);
  for (const AreaLight& a : scene.areaLights) lights.push_back(&a.pointLight);
  if (lights.empty()) return why = "the scene has no lights", false;
  if (std::none_of(lights.begin(), lights.end(), [](const Light* l) { return nonZeroRgb(l->specular); }))
    return why = "every light's specular colour is 0", false;
  const ColorMaterial& cm = scene.state.colorMaterial;
  for (const Mesh& m : scene.meshes) {
    const Material& mat = materialOf(scene, m);
    const bool fromColour = cm.enabled && cm.mode == ColorMaterialMode::Specular && m.hasVertexColors();
    if (fromColour || (nonZeroRgb(mat.front.specular) || nonZeroRgb(mat.back.specular))) return true;
  }
  return why = "no material has a non-zero specular colour", false;
}

// The largest of R, G, B over all pixels (the rendered float values).
double peakMaxChannel(const Image& color) {
  double peak = 0;
  for (int y = 0; y < color.height(); ++y)
    for (int x = 0; x < color.width(); ++x)
      for (int c = 0; c < std::min(3, color.channels()); ++c) peak = std::max(peak, double(color.at(x, y, c)));
  return peak;
}

bool covered(const RenderOutput& r, int x, int y) {
  const int ch = r.aovs.channelIndex("coverage");
  return ch >= 0 && r.aovs.at(x, y, ch) > 0.0f;
}

SceneFigure silhouetteFigure(const Scene& scene, const RenderOutput& truth, const RenderOutput& raster, int referenceSpp) {
  SceneFigure f;
  f.id = "silhouette";
  f.title = "silhouette: outline of the exact surface against the rasterized mesh";
  if (!hasExactSurface(scene)) {
    f.note = "does not apply: no exact surface declared (the ground truth traces the same triangles, so the "
             "outlines are the mesh's in both)";
    return f;
  }
  f.applies = true;
  const double h = artefacts::hausdorffDistance(truth.aovs, truth.aovs.channelIndex("coverage"), raster.aovs,
                                                raster.aovs.channelIndex("coverage"));
  long count = 0;
  for (const Mesh& m : scene.meshes) count += m.surface.has_value();
  f.values = {{"Hausdorff distance (px)", h}, {"meshes with an exact surface", double(count)}};
  f.note = "symmetric Hausdorff distance in pixels between the boundaries of the ground truth's coverage (exact "
           "surfaces, spp " + std::to_string(referenceSpp) + ") and the rasterizer's (Gouraud, perspective-correct); "
           "a pixel is in when its coverage is > 0.5";
  return f;
}

// |gouraud-screen - gouraud-perspective|: the largest channel difference per pixel, over the
// pixels either render covers. Measured for every camera; it applies to perspective ones.
SceneFigure perspectiveFigure(const Scene& scene, const RenderOutput& screen, const RenderOutput& persp,
                              const std::string& dir, const std::string& heatmap) {
  SceneFigure f;
  f.id = "perspective";
  f.title = "perspective-incorrect interpolation: |Gouraud screen-space - Gouraud perspective-correct|";
  const int W = screen.color.width(), H = screen.color.height();
  Image d(W, H, {"Y"});
  compare::PixelMask mask{W, H, std::vector<std::uint8_t>(std::size_t(W) * std::size_t(H), 0)};
  double maxDiff = 0, sumSq = 0;
  long n = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!covered(screen, x, y) && !covered(persp, x, y)) continue;
      double v = 0;
      for (int c = 0; c < std::min(3, screen.color.channels()); ++c)
        v = std::max(v, std::abs(double(screen.color.at(x, y, c)) - double(persp.color.at(x, y, c))));
      d.at(x, y, 0) = float(v);
      mask.include[std::size_t(y) * std::size_t(W) + std::size_t(x)] = 1;
      maxDiff = std::max(maxDiff, v);
      sumSq += v * v;
      ++n;
    }
  const double rms = n ? std::sqrt(sumSq / double(n)) : 0.0;
  f.values = {{"max", maxDiff}, {"RMS", rms}, {"pixels", double(n)}};
  if (scene.camera.projection != Camera::Projection::Perspective) {
    f.note = "does not apply: the camera is orthographic (w_clip = 1 at every vertex, so screen-space and "
             "perspective-correct interpolation agree); measured anyway: max " + num(maxDiff);
    return f;
  }
  f.applies = true;
  f.note = "per pixel the largest of the R, G, B differences; max and RMS over the pixels either render covers";
  compare::HeatmapOptions ho;
  ho.title = "screen vs perspective";
  writeImage((fs::path(dir) / heatmap).string(), compare::renderHeatmap(d, ho, mask));
  f.image = heatmap;
  return f;
}

SceneFigure highlightFigure(const Scene& scene, const RenderOutput& truth, const RenderOutput& gouraud,
                            const RenderOutput& phong) {
  SceneFigure f;
  f.id = "highlight";
  f.title = "lost highlight: the specular peak Gouraud and Phong keep";
  std::string why;
  if (!hasLitSpecular(scene, why)) {
    f.note = "does not apply: " + why;
    return f;
  }
  f.applies = true;
  const double t = peakMaxChannel(truth.color), g = peakMaxChannel(gouraud.color), p = peakMaxChannel(phong.color);
  f.values = {{"ground truth peak", t},
              {"Gouraud peak / truth peak", t > 0 ? g / t : NAN},
              {"Phong peak / truth peak", t > 0 ? p / t : NAN}};
  f.note = "peak = the largest of R, G, B over all pixels, as rendered (GL clamps colours to [0, 1], so a "
           "saturated highlight peaks at 1); Gouraud and Phong with perspective-correct interpolation. The peak "
           "includes the ambient and diffuse terms, so a fraction below 1 is highlight that the method lost";
  return f;
}

void figuresHtml(std::ostringstream& h, const ReportPage& page, bool artefactsPage) {
  h << "<h2>Artefact figures</h2>\n<p>The measures of the "
    << (artefactsPage ? "<a href=\"artefacts.html\">artefacts page</a>" : "artefacts page (not written: --no-artefacts)")
    << " that apply to this scene, from the renders above.</p>\n";
  for (const SceneFigure& f : page.figures) {
    h << "<h3 id=\"figure-" << f.id << "\">" << htmlEscape(f.title) << "</h3>\n<p>" << (f.applies ? "" : "<i>")
      << htmlEscape(f.note) << (f.applies ? "" : "</i>") << "</p>\n";
    if (!f.applies) continue;
    h << "<table>";
    for (const auto& [k, v] : f.values) h << "<tr><td>" << htmlEscape(k) << "</td><td>" << figureNum(v) << "</td></tr>";
    h << "</table>\n";
    if (!f.image.empty())
      h << "<p><a href=\"" << f.image << "\"><img src=\"" << f.image << "\" alt=\"" << htmlEscape(f.title)
        << "\"></a></p>\n";
  }
}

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

// ---- the artefacts page ----

std::string imgIfExists(const std::string& dir, const std::string& rel, const std::string& alt, int width) {
  if (!fs::exists(fs::path(dir) / rel)) return "";
  return "<a href=\"" + rel + "\"><img src=\"" + rel + "\"" +
         (width > 0 ? " width=\"" + std::to_string(width) + "\"" : std::string()) + " alt=\"" + htmlEscape(alt) +
         "\"></a>";
}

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
// Nearest pixels need the images on whole device pixels: text above the view can leave it at a
// fractional position, where the browser would repeat one row and drop another.
function snapToDevicePixels() {
  const v = sel('view'), d = globalThis.devicePixelRatio || 1;
  v.style.marginTop = v.style.marginLeft = '0px';
  const r = v.getBoundingClientRect();
  const top = r.top + (globalThis.scrollY || 0), left = r.left + (globalThis.scrollX || 0);
  v.style.marginTop = (Math.ceil(top * d) / d - top) + 'px';
  v.style.marginLeft = (Math.ceil(left * d) / d - left) + 'px';
}
function layout() {
  snapToDevicePixels();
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
globalThis.onresize = layout;
choose(); layout();
)";

void writeArtefactsPage(const std::string& dir, const ArtefactSection& a) {
  // Thumbnails (each links its file); heatmaps carry a legend at least 260 px wide.
  const int thumb = std::min(a.viewport.width, 128);
  const int heatThumb = 180;
  const std::string f = a.folder + "/";
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab report: artefacts</title>\n"
       "<style>" << kStyle << "</style></head><body>\n<p><a href=\"index.html\">&larr; index</a></p>\n"
       "<h1>Artefacts of interpolated shading</h1>\n<p>Three of <code>shadelab artefacts</code>' kinds at "
    << a.viewport.width << "x" << a.viewport.height << ", run into <code>" << a.folder
    << "/</code> (scenes, images, KIND.json) in " << num(a.seconds, "%.1f")
    << " s. Values are the interpolated parameter itself (lighting off) or pixel distances.</p>\n";

  h << "<h2 id=\"perspective\">Perspective: screen-space interpolation on a receding floor</h2>\n"
       "<p>A one-cell floor whose vertex values run 0 (near edge) to 1 (far edge); the measured error is the "
       "largest |Gouraud screen-space &minus; ground truth| over the pixels all renders cover, against the analytic "
       "bound (&radic;r &minus; 1)/(&radic;r + 1), r = w_far / w_near.</p>\n<p><img src=\"" << a.perspectiveSvg
    << "\" alt=\"perspective error against depth ratio\"></p>\n<table><tr><th>floor length</th><th>r</th>"
       "<th>measured</th><th>bound</th><th>|perspective &minus; truth|</th><th>|screen &minus; perspective|</th>"
       "<th>pixels</th><th>truth</th><th>screen-space</th><th>perspective</th><th>|screen &minus; truth|</th></tr>\n";
  for (const artefacts::PerspectivePoint& p : a.perspective.series) {
    const std::string stem = f + perspectiveImageStem(p.length);
    h << "<tr><td>" << num(p.length, "%g") << "</td><td>" << num(p.r, "%.4g") << "</td><td>" << num(p.measured)
      << "</td><td>" << num(p.bound) << "</td><td>" << num(p.perspectiveVsTruth, "%.2e") << "</td><td>"
      << num(p.measuredRasterOnly) << "</td><td>" << p.pixels << "</td><td>"
      << imgIfExists(dir, stem + "_truth.png", "truth", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_screen.png", "screen-space", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_perspective.png", "perspective-correct", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_screen_error.png", "screen-space error", heatThumb) << "</td></tr>\n";
  }
  h << "</table>\n";

  const artefacts::OrientationResult& o = a.orientation;
  h << "<h2 id=\"orientation\">Orientation: a quad turned about the view axis</h2>\n"
       "<p>A square with vertex values (" << [&] {
         std::string v;
         for (double x : a.orientationValues) v += (v.empty() ? "" : ", ") + num(x, "%g");
         return v;
       }() << ") turned through " << o.anglesDegrees.size()
    << " angles. The value at its centre should not depend on the turn; the spread is max &minus; min across the "
       "turns (centre, and the largest and mean over a grid of surface points).</p>\n<p><img src=\""
    << a.orientationSvg << "\" alt=\"value at the centre against rotation\"></p>\n"
       "<table><tr><th>method</th><th>centre spread</th><th>max spread</th><th>mean spread</th></tr>\n";
  for (const artefacts::OrientationMethod& m : o.methods)
    h << "<tr><td>" << htmlEscape(m.name) << "</td><td>" << num(m.centreSpread) << "</td><td>" << num(m.maxSpread)
      << "</td><td>" << num(m.meanSpread) << "</td></tr>\n";
  h << "</table>\n<p></p><table><tr><th>angle (&deg;)</th>";
  for (const artefacts::OrientationMethod& m : o.methods) h << "<th>" << htmlEscape(m.name) << " centre</th>";
  for (const artefacts::OrientationMethod& m : o.methods) h << "<th>" << htmlEscape(m.name) << "</th>";
  h << "</tr>\n";
  for (std::size_t k = 0; k < o.anglesDegrees.size(); ++k) {
    h << "<tr><td>" << num(o.anglesDegrees[k], "%g") << "</td>";
    for (const artefacts::OrientationMethod& m : o.methods)
      h << "<td>" << (k < m.centreValues.size() ? num(m.centreValues[k]) : std::string()) << "</td>";
    for (const artefacts::OrientationMethod& m : o.methods)
      h << "<td>" << imgIfExists(dir, f + orientationImageStem(int(k)) + "_" + m.name + ".png", m.name, std::min(thumb, 64))
        << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";

  h << "<h2 id=\"silhouette\">Silhouette: a tessellated sphere's outline</h2>\n"
       "<p>Symmetric Hausdorff distance (px) between the coverage of a UV sphere of N segments (rings N/2) and the "
       "exact sphere's, against R(1 &minus; cos(&pi;/N)) with R the projected radius in pixels, and against the hull "
       "inset: R minus the distance from the projected centre to the convex hull of the projected vertices (the "
       "prediction at this finite camera distance; above the bound for coarse meshes seen from close by).</p>\n"
       "<p><img src=\"" << a.silhouetteSvg << "\" alt=\"Hausdorff distance against tessellation\"></p>\n"
       "<table><tr><th>N</th><th>R (px)</th><th>R(1 &minus; cos(&pi;/N))</th><th>hull inset</th><th>raster</th>"
       "<th>tracer on the mesh</th><th>coverage pixels differing</th><th>exact</th><th>mesh</th>"
       "<th>coverage difference</th></tr>\n";
  for (const artefacts::SilhouettePoint& p : a.silhouette.series) {
    const std::string stem = f + silhouetteImageStem(p.segments);
    h << "<tr><td>" << p.segments << "</td><td>" << num(p.radiusPixels, "%.1f") << "</td><td>" << num(p.bound, "%.3f")
      << "</td><td>" << num(p.hullInset, "%.3f") << "</td><td>" << num(p.raster, "%.3f") << "</td><td>"
      << num(p.tracerMesh, "%.3f") << "</td><td>" << p.coverageDifference << "</td><td>"
      << imgIfExists(dir, stem + "_exact.png", "exact sphere", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_mesh.png", "tessellated sphere", thumb) << "</td><td>"
      << imgIfExists(dir, stem + "_coverage_difference.png", "coverage difference", heatThumb) << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  writeTextFileAtomically((fs::path(dir) / a.html).string(), h.str());
}

void artefactsMarkdown(std::ostringstream& md, const ArtefactSection& a) {
  md << "## Artefacts\n\n[artefacts page](" << a.html << ") (with every image); three of `shadelab artefacts`' "
     << "kinds at " << a.viewport.width << "x" << a.viewport.height << ", written to `" << a.folder << "/`.\n\n";
  md << "![perspective error against depth ratio](" << a.perspectiveSvg << ")\n\n"
     << "| floor length | r | measured | (sqrt(r)-1)/(sqrt(r)+1) | \\|perspective - truth\\| |\n"
        "| ---: | ---: | ---: | ---: | ---: |\n";
  for (const artefacts::PerspectivePoint& p : a.perspective.series)
    md << "| " << num(p.length, "%g") << " | " << num(p.r, "%.4g") << " | " << num(p.measured) << " | "
       << num(p.bound) << " | " << num(p.perspectiveVsTruth, "%.2e") << " |\n";
  md << "\n![value at the quad's centre against rotation](" << a.orientationSvg << ")\n\n"
     << "| method | centre spread | max spread | mean spread |\n| --- | ---: | ---: | ---: |\n";
  for (const artefacts::OrientationMethod& m : a.orientation.methods)
    md << "| " << m.name << " | " << num(m.centreSpread) << " | " << num(m.maxSpread) << " | " << num(m.meanSpread)
       << " |\n";
  md << "\n![Hausdorff distance against tessellation](" << a.silhouetteSvg << ")\n\n"
     << "| N | R (px) | R(1-cos(pi/N)) | hull inset | raster | tracer on the mesh |\n"
        "| ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const artefacts::SilhouettePoint& p : a.silhouette.series)
    md << "| " << p.segments << " | " << num(p.radiusPixels, "%.1f") << " | " << num(p.bound, "%.3f") << " | "
       << num(p.hullInset, "%.3f") << " | " << num(p.raster, "%.3f") << " | " << num(p.tracerMesh, "%.3f") << " |\n";
  md << "\n";
}

}  // namespace

double SceneFigure::value(const std::string& key) const {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return NAN;
}

const SceneFigure& ReportPage::figure(const std::string& id) const {
  for (const SceneFigure& f : figures)
    if (f.id == id) return f;
  SHADELAB_CHECK(false && "unknown scene figure");
  return figures.front();
}

ReportSummary writeReport(const std::vector<std::string>& sceneArgs, const std::string& dir,
                          const ReportOptions& o, const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto say = [&](const std::string& s) { if (progress) progress(s); };
  if (o.referenceSpp < 1) throw InputError("", "--reference-spp", "must be >= 1");
  if (o.spp < 1) throw InputError("", "--spp", "must be >= 1");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "-o", "cannot create the output folder: " + ec.message());

  // The scene list: files, and the name sphere-gallery (also what no scene at all means) for
  // the generated spheres at galleryTessellations, whose sweep gives the index's plots.
  std::vector<SceneInput> scenes;
  TradeoffGroup gallery;
  const bool isGallery = sceneArgs.empty() || std::find(sceneArgs.begin(), sceneArgs.end(), kSphereGallery) != sceneArgs.end();
  const auto addScene = [&](std::string stem, const std::string& path, bool gallerySphere) {
    for (char& c : stem)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    std::string name = stem;
    for (int k = 2; std::any_of(scenes.begin(), scenes.end(), [&](const SceneInput& e) { return e.name == name; }); ++k)
      name = stem + "-" + std::to_string(k);
    scenes.push_back({name, path, gallerySphere});
  };
  for (const std::string& s : sceneArgs.empty() ? std::vector<std::string>{kSphereGallery} : sceneArgs) {
    if (s == kSphereGallery) {
      if (!gallery.paths.empty()) continue;  // named twice
      fs::create_directories(fs::path(dir) / "scenes");
      gallery = makeSphereGallery(o.galleryTessellations, (fs::path(dir) / "scenes").string());
      for (std::size_t i = 0; i < gallery.paths.size(); ++i)
        addScene("sphere-" + std::to_string(gallery.tessellations[i]), gallery.paths[i], true);
    } else {
      if (!fs::exists(s))
        throw InputError(s, "SCENE", "no such file; give .gltf/.glb scenes, sphere-gallery, or none for the default gallery");
      addScene(fs::path(s).stem().string(), s, false);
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
    to.aovs.coverage = true;  // the silhouette figure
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
    std::vector<RenderOutput> renders;  // in the order of variants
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
      ro.aovs.coverage = true;  // the silhouette and perspective figures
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
      renders.push_back(std::move(out));
    }
    // One scale per scene, so the heatmaps of the methods can be compared with each other.
    for (std::size_t i = 0; i < absMaps.size(); ++i) {
      compare::HeatmapOptions ho;
      ho.scaleMax = scaleMax > 0 ? scaleMax : 1.0;
      ho.title = "abs error";
      writeImage((fs::path(dir) / page.images[i + 1].heatmap).string(), compare::renderHeatmap(absMaps[i].errorMap, ho));
    }

    // renders: flat, gouraud-perspective, gouraud-screen, phong-perspective, phong-screen
    page.figures.push_back(silhouetteFigure(scene, truth, renders[1], o.referenceSpp));
    page.figures.push_back(
        perspectiveFigure(scene, renders[2], renders[1], dir, in.name + "/gouraud-screen-vs-perspective.png"));
    page.figures.push_back(highlightFigure(scene, truth, renders[1], renders[3]));

    if (o.tradeoff && !in.gallerySphere) {
      say(in.name + ": trade-off sweep");
      // The file's own mesh, and its declared surfaces re-tessellated at the gallery's counts.
      TradeoffGroup g{in.name, {in.path}, {0}, o.galleryTessellations};
      const TradeoffResult r = runTradeoff(g, sweep);
      page.tradeoffSvg = in.name + "/tradeoff.svg";
      writeTextFileAtomically((fs::path(dir) / page.tradeoffSvg).string(), tradeoffSvg(r));
      writeTextFileAtomically((fs::path(dir) / in.name / "tradeoff.json").string(), tradeoffJson({r}));
    }
    if (o.tradeoff && in.gallerySphere) page.tradeoffSvg = "tradeoff.svg";

    // ---- the scene page ----
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadelab report: "
      << htmlEscape(in.name) << "</title>\n<style>" << kStyle << "</style></head><body>\n";
    h << "<p><a href=\"index.html\">&larr; index</a></p>\n<h1>" << htmlEscape(in.name) << "</h1>\n";
    // A generated sphere lives in the report's own folder: name it relative to the page.
    const std::string shownPath = in.gallerySphere ? fs::relative(in.path, dir).generic_string() : in.path;
    h << "<p>Scene <code>" << htmlEscape(shownPath) << "</code>, " << W << "x" << H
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
    figuresHtml(h, page, o.artefacts);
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

  // ---- artefacts section ----
  if (o.artefacts) {
    say("artefacts: perspective, orientation, silhouette");
    ArtefactSectionOptions ao = o.artefactRuns;
    ao.viewport = o.viewport;
    summary.artefacts = runArtefactSection(dir, ao);
    writeArtefactsPage(dir, summary.artefacts);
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
  if (summary.artefacts.ran)
    idx << "<h2>Artefacts</h2>\n<p><a href=\"" << summary.artefacts.html
        << "\">The artefacts page</a>: perspective error against depth ratio, orientation dependence of a quad, "
           "silhouette distance against tessellation, each against its analytic prediction.</p>\n";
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
  // One line per scene first, so a reader finds the scene before scrolling through them all.
  if (!summary.pages.empty()) {
    md << "RMS error against the ground truth, in 8-bit steps (x 255):\n\n| scene |";
    for (std::size_t i = 1; i < summary.pages[0].images.size(); ++i) md << " " << summary.pages[0].images[i].id << " |";
    md << "\n| --- |";
    for (std::size_t i = 1; i < summary.pages[0].images.size(); ++i) md << " ---: |";
    md << "\n";
    for (const ReportPage& p : summary.pages) {
      md << "| [" << p.name << "](#" << p.name << ") |";
      for (std::size_t i = 1; i < p.images.size(); ++i) md << " " << num(p.images[i].rms * 255.0, "%.2f") << " |";
      md << "\n";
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
    figuresMarkdown(md, p);
    if (!p.tradeoffSvg.empty() && p.tradeoffSvg != "tradeoff.svg") md << "\n![time against error](" << p.tradeoffSvg << ")\n";
    md << "\n";
  }
  if (summary.artefacts.ran) artefactsMarkdown(md, summary.artefacts);
  writeTextFileAtomically((fs::path(dir) / "README.md").string(), md.str());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace shadelab::report
