// Each artefact run on a case whose answer is known analytically or by construction.
#include "src/analysis/artefacts/artefact_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

#include "src/analysis/artefacts/measures.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/support/temp_dir.h"

constexpr double kPiForTest = 3.14159265358979323846;

namespace shadelab::artefacts {
namespace {

// A fresh, empty folder for one test's run (tests/support/temp_dir.h).
std::string freshDir(const std::string& name) {
  return test::tempDir("artefacts-" + name, test::TempDirState::Emptied).string();
}

RunContext smallContext(const std::string& dir, int size = 160) {
  RunContext c;
  c.outDir = dir;
  c.viewport = {size, size};
  c.writeImages = false;
  return c;
}

// The value runs 0..1 from the floor's near to its far edge, so |screen - truth| is the
// parameter error; its maximum over the floor is the analytic (sqrt r - 1)/(sqrt r + 1),
// attained on a line across the floor, so pixel sampling finds it to within the value's change
// over about a pixel.
TEST(PerspectiveRun, MeasuredMaxErrorApproachesTheAnalyticBound) {
  PerspectiveOptions o;
  o.lengths = {1.0, 4.0, 16.0};
  const PerspectiveResult r = runPerspective(o, smallContext(freshDir("p")));
  ASSERT_EQ(r.series.size(), 3u);
  double previous = 1.0;
  for (const PerspectivePoint& p : r.series) {
    EXPECT_GT(p.r, previous);  // longer floors recede further
    previous = p.r;
    EXPECT_NEAR(p.bound, perspectiveErrorBound(p.r), 1e-12);
    EXPECT_GT(p.pixels, 1000);
    EXPECT_LE(p.measured, p.bound + 0.01) << "r " << p.r;
    EXPECT_GE(p.measured, p.bound - 0.03) << "r " << p.r;
    // The perspective-correct rasterization matches the truth up to float and 8-bit-free noise.
    EXPECT_LT(p.perspectiveVsTruth, 0.01) << "r " << p.r;
  }
}

// Native scanline interpolation of a quad with values (1, 0, 1, 0) depends on its rotation: at
// the centre a diamond's horizontal span runs between two equal-valued vertices (1 or 0), a
// square's between edge midpoints (0.5): spread 1. The fan triangulation is attached to the
// surface and the tracer's interpolation too, so both stay put.
TEST(OrientationRun, NativeQuadSpreadsByOneAtTheCentreTrianglesDoNot) {
  OrientationOptions o;
  o.angles = 8;  // 0, 22.5, ..., 157.5: both diamonds (0 and 90 degrees) are among them
  o.gridPoints = 3;
  const OrientationResult r = runOrientation(o, smallContext(freshDir("o"), 128));
  ASSERT_EQ(r.anglesDegrees.size(), 8u);
  EXPECT_NEAR(r.method("gouraud-native").centreSpread, 1.0, 0.05);
  EXPECT_LT(r.method("gouraud-triangulated").centreSpread, 0.02);
  EXPECT_LT(r.method("tracer").centreSpread, 0.02);
  EXPECT_LT(r.method("gouraud-triangulated").maxSpread, 0.05);
  EXPECT_LT(r.method("tracer").maxSpread, 0.05);
  EXPECT_GT(r.method("gouraud-native").maxSpread, 0.5);
}

// The inscribed polygon's worst inset R (1 - cos(pi/N)) is the silhouette's distance for a
// fine tessellation; with 0/1 coverage masks the Hausdorff distance is quantised to pixels, so
// within ~1.5 px there. A coarse sphere seen from a finite distance is further in than that
// orthographic bound (its side vertices lie behind the tangent circle); the hull of the
// projected vertices predicts it at any N, to within the pixel quantisation.
TEST(SilhouetteRun, HausdorffDistanceFollowsTheInscribedPolygonBound) {
  SilhouetteOptions o;
  o.segments = {8, 32, 64};
  const SilhouetteResult r = runSilhouette(o, smallContext(freshDir("s"), 192));
  ASSERT_EQ(r.series.size(), 3u);
  for (const SilhouettePoint& p : r.series) {
    EXPECT_GT(p.radiusPixels, 40.0);
    EXPECT_GT(p.tracerMesh, p.bound - 1.0) << "N " << p.segments;
    EXPECT_GE(p.hullInset, p.bound - 1e-9) << "N " << p.segments;
    EXPECT_NEAR(p.tracerMesh, p.hullInset, 1.0) << "N " << p.segments;
    if (p.segments >= 32) {
      EXPECT_NEAR(p.tracerMesh, p.bound, 1.5) << "N " << p.segments;
      EXPECT_NEAR(p.raster, p.bound, 1.5) << "N " << p.segments;
    }
  }
  EXPECT_GT(r.series[0].tracerMesh, r.series[2].tracerMesh + 2.0);  // coarser, further in
  EXPECT_GT(r.series[0].raster, r.series[2].raster + 2.0);
  EXPECT_GT(r.series[0].coverageDifference, r.series[2].coverageDifference);
}

// A watertight grid has no cracks and no double hits; the T-junction with the T vertex exactly
// on the long edge, seen square-on, has none either (vertices 3, 4, 5 snap to the same row),
// while its Gouraud shading jumps across the seam where the per-pixel truth is continuous.
TEST(TVertexRun, WatertightHasNoDefectsAndGouraudJumpsAtTheSeam) {
  const TVertexResult r = runTVertex(TVertexRunOptions{}, smallContext(freshDir("t"), 128));
  EXPECT_EQ(r.watertight.cracks, 0);
  EXPECT_EQ(r.watertight.doubleHits, 0);
  EXPECT_GT(r.watertight.covered, 1000);
  EXPECT_EQ(r.tvertex.cracks, 0);
  EXPECT_EQ(r.tvertex.doubleHits, 0);
  EXPECT_TRUE(r.seamMeasurable);
  EXPECT_GT(r.seamSamples, 40);
  EXPECT_GT(r.gouraudMaxJump, 5.0 * r.truthMaxJump + 0.02);
}

// The seam's jump is measured along the seam whatever its direction in the image (the bug:
// at roll 90 a column walk found "0 columns, jump 0", at 45 a jump of 0.0009 beside a sharp
// seam). Lighting is in eye space with an infinite viewer, so a roll about the view axis
// changes nothing the vertices see: the prediction from the lit vertex values is one number
// for every roll, and the measurement must find it at every roll.
//
// Tolerance 0.002 (the worst seen at 128 x 128 is 3e-5). The renders are float images: there is
// no 8-bit quantisation to allow for (it happens only in the PNGs written for viewing; on 8-bit
// values each side's extrapolation 2 v(1.5) - v(3) would carry up to 3 x 0.5/255, 0.012 on the
// jump, and this test would need a tolerance above that). Gouraud is linear inside each
// triangle and every bilinear footprint stays inside one of the two triangles either side (the
// edge clearance), so interpolating across the offsets and extrapolating back to the seam is
// exact up to the rasterizer's float stepping along edges and spans (~1e-5) and its 8-bit
// subpixel snapping of the vertices (1/512 px times a shading gradient under 0.02 per px:
// < 1e-4). The fit at the T vertex extrapolates lines over a few pixels from samples ~40 px
// long: the same errors, a few times larger at most.
TEST(TVertexRun, SeamJumpMatchesTheVertexValuesAtEveryRoll) {
  constexpr double kTolerance = 0.002;
  double predictedAtRollZero = -1;
  for (int roll = 0; roll < 360; roll += 15) {
    TVertexRunOptions o;
    o.cameraRollDegrees = roll;
    const TVertexResult r = runTVertex(o, smallContext(freshDir("troll"), 128));
    ASSERT_TRUE(r.seamMeasurable) << "roll " << roll << ": " << r.seamSamples << " samples";
    EXPECT_GT(r.seamSamples, 40) << "roll " << roll;
    EXPECT_EQ(r.predictedJumpProfile.size(), std::size_t(r.seamSamples));
    if (predictedAtRollZero < 0) predictedAtRollZero = r.predictedJumpAtT;
    EXPECT_NEAR(r.predictedJumpAtT, predictedAtRollZero, 1e-9) << "roll " << roll;
    EXPECT_GT(r.predictedJumpAtT, 0.5) << "roll " << roll;  // the point light's highlight at T
    EXPECT_NEAR(r.gouraudJumpAtT, r.predictedJumpAtT, kTolerance) << "roll " << roll;
    EXPECT_NEAR(r.gouraudMaxJump, r.predictedMaxJump, kTolerance) << "roll " << roll;
    EXPECT_NEAR(r.gouraudMeanJump, r.predictedMeanJump, kTolerance) << "roll " << roll;
    EXPECT_LE(r.maxDeviation, kTolerance) << "roll " << roll;
    // The samples nearest the T vertex lie a few pixels from it (its own edges are skipped):
    // the largest predicted sample is a little below the peak, never above it.
    EXPECT_LE(r.predictedMaxJump, r.predictedJumpAtT + 1e-9) << "roll " << roll;
    EXPECT_GT(r.predictedMaxJump, 0.8 * r.predictedJumpAtT) << "roll " << roll;
    // The per-pixel truth has no seam: what is left is the curvature of its lighting.
    EXPECT_LT(r.truthMaxJump, 0.2 * r.gouraudMaxJump) << "roll " << roll;
  }
}

// A seam too short in the image to sample (a 24 x 24 image leaves it ~16 px, most of which is
// near its ends or the T vertex's edges) is reported as not measurable, not as a jump of 0.
TEST(TVertexRun, ASeamTooSmallToSampleIsNotMeasurable) {
  const TVertexResult r = runTVertex(TVertexRunOptions{}, smallContext(freshDir("tsmall"), 24));
  EXPECT_FALSE(r.seamMeasurable);
  EXPECT_LT(r.seamSamples, kMinSeamSamples);
  const nlohmann::json j = r.toJson();
  EXPECT_FALSE(j.at("seam").at("measurable").get<bool>());
  EXPECT_TRUE(j.at("seam").at("gouraud").at("max_jump").is_null());
  EXPECT_NE(r.table().find("NOT MEASURABLE"), std::string::npos) << r.table();
}

}  // namespace
}  // namespace shadelab::artefacts

