// The fog artefact (fog.h): per-vertex vs per-pixel, eye-plane vs radial distance as the camera
// turns.
#include "src/analysis/artefacts/fog.h"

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

void validate(const FogOptions& o, const RunContext& c) {
  if (o.yawDegrees.empty()) throw InputError("", "--yaw", "give at least one angle");
  for (double yaw : o.yawDegrees)
    if (!(std::abs(yaw) <= 60)) throw InputError("", "--yaw", "each angle must be in [-60, 60] degrees");
  if (!(o.end > o.start && o.start >= 0)) throw InputError("", "--fog-range", "needs 0 <= start < end");
  validate(c);
}

FogResult runFog(const FogOptions& o, const RunContext& c) {
  validate(o, c);
  FogResult r;
  std::vector<std::vector<double>> centreEye, centreRad;
  ProgressBar bar("artefacts fog", std::int64_t(o.yawDegrees.size()));
  for (std::size_t k = 0; k < o.yawDegrees.size(); ++k) {
    bar.advance();
    const double yaw = o.yawDegrees[k] * kPi / 180.0;
    // A white wall (lighting off) in z = 0, black fog: the pixel value is the fog factor. The
    // camera stands at (0, 0, 3) and turns in place.
    generate::GridOptions go;
    go.cellsU = 8, go.cellsV = 8;
    go.size = {16.0, 16.0};
    FogPoint p;
    p.yaw = o.yawDegrees[k];
    RenderOutput truths[2], gouraud[2], phong[2];
    Scene scenes[2];
    for (int d = 0; d < 2; ++d) {
      generate::CommonOptions common = unlitCommon();
      common.material.front.diffuse = {1, 1, 1, 1};
      common.camera.position = glm::dvec3(0, 0, 3);
      common.camera.lookAt = glm::dvec3(0, 0, 3) + glm::dvec3(std::sin(yaw), 0, -std::cos(yaw));
      common.camera.yfovDegrees = 60;
      common.state.fog.mode = FogMode::Linear;
      common.state.fog.start = o.start;
      common.state.fog.end = o.end;
      common.state.fog.color = {0, 0, 0};
      common.state.fog.distance = d == 0 ? FogDistance::EyePlane : FogDistance::Radial;
      const std::string name = std::string("fog_yaw") + fmt(p.yaw) + (d == 0 ? "_eyeplane" : "_radial");
      scenes[d] = writeAndLoad(generate::makeGridScene(go, common), c, name);
      truths[d] = renderTruth(scenes[d], c);
      gouraud[d] = renderRaster(scenes[d], c, render::Method::Gouraud);
      phong[d] = renderRaster(scenes[d], c, render::Method::Phong);
      writePng(c, name + "_truth", truths[d].color);
      writePng(c, name + "_gouraud", gouraud[d].color);
    }
    const auto mask =
        fullyCoveredInAll({&truths[0], &truths[1], &gouraud[0], &gouraud[1], &phong[0], &phong[1]});
    p.eyePlaneVsRadial = errorOf("", truths[0].color, truths[1].color, mask).max;
    p.gouraudEyePlane = errorOf("", gouraud[0].color, truths[0].color, mask).max;
    p.gouraudRadial = errorOf("", gouraud[1].color, truths[1].color, mask).max;
    p.phongEyePlane = errorOf("", phong[0].color, truths[0].color, mask).max;
    p.phongRadial = errorOf("", phong[1].color, truths[1].color, mask).max;
    // The wall's centre point (world origin): eye space from the camera's frame.
    const glm::dvec3 originEye =
        glm::dvec3(glm::inverse(scenes[0].camera.worldFromEye) * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 win = windowFromEye(scenes[0].camera, c.viewport, originEye);
    p.centreEyePlane = sampleBilinear(truths[0].color, win.x, c.viewport.height - win.y);
    p.centreRadial = sampleBilinear(truths[1].color, win.x, c.viewport.height - win.y);
    centreEye.push_back({p.centreEyePlane});
    centreRad.push_back({p.centreRadial});
    writeHeat(c, std::string("fog_yaw") + fmt(p.yaw) + "_eyeplane_vs_radial",
              absDifference(truths[0].color, truths[1].color, mask), mask, "eye-plane vs radial");
    r.series.push_back(p);
  }
  r.centreSpreadEyePlane = spreadAcross(centreEye)[0];
  r.centreSpreadRadial = spreadAcross(centreRad)[0];
  return r;
}

json FogResult::toJson() const {
  json j;
  j["kind"] = "fog";
  j["description"] =
      "linear black fog on a white wall, the camera turning in place: eye-plane against radial "
      "fog distance (tracer), per-vertex (Gouraud) against per-pixel (tracer) for each, and the "
      "fog at the wall's centre point across the turn";
  j["series"] = json::array();
  for (const FogPoint& p : series)
    j["series"].push_back({{"yaw_degrees", p.yaw},
                           {"eye_plane_vs_radial_max", p.eyePlaneVsRadial},
                           {"gouraud_vs_truth_eye_plane_max", p.gouraudEyePlane},
                           {"gouraud_vs_truth_radial_max", p.gouraudRadial},
                           {"phong_vs_truth_eye_plane_max", p.phongEyePlane},
                           {"phong_vs_truth_radial_max", p.phongRadial},
                           {"centre_eye_plane", p.centreEyePlane},
                           {"centre_radial", p.centreRadial}});
  j["centre_spread_eye_plane"] = centreSpreadEyePlane;
  j["centre_spread_radial"] = centreSpreadRadial;
  return j;
}

std::string FogResult::table() const {
  std::ostringstream s;
  s << "fog: eye-plane vs radial distance as the camera turns (max abs differences)\n";
  s << "  yaw  eye-vs-radial  gouraud(eye) gouraud(rad)  phong(eye) phong(rad)  centre(eye) centre(rad)\n";
  for (const FogPoint& p : series) {
    char line[200];
    std::snprintf(line, sizeof line, "  %4.0f %13.4f %13.4f %12.4f %11.4f %10.4f %12.4f %11.4f\n", p.yaw,
                  p.eyePlaneVsRadial, p.gouraudEyePlane, p.gouraudRadial, p.phongEyePlane, p.phongRadial,
                  p.centreEyePlane, p.centreRadial);
    s << line;
  }
  char line[160];
  std::snprintf(line, sizeof line, "  centre spread across the turn: eye-plane %.4f, radial %.4f\n",
                centreSpreadEyePlane, centreSpreadRadial);
  s << line;
  return s.str();
}

}  // namespace shadelab::artefacts
