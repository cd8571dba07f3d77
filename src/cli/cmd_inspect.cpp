// shadelab inspect: what a scene holds, or what is drawn at one pixel: every term of the
// lighting model for the ground truth (--method trace), or the rasterizer's primitive,
// vertices, barycentrics and interpolated value beside the ground truth (flat, gouraud, phong).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "src/cli/commands.h"
#include "src/core/util/error.h"
#include "src/render/render.h"
#include "src/render/scene_summary.h"

namespace shadelab::cli {

namespace {

// One coordinate of --pixel: a whole number names a pixel (its centre is the sample), a number
// with a fraction (10.25, 20.0, 1e1) is the sample point itself, in pixel units.
struct Coordinate {
  double value = 0;
  bool whole = false;
};

bool parseCoordinate(const std::string& text, Coordinate* out) {
  if (text.empty()) return false;
  const std::size_t digitsFrom = (text[0] == '+' || text[0] == '-') ? 1 : 0;
  out->whole = digitsFrom < text.size() && std::all_of(text.begin() + std::ptrdiff_t(digitsFrom), text.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
  char* end = nullptr;
  out->value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out->value);
}

// The sample point of --pixel in window coordinates (y up), and the pixel it falls in.
struct SamplePoint {
  double xWindow = 0, yWindow = 0;
  int pixelX = 0, fileRow = 0, glRow = 0;
  bool whole = false;  // both coordinates whole: a pixel's centre
};

SamplePoint parsePixel(const std::string& text, const Viewport& vp, bool glRows) {
  const std::size_t comma = text.find(',');
  Coordinate x, y;
  if (comma == std::string::npos || !parseCoordinate(text.substr(0, comma), &x) ||
      !parseCoordinate(text.substr(comma + 1), &y))
    throw InputError("", "--pixel",
                     "'" + text +
                         "' is not X,Y (for example 256,100 for a pixel's centre, or 10.25,20.5 for a "
                         "point in pixel units)");
  const std::string outside = "'" + text + "' is outside the " + std::to_string(vp.width) + "x" +
                              std::to_string(vp.height) + " image" +
                              (glRows ? " (--gl-rows: Y counts from the bottom row)" : "");
  SamplePoint p;
  p.whole = x.whole && y.whole;
  if (x.whole && (x.value < 0 || x.value >= vp.width)) throw InputError("", "--pixel", outside);
  if (y.whole && (y.value < 0 || y.value >= vp.height)) throw InputError("", "--pixel", outside);
  p.xWindow = x.whole ? x.value + 0.5 : x.value;
  // File rows count down from the top edge (y_w = H - Y); GL rows up from the bottom (y_w = Y).
  const double rowsDown = y.whole ? y.value + 0.5 : y.value;
  p.yWindow = glRows ? rowsDown : vp.height - rowsDown;
  if (!(p.xWindow >= 0 && p.xWindow < vp.width && p.yWindow >= 0 && p.yWindow < vp.height))
    throw InputError("", "--pixel", outside);
  p.pixelX = int(std::floor(p.xWindow));
  p.glRow = int(std::floor(p.yWindow));
  p.fileRow = fileRowFromGlRow(p.glRow, vp.height);
  return p;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string fmt(const glm::dvec3& v) {
  return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ")";
}

std::string describeRasterSample(const render::Request& request, const SamplePoint& sp,
                                 const render::RasterSampleReport& report) {
  const raster::PixelProbe& p = report.probe;
  const raster::RasterOptions o = render::rasterOptions(request);
  std::ostringstream s;
  s << render::methodName(request.method) << " ("
    << (o.interpolation == raster::Interpolation::Perspective ? "perspective" : "screen") << ", "
    << (o.evaluation == raster::Evaluation::Incremental ? "incremental" : "direct") << ", polygons "
    << (o.polygons == raster::PolygonMode::Native ? "native" : "triangulate") << ", subpixel bits "
    << o.subpixelBits << "), " << o.viewport.width << "x" << o.viewport.height << "\n";
  s << "sample: window (" << fmt(p.window.x) << ", " << fmt(p.window.y) << ") in pixel (" << sp.pixelX << ", "
    << sp.fileRow << ") file row, GL row " << sp.glRow;
  if (p.onSampleGrid)
    s << "; the render's sample (column " << p.sampleColumn << ", row " << p.sampleRow << ")\n";
  else
    s << "; off the render's sample grid (render() draws nothing here itself)\n";
  if (p.culledCovering > 0)
    s << "back faces culled here: " << p.culledCovering << " (single-sided materials)\n";
  if (!p.covered) {
    s << "no primitive covers the sample: background " << fmt(p.background) << "\n";
  } else {
    const raster::ProbeFragment& w = p.winner;
    s << "covered by: " << p.meshName << " (node " << p.nodeIndex << ", mesh " << p.meshIndex
      << ", primitive " << p.primitiveIndex << "), " << (p.native ? "polygon " : "triangle ") << w.primitive;
    if (!p.native && w.fanTriangle > 0) s << " (fan triangle " << w.fanTriangle << " of the clipped polygon)";
    s << ", primid " << w.primid << ", " << (w.frontFacing ? "front" : "back") << " face"
      << (p.backFaceColors ? " lit with the back colours (two-sided lighting)" : "")
      << (p.clipped ? ", clipped" : "") << "\n";
    s << "depth test (LESS, in drawing order):";
    for (const raster::ProbeFragment& f : p.fragments)
      s << " primid " << f.primid << " z_w " << fmt(f.depth) << (f.passes ? " passes;" : " fails;");
    s << " primid " << w.primid << " wins\n";
    s << "vertices (window x, y, z_w, 1/w):\n";
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      const raster::ProbeVertex& v = p.vertices[i];
      s << "  v" << i << " ";
      if (v.meshVertex >= 0)
        s << "mesh vertex " << v.meshVertex;
      else
        s << "made by the clipper";
      s << (v.provoking ? " (provoking)" : "") << ": (" << fmt(v.x) << ", " << fmt(v.y) << "), z_w "
        << fmt(v.z) << ", 1/w " << fmt(v.invW) << "\n";
      if (request.method == render::Method::Phong)
        s << "     pEye " << fmt(v.pEye) << " nEye " << fmt(v.nEye) << " vertex colour " << fmt(v.vertexColor)
          << "\n";
      else if (v.hasColors)
        s << "     lit front " << fmt(v.colorFront) << " back " << fmt(v.colorBack) << " (uses "
          << (p.backFaceColors ? "back" : "front") << ")\n";
    }
    if (p.hasBarycentrics) {
      const glm::dvec3 b = p.screenBarycentric, q = p.perspectiveBarycentric;
      s << "barycentrics of v0, v1, v2: screen-space " << fmt(b) << " (sum " << fmt(b.x + b.y + b.z)
        << "), perspective-correct " << fmt(q) << " (sum " << fmt(q.x + q.y + q.z) << ")\n";
    } else {
      s << "native polygon: interpolated along edge v" << p.leftEdge[0] << "-v" << p.leftEdge[1] << " at t "
        << fmt(p.leftT) << " and edge v" << p.rightEdge[0] << "-v" << p.rightEdge[1] << " at t "
        << fmt(p.rightT) << ", then along the span at t " << fmt(p.spanT) << "\n";
    }
    s << "interpolated (" << p.evaluation << "): z_w " << fmt(p.depth) << ", 1/w " << fmt(p.invW) << "\n";
    switch (request.method) {
      case render::Method::Flat:
        s << "  flat colour (provoking vertex) " << fmt(p.interpolatedColor) << "\n";
        break;
      case render::Method::Gouraud: s << "  colour " << fmt(p.interpolatedColor) << "\n"; break;
      default:
        s << "  pEye " << fmt(p.pEye) << " nEye " << fmt(p.nEye) << " normalised " << fmt(p.nEyeNormalized)
          << " vertex colour " << fmt(p.vertexColor) << "\n";
        break;
    }
    if (p.hasFog) s << "  fog coordinate " << fmt(p.fogCoordinate) << "\n";
  }
  const glm::dvec3 raster = p.covered ? glm::dvec3(p.color) : p.background;
  s << "rasterizer colour " << fmt(raster)
    << (!p.covered       ? " (background)"
        : p.onSampleGrid ? " (written to the framebuffer)"
                         : " (what a sample here would receive)")
    << "\n";
  const tracer::SampleTruth& t = report.truth;
  s << "ground truth (trace, exact surfaces where declared) " << fmt(glm::dvec3(t.color));
  if (t.hit)
    s << ": " << t.meshName << ", primid " << t.primid << ", pEye " << fmt(t.pEye) << ", z_w "
      << fmt(t.windowDepth) << "\n";
  else
    s << ": no hit, background\n";
  const glm::dvec3 d = raster - glm::dvec3(t.color);
  s << "difference (rasterizer - truth) " << fmt(d) << ", max |d| "
    << fmt(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)})) << "\n";
  return s.str();
}

}  // namespace