namespace shadelab::artefacts {
namespace {

// Phong interpolates the normal and so keeps the whole peak (up to the pixel the peak falls
// in); Gouraud keeps less the coarser the mesh and the sharper the highlight.
TEST(HighlightRun, PhongKeepsThePeakGouraudLosesItOnCoarseMeshes) {
  HighlightOptions o;
  o.segments = {8, 32};
  o.shininess = {10.0, 100.0};
  const HighlightResult r = runHighlight(o, smallContext(freshDir("h"), 128));
  ASSERT_EQ(r.series.size(), 4u);
  for (const HighlightPoint& p : r.series) {
    EXPECT_GT(p.truthPeak, 0.5);
    EXPECT_NEAR(p.phongPeakFraction, 1.0, 0.05) << p.segments << " " << p.shininess;
    EXPECT_LT(p.gouraudPeakFraction, 1.0 + 1e-6);
  }
  // series order: (8, 10), (8, 100), (32, 10), (32, 100)
  EXPECT_LT(r.series[1].gouraudPeakFraction, r.series[0].gouraudPeakFraction);
  EXPECT_LT(r.series[0].gouraudPeakFraction, r.series[2].gouraudPeakFraction);
  EXPECT_LT(r.series[1].gouraudPeakFraction, r.series[3].gouraudPeakFraction);
  EXPECT_GT(r.series[2].gouraudPeakFraction, 0.9);
  EXPECT_GT(r.series[1].gouraudCentroidShift, r.series[1].phongCentroidShift);
}

}  // namespace
}  // namespace shadelab::artefacts

