// The machband artefact (machband.h): the kink of Gouraud's piecewise-linear shading at triangle edges.
#include "src/analysis/artefacts/machband.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {

const MachbandMethod& MachbandResult::method(const std::string& name) const {
  for (const MachbandMethod& m : methods)
    if (m.name == name) return m;
  SHADELAB_CHECK(false && "unknown machband method");
  return methods.front();
}

void validate(const MachbandOptions& o, const RunContext& c) {
  if (o.segments < 3 || o.segments > 4096) throw InputError("", "--sphere-segments", "must be in 3..4096");
  if (!(o.rowOffset > -0.9 && o.rowOffset < 0.9))
    throw InputError("", "--row-offset", "must be in (-0.9, 0.9)");
  if (!(o.dogSigma > 0 && o.dogSigma < 50)) throw InputError("", "--dog-sigma", "must be in (0, 50)");
  validate(c);
}

MachbandResult runMachband(const MachbandOptions& o, const RunContext& c) {
  validate(o, c);
  generate::CommonOptions common;
  common.material.front.specular = {0, 0, 0, 1};  // diffuse only: the smooth part Mach bands need
  generate::LightSpec light;
  light.direction = {1.0, -0.3, -0.6};  // from the left: the row runs along the gradient
  common.lights.lights = {light};
  generate::SphereOptions so;
  so.segments = o.segments;
  so.rings = std::max(2, o.segments / 2);
  const Scene scene = writeAndLoad(generate::makeSphereScene(so, common), c, "machband");
  const RenderOutput truth = renderTruth(scene, c);
  // The rasterized methods also give primitive ids: where the row crosses a triangle edge.
  auto rasterized = [&](render::Method method) {
    render::Request r = requestFor(c, method);
    r.aovs.primid = true;
    return render::render(scene, r);
  };
  const RenderOutput gouraud = rasterized(render::Method::Gouraud);
  const RenderOutput phong = rasterized(render::Method::Phong);
  const RenderOutput flat = rasterized(render::Method::Flat);

  const Mesh& mesh = scene.meshes.at(0);
  const glm::dvec3 centreEye = glm::dvec3(mesh.eyeFromModel * glm::dvec4(mesh.surface->center, 1.0));
  const glm::dvec3 cw = windowFromEye(scene.camera, c.viewport, centreEye);
  const double focalPixels = 0.5 * c.viewport.height / std::tan(0.5 * scene.camera.yfovRadians);
  const double radiusPx =
      focalPixels * std::tan(std::asin(std::min(1.0, mesh.surface->radius / glm::length(centreEye))));
  const int w = c.viewport.width, h = c.viewport.height;
  MachbandResult result;
  result.row = std::clamp(int(std::floor(double(h) - (cw.y + o.rowOffset * radiusPx))), 0, h - 1);
  const int y = result.row;
  const auto inside = fullyCoveredInAll({&truth, &gouraud, &phong, &flat});
  // The covered run of the row, with 3 pixels kept off the silhouette.
  int x0 = w, x1 = -1;
  for (int x = 0; x < w; ++x)
    if (inside[std::size_t(y) * w + x]) x0 = std::min(x0, x), x1 = std::max(x1, x);
  x0 += 3, x1 -= 3;
  if (x1 - x0 < 8)
    throw InputError("", "--row-offset", "the profile row misses the sphere; use a smaller offset");
  const int primCh = gouraud.aovs.channelIndex("primid");
  SHADELAB_CHECK(primCh >= 0);
  std::vector<char> edgeAfter(std::size_t(w), 0);  // an edge between x and x + 1
  for (int x = x0; x < x1; ++x)
    edgeAfter[x] = gouraud.aovs.at(x, y, primCh) != gouraud.aovs.at(x + 1, y, primCh);
  const std::vector<std::pair<std::string, const RenderOutput*>> methods{
      {"gouraud", &gouraud}, {"phong", &phong}, {"flat", &flat}, {"truth", &truth}};
  const std::vector<double> truthProfile = rowProfile(truth.color, y, 0, x0, x1);
  const std::vector<double> truthDog = differenceOfGaussians(truthProfile, o.dogSigma);
  for (const auto& [name, render] : methods) {
    const std::vector<double> p = rowProfile(render->color, y, 0, x0, x1);
    MachbandMethod m;
    m.name = name;
    int edges = 0, others = 0;
    double sumEdge = 0, sumOther = 0;
    for (std::size_t i = 1; i + 2 < p.size(); ++i) {
      // The kink across the gap between samples i and i + 1: (p[i+2]-p[i+1]) - (p[i]-p[i-1]).
      const double jump = std::abs(slopeJump(p, i) + slopeJump(p, i + 1));
      if (edgeAfter[std::size_t(x0) + i]) {
        ++edges, sumEdge += jump;
        m.maxEdgeJump = std::max(m.maxEdgeJump, jump);
      } else if (!edgeAfter[std::size_t(x0) + i - 1] && !edgeAfter[std::size_t(x0) + i + 1]) {
        ++others, sumOther += jump;
      }
    }
    result.edgeCrossings = edges;
    m.meanEdgeJump = edges ? sumEdge / edges : 0;
    m.meanOffEdgeJump = others ? sumOther / others : 0;
    const std::vector<double> dog = differenceOfGaussians(p, o.dogSigma);
    const std::size_t margin = std::size_t(std::ceil(3 * 1.6 * o.dogSigma));
    for (std::size_t i = margin; i + margin < dog.size(); ++i) {
      m.maxDog = std::max(m.maxDog, std::abs(dog[i]));
      m.maxDogMinusTruth = std::max(m.maxDogMinusTruth, std::abs(dog[i] - truthDog[i]));
    }
    result.methods.push_back(m);
  }
  // The images, with the profile row marked on a copy of the Gouraud render.
  writePng(c, "machband_truth", truth.color);
  writePng(c, "machband_gouraud", gouraud.color);
  writePng(c, "machband_phong", phong.color);
  Image marked = gouraud.color;
  for (int x = 0; x < w; ++x)
    if (x < x0 || x > x1) marked.at(x, y, 0) = 1.0f, marked.at(x, y, 1) = 0.0f, marked.at(x, y, 2) = 0.0f;
  writePng(c, "machband_profile_row", marked);
  return result;
}

