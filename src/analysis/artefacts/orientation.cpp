// The orientation artefact (orientation.h): a quad's interpolation depends on its rotation about the view
// axis.
#include "src/analysis/artefacts/orientation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {

const OrientationMethod& OrientationResult::method(const std::string& name) const {
  for (const OrientationMethod& m : methods)
    if (m.name == name) return m;
  SHADELAB_CHECK(false && "unknown orientation method");
  return methods.front();
}

void validate(const OrientationOptions& o, const RunContext& c) {
  if (o.angles < 2 || o.angles > 360) throw InputError("", "--angles", "must be in 2..360");
  if (o.gridPoints < 1 || o.gridPoints > 64) throw InputError("", "--grid-points", "must be in 1..64");
  if (o.values.size() != 4) throw InputError("", "--values", "a quad needs 4 values, e.g. 1,0,1,0");
  validate(c);
}

OrientationResult runOrientation(const OrientationOptions& o, const RunContext& c) {
  validate(o, c);
  OrientationResult result;
  const std::vector<std::string> names{"gouraud-native", "gouraud-triangulated", "tracer"};
  // values[method][angle][point]
  std::vector<std::vector<std::vector<double>>> values(names.size());
  // Sample points in the quad's bilinear coordinates; the centre first.
  std::vector<glm::dvec2> uv{{0.5, 0.5}};
  for (int i = 0; i < o.gridPoints; ++i)
    for (int j = 0; j < o.gridPoints; ++j) {
      const double u = (i + 0.5) / o.gridPoints * 0.9 + 0.05, v = (j + 0.5) / o.gridPoints * 0.9 + 0.05;
      if (!(std::abs(u - 0.5) < 1e-12 && std::abs(v - 0.5) < 1e-12)) uv.push_back({u, v});
    }
  ProgressBar bar("artefacts orientation", o.angles);
  for (int k = 0; k < o.angles; ++k) {
    bar.advance();
    const double angle = 180.0 * k / o.angles;
    result.anglesDegrees.push_back(angle);
    generate::PolygonOptions po;
    po.sides = 4;
    po.values = o.values;
    po.rotateDegrees = angle;
    const std::string name = "orientation_" + std::to_string(k);
    const Scene scene = writeAndLoad(generate::makePolygonScene(po, unlitCommon()), c, name);
    SHADELAB_CHECK_EQ(scene.meshes.size(), std::size_t(1));
    const Mesh& mesh = scene.meshes[0];
    SHADELAB_CHECK_EQ(mesh.polygons.size(), std::size_t(1));
    std::vector<glm::dvec3> corner;
    for (std::uint32_t i = 0; i < 4; ++i) corner.push_back(mesh.positionsEye[mesh.polygonVertices[i]]);
    const RenderOutput renders[3] = {
        renderRaster(scene, c, render::Method::Gouraud, render::Interpolation::Perspective,
                     render::PolygonMode::Native),
        renderRaster(scene, c, render::Method::Gouraud, render::Interpolation::Perspective,
                     render::PolygonMode::Triangulate),
        renderTruth(scene, c)};
    for (std::size_t m = 0; m < names.size(); ++m) {
      std::vector<double> pv;
      for (const glm::dvec2& q : uv) {
        const glm::dvec3 pEye = (1 - q.x) * (1 - q.y) * corner[0] + q.x * (1 - q.y) * corner[1] +
                                q.x * q.y * corner[2] + (1 - q.x) * q.y * corner[3];
        const glm::dvec3 w = windowFromEye(scene.camera, c.viewport, pEye);
        pv.push_back(sampleBilinear(renders[m].color, w.x, double(c.viewport.height) - w.y));
      }
      values[m].push_back(pv);
      writePng(c, name + "_" + names[m], renders[m].color);
    }
  }
  for (std::size_t m = 0; m < names.size(); ++m) {
    OrientationMethod om;
    om.name = names[m];
    const std::vector<double> spread = spreadAcross(values[m]);
    om.centreSpread = spread[0];
    om.maxSpread = *std::max_element(spread.begin(), spread.end());
    double sum = 0;
    for (double s : spread) sum += s;
    om.meanSpread = sum / double(spread.size());
    for (const auto& perAngle : values[m]) om.centreValues.push_back(perAngle[0]);
    result.methods.push_back(om);
  }
  return result;
}

json OrientationResult::toJson() const {
  json j;
  j["kind"] = "orientation";
  j["description"] =
      "a quad rotated about the view axis: spread (max - min) across the rotations of the value at "
      "fixed surface points, per method";
  j["angles_degrees"] = anglesDegrees;
  j["methods"] = json::array();
  for (const OrientationMethod& m : methods)
    j["methods"].push_back({{"name", m.name},
                            {"centre_spread", m.centreSpread},
                            {"max_spread", m.maxSpread},
                            {"mean_spread", m.meanSpread},
                            {"centre_values", m.centreValues}});
  return j;
}

std::string OrientationResult::table() const {
  std::ostringstream s;
  s << "orientation: spread of the value across " << anglesDegrees.size() << " rotations\n";
  s << "  method                 centre      max     mean\n";
  for (const OrientationMethod& m : methods) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-20s %8.4f %8.4f %8.4f\n", m.name.c_str(), m.centreSpread,
                  m.maxSpread, m.meanSpread);
    s << line;
  }
  return s.str();
}

}  // namespace shadelab::artefacts