namespace shadelab::artefacts {
namespace {

// With the seam rolled off the pixel rows and coarse snapping, the snapped T vertex leaves the
// long edge: pixel centres between the long edge 3-5 and the path 3-4-5 are cracks (vertex 4
// snapped below the edge, into the lower quads) or double hits (above). The prediction counts
// the pixel centres strictly inside the snapped triangle (3, 4, 5) by geometry alone; the
// measure excludes pixels within 2 px of the silhouette, so it may find a few fewer; centres
// exactly on an edge (frequent with whole-pixel snapping) go either way by the fill rule.
TEST(TVertexRun, DefectCountMatchesTheSnappedSliverGeometry) {
  for (const auto& [tPos, bits] : std::vector<std::pair<double, int>>{{0.3, 0}, {0.3, 1}, {0.37, 0}}) {
    TVertexRunOptions o;
    o.tPosition = tPos;
    o.subpixelBits = bits;
    o.cameraRollDegrees = 7.0;
    RunContext c = smallContext(freshDir("tv" + std::to_string(bits)), 256);
    const TVertexResult r = runTVertex(o, c);
    EXPECT_EQ(r.watertight.cracks + r.watertight.doubleHits, 0);

    LoadOptions lo;
    lo.viewport = c.viewport;
    const Scene scene = loadScene(c.outDir + "/tvertex.gltf", lo);
    auto snapped = [&, bits = bits](int v) {  // clang 14 cannot capture a structured binding
      const glm::dvec3 w =
          windowFromEye(scene.camera, c.viewport, scene.meshes[0].positionsEye[std::size_t(v)]);
      const double s = std::ldexp(1.0, bits);
      return glm::dvec2(std::round(w.x * s) / s, std::round(w.y * s) / s);
    };
    const glm::dvec2 a = snapped(3), t = snapped(4), b = snapped(5);
    auto cross = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 x) {
      return (q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x);
    };
    const double side = cross(a, b, t);  // > 0: T vertex above the long edge (left of 3 -> 5)
    // Strictly inside, and inside or on an edge (the fill rule decides those).
    long inside = 0, closed = 0;
    for (int y = 0; y < c.viewport.height; ++y)
      for (int x = 0; x < c.viewport.width; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const double s0 = cross(a, b, p), s1 = cross(b, t, p), s2 = cross(t, a, p);
        if ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0)) ++inside;
        if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) ++closed;
      }
    ASSERT_GT(inside, 5) << "t " << tPos << " bits " << bits;
    const long measured = side > 0 ? r.tvertex.doubleHits : r.tvertex.cracks;
    const long other = side > 0 ? r.tvertex.cracks : r.tvertex.doubleHits;
    EXPECT_LE(measured, closed) << "t " << tPos << " bits " << bits;
    EXPECT_GE(measured, inside - 6) << "t " << tPos << " bits " << bits;
    EXPECT_EQ(other, 0) << "t " << tPos << " bits " << bits;
  }
}