json MachbandResult::toJson() const {
  json j;
  j["kind"] = "machband";
  j["description"] =
      "a diffuse sphere: the jump of the first derivative (slope) of a row profile across the "
      "triangle edges it crosses, and the difference-of-Gaussians response, per method";
  j["row"] = row;
  j["edge_crossings"] = edgeCrossings;
  j["methods"] = json::array();
  for (const MachbandMethod& m : methods)
    j["methods"].push_back({{"name", m.name},
                            {"mean_edge_slope_jump", m.meanEdgeJump},
                            {"max_edge_slope_jump", m.maxEdgeJump},
                            {"mean_off_edge_slope_jump", m.meanOffEdgeJump},
                            {"max_dog", m.maxDog},
                            {"max_dog_minus_truth", m.maxDogMinusTruth}});
  return j;
}

std::string MachbandResult::table() const {
  std::ostringstream s;
  s << "machband: slope jumps at " << edgeCrossings << " edge crossings of row " << row << "\n";
  s << "  method   edge-mean  edge-max  off-edge   maxDoG  DoG-truth\n";
  for (const MachbandMethod& m : methods) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-8s %9.5f %9.5f %9.5f %8.5f %10.5f\n", m.name.c_str(),
                  m.meanEdgeJump, m.maxEdgeJump, m.meanOffEdgeJump, m.maxDog, m.maxDogMinusTruth);
    s << line;
  }
  return s.str();
}

}  // namespace shadelab::artefacts