void addInspectCommand(CLI::App& app, CommandResult& result) {
  struct Args {
    std::string scene, pixel, method = "trace";
    ViewOptions view;
    std::string geometry = "auto";
    bool glRows = false;
    RasterFlags raster;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Print a scene's counts, camera, eye-space lights, materials, feature mask and warnings; with --pixel, "
      "what is drawn at that pixel: every term of the lighting model (--method trace), or the rasterizer's "
      "primitive, vertices, barycentrics and interpolated value beside the ground truth (flat, gouraud, "
      "phong)");
  cmd->add_option("scene", args->scene, kSceneFileHelp)->required();
  addViewOptions(cmd, args->view);
  cmd->add_option("--pixel", args->pixel,
                  "X,Y: whole numbers explain the centre sample of pixel X (from the left), Y (file row from "
                  "the top); numbers with a fraction (10.25,20.5) are the sample point itself in pixel units "
                  "(rasterizer methods only; 10.5,20.5 is pixel 10,20's centre)");
  cmd->add_flag("--gl-rows", args->glRows,
                "With --pixel: Y counts from the bottom row, as glReadPixels and GL's window coordinates do");
  cmd->add_option("--method", args->method,
                  "With --pixel: trace (every term of the model at the ground truth's hit) or flat, gouraud, "
                  "phong (the rasterizer's explanation of the sample, and the difference from the truth)")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "flat", "gouraud", "phong"}));
  CLI::Option* geometry =
      cmd->add_option("--geometry", args->geometry, "With --pixel and --method trace: exact, mesh or auto")
          ->capture_default_str()
          ->check(CLI::IsMember({"auto", "exact", "mesh"}));
  auto* raster = cmd->add_option_group(
      "rasterizer", "With --pixel and --method flat|gouraud|phong, as for render (refused with trace)");
  args->raster.add(raster);
  cmd->callback([=, &result] {
    const Viewport vp = parseSize(args->view.size);
    render::Request request;
    request.method = render::parseMethod(args->method);
    request.viewport = vp;
    request.threads = args->view.threads;
    request.progress = false;
    if (!render::isRasterMethod(request.method) || geometry->count())
      request.trace.geometry = args->geometry == "exact"  ? render::Geometry::Exact
                               : args->geometry == "mesh" ? render::Geometry::Mesh
                                                          : render::Geometry::Auto;
    args->raster.apply(request.raster);
    render::validate(request);
    if (args->pixel.empty() && (request.method != render::Method::Trace || args->glRows))
      throw InputError("", render::isRasterMethod(request.method) ? "--method" : "--gl-rows",
                       "applies to --pixel only; add --pixel X,Y");
    SamplePoint sample;
    if (!args->pixel.empty()) {
      sample = parsePixel(args->pixel, vp, args->glRows);
      if (!sample.whole && !render::isRasterMethod(request.method))
        throw InputError("", "--pixel",
                         "'" + args->pixel +
                             "': --method trace explains a pixel's centre; give whole numbers, or a point "
                             "with --method flat, gouraud or phong");
    }
    stopAfterValidation();
    const Scene scene = loadSceneForCommand(args->scene, args->view);
    if (args->pixel.empty()) {
      std::fputs(describeScene(scene, vp).c_str(), stdout);
      result.exitCode = 0;
      return;
    }
    if (render::isRasterMethod(request.method)) {
      const render::RasterSampleReport report =
          render::inspectRasterSample(scene, request, sample.xWindow, sample.yWindow);
      std::fputs(describeRasterSample(request, sample, report).c_str(), stdout);
    } else {
      std::fputs(render::inspectPixel(scene, request, sample.pixelX, sample.fileRow).c_str(), stdout);
    }
    result.exitCode = 0;
  });
}

}  // namespace shadelab::cli
