// Each artefact run on a case whose answer is known analytically or by construction.
#include "artefacts/artefact_runs.h"

#include <cmath>

#include <gtest/gtest.h>

#include "artefacts/measures.h"
#include "test_util.h"

namespace shadelab::artefacts {
namespace {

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
// within ~1.5 px there. A coarse sphere seen from a finite distance is further in than the
// orthographic bound (its side vertices lie behind the tangent circle), so only the ordering is
// asserted for it.
TEST(SilhouetteRun, HausdorffDistanceFollowsTheInscribedPolygonBound) {
  SilhouetteOptions o;
  o.segments = {8, 32, 64};
  const SilhouetteResult r = runSilhouette(o, smallContext(freshDir("s"), 192));
  ASSERT_EQ(r.series.size(), 3u);
  for (const SilhouettePoint& p : r.series) {
    EXPECT_GT(p.radiusPixels, 40.0);
    EXPECT_GT(p.tracerMesh, p.bound - 1.0) << "N " << p.segments;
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
  EXPECT_GT(r.seamColumns, 50);
  EXPECT_GT(r.gouraudMaxJump, 5.0 * r.truthMaxJump + 0.02);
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