// Gouraud's piecewise-linear shading kinks at every edge the row crosses; the smooth truth and
// per-pixel Phong hardly; between edges Gouraud is linear along the row.
TEST(MachbandRun, GouraudKinksAtEdgesTheTruthDoesNot) {
  const MachbandResult r = runMachband(MachbandOptions{}, smallContext(freshDir("m"), 192));
  ASSERT_GT(r.edgeCrossings, 3);
  const MachbandMethod& g = r.method("gouraud");
  const MachbandMethod& t = r.method("truth");
  EXPECT_GT(g.meanEdgeJump, 5.0 * t.meanEdgeJump);
  EXPECT_GT(g.meanEdgeJump, 5.0 * g.meanOffEdgeJump);
  EXPECT_EQ(t.maxDogMinusTruth, 0.0);
  EXPECT_GT(r.method("flat").maxDogMinusTruth, g.maxDogMinusTruth);
}

// All vertex normals are +Z, so flat (provoking vertex's colour), Gouraud and Phong all shade a
// flat plane: the same error against the facets. Its size is known: the facets tilt by
// atan(depth / quadSize) and the truth's diffuse term changes accordingly.
TEST(NormalsRun, EveryInterpolatedMethodSeesAFlatPlane) {
  const NormalsResult r = runNormals(NormalsOptions{}, smallContext(freshDir("n"), 160));
  EXPECT_GT(r.pixels, 1000);
  EXPECT_GT(r.method("gouraud").rms, 0.05);
  EXPECT_NEAR(r.method("phong").rms, r.method("gouraud").rms, 0.01);
  EXPECT_NEAR(r.method("flat").rms, r.method("gouraud").rms, 0.01);
  NormalsOptions flatStrip;
  flatStrip.depth = 0.0;  // no corrugation: nothing to miss
  EXPECT_LT(runNormals(flatStrip, smallContext(freshDir("n0"), 160)).method("gouraud").max, 0.01);
}

// Eye-plane distance is linear in eye space, so interpolating the fog coordinate per vertex is
// exact; radial distance is not. Turning the camera changes a fixed point's eye-plane depth but
// not its radial distance.
TEST(FogRun, RadialIsInvariantUnderTurningEyePlaneIsNot) {
  FogOptions o;
  o.yawDegrees = {0.0, 30.0};
  const FogResult r = runFog(o, smallContext(freshDir("f"), 128));
  ASSERT_EQ(r.series.size(), 2u);
  EXPECT_LT(r.centreSpreadRadial, 0.005);
  // at 30 degrees the centre's eye-plane depth is 3 cos 30: fog (8 - 2.598) / 6 vs (8 - 3) / 6
  EXPECT_NEAR(r.centreSpreadEyePlane, (3.0 - 3.0 * std::cos(kPiForTest / 6)) / 6.0, 0.01);
  for (const FogPoint& p : r.series) {
    EXPECT_LT(p.gouraudEyePlane, 0.01);
    EXPECT_GT(p.gouraudRadial, 0.01);
    EXPECT_LT(p.phongEyePlane, 0.01);  // the rasterizer's per-fragment fog path
    EXPECT_LT(p.phongRadial, 0.01);
    EXPECT_GT(p.eyePlaneVsRadial, 0.05);
  }
}

// Attenuation per vertex misses the light's falloff between vertices; per pixel it does not.
TEST(AttenuationRun, GouraudErrorShrinksWithTessellationPhongIsExact) {
  AttenuationOptions o;
  o.cells = {2, 16};
  const AttenuationResult r = runAttenuation(o, smallContext(freshDir("a"), 128));
  ASSERT_EQ(r.series.size(), 2u);
  EXPECT_GT(r.series[0].gouraud.rms, 3.0 * r.series[1].gouraud.rms);
  for (const AttenuationPoint& p : r.series) EXPECT_LT(p.phong.max, 0.01);
  EXPECT_GT(r.series[1].gouraud.rms, 10.0 * r.series[1].phong.rms);
}

// A context the renderers would refuse is refused before a run writes or renders anything, in
// the words of render::validate (the option as the command line spells it).
TEST(RunContextValidation, RefusedBeforeAnythingIsWritten) {
  const std::string dir = freshDir("v");
  auto optionOf = [](const RunContext& c) -> std::string {
    try {
      validate(c);
    } catch (const InputError& e) {
      return e.where();
    }
    return "";
  };
  RunContext c = smallContext(dir);
  EXPECT_EQ(optionOf(c), "");
  c.threads = -1;
  EXPECT_EQ(optionOf(c), "--threads");
  EXPECT_THROW(runPerspective(PerspectiveOptions{}, c), InputError);
  c = smallContext(dir);
  c.viewport = {0, 64};
  EXPECT_EQ(optionOf(c), "--size");
  EXPECT_THROW(runTVertex(TVertexRunOptions{}, c), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace shadelab::artefacts
