// The runs behind `shadelab artefacts KIND`: each kind generates its scene with the generator
// library (src/analysis/generate/scenes.h), writes it into the output folder and loads it back
// with the glTF loader (the path a user's files take), renders the ground truth (tracer) and the
// rasterized variants, measures with measures.h, and writes its images there. Each returns a
// result struct (the numbers, for tests) and its JSON (what DIR/KIND.json holds).
//
// Each kind's run is in its own file beside this header (perspective.cpp, orientation.cpp,
// silhouette.cpp, tvertex.cpp, highlight.cpp, machband.cpp, normals.cpp, fog.cpp,
// attenuation.cpp); the steps they share are in run_support.h, internal to this folder.
//
// Conventions: images are grey (every kind turns lighting off or uses a white light on a grey
// material), so channel 0 (R) is the value measured. Pixel positions are file pixels (x from
// the left, y from the top); "window" positions are GL's (y from the bottom), as camera.h.
//
// What this does not do: parse the command line (cmd_artefacts.cpp), print (table() gives the
// text, the command prints it), or decide pass/fail: the numbers are reported, not judged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/core/camera/camera.h"

namespace shadelab::artefacts {

// Crack / double-hit counts (measures.h CoverageDefects, kept here as plain numbers).
struct CoverageDefectsCount {
  long cracks = 0, doubleHits = 0, covered = 0;
};

// Where and how every kind runs. viewport, threads and progress are the fields of every
// render::Request a run makes (src/render/render.h); each render goes through render::render.
struct RunContext {
  std::string outDir;  // must exist; scenes, images and KIND.json are written here
  Viewport viewport{256, 256};
  int threads = 0;          // 0: TBB's current limit; 1 .. render::kMaxThreads: that many
  bool progress = false;    // progress bars of the renderers
  bool writeImages = true;  // PNGs and heatmaps beside the JSON (tests may turn it off)
};

// Throws InputError, naming the option as the command line spells it (--size, --threads), for a
// context the renderers would refuse: render::validate of the trace and raster requests the
// runs make, so the limits and messages are those of `shadelab render`. The output folder is
// not looked at.
void validate(const RunContext& context);

// Each kind also has validate(options, context): everything its run would refuse before it
// writes or renders anything, its own options first, then validate(context). Every run calls it
// first; a command calls it before it creates the output folder.

// ---- perspective: screen-space vs perspective-correct interpolation on a receding floor ----
struct PerspectiveOptions {
  // One floor per length: a single cell (width x length) whose vertex values are 0 at the near
  // edge and 1 at the far edge, so the value is the interpolation parameter itself.
  std::vector<double> lengths{0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
  double width = 1.0;
  double cameraHeight = 1.0;  // above the floor, over its near edge
  double cameraBack = 0.5;    // behind the near edge (+Z)
};
struct PerspectivePoint {
  double length = 0;
  double r = 0;                   // w_far / w_near from the loaded scene's eye-space vertices
  double measured = 0;            // max |screen - truth| over pixels both cover
  double bound = 0;               // (sqrt(r) - 1) / (sqrt(r) + 1)
  double perspectiveVsTruth = 0;  // max |perspective - truth|: the rasterizer's own accuracy
  double measuredRasterOnly = 0;  // max |screen - perspective|
  long pixels = 0;                // pixels measured
};
struct PerspectiveResult {
  std::vector<PerspectivePoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const PerspectiveOptions& options, const RunContext& context);
PerspectiveResult runPerspective(const PerspectiveOptions& options, const RunContext& context);

// ---- orientation: a quad's interpolation depends on its rotation about the view axis ----
struct OrientationOptions {
  int angles = 12;  // rotations k * 180 / angles degrees, k = 0 .. angles - 1
  std::vector<double> values{1.0, 0.0, 1.0, 0.0};
  int gridPoints = 5;  // gridPoints^2 surface points in the quad's bilinear (u, v)
};
struct OrientationMethod {
  std::string name;
  double centreSpread = 0;  // max - min of the value at the quad's centre across rotations
  double maxSpread = 0;     // the largest spread over all sample points
  double meanSpread = 0;
  std::vector<double> centreValues;  // per angle
};
struct OrientationResult {
  std::vector<double> anglesDegrees;
  std::vector<OrientationMethod> methods;  // gouraud-native, gouraud-triangulated, tracer
  const OrientationMethod& method(const std::string& name) const;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const OrientationOptions& options, const RunContext& context);
OrientationResult runOrientation(const OrientationOptions& options, const RunContext& context);

// ---- silhouette: a tessellated sphere's outline against the exact sphere's ----
struct SilhouetteOptions {
  std::vector<int> segments{6, 8, 12, 16, 24, 32, 48, 64};  // rings = max(2, segments / 2)
};
struct SilhouettePoint {
  int segments = 0;
  double radiusPixels = 0;  // the exact sphere's projected radius
  double bound = 0;         // radiusPixels (1 - cos(pi / segments))
  // The geometric prediction at this camera: radiusPixels minus the distance from the projected
  // centre to the convex hull of the projected mesh vertices (a convex mesh's outline is that
  // hull). It exceeds `bound` for coarse meshes seen from close by: the side vertices lie
  // behind the tangent circle.
  double hullInset = 0;
  double tracerMesh = 0;        // Hausdorff (px): tracer on the triangles vs the exact sphere
  double raster = 0;            // Hausdorff (px): rasterized coverage vs the exact sphere
  long coverageDifference = 0;  // pixels whose coverage differs (tracer mesh vs exact)
};
struct SilhouetteResult {
  std::vector<SilhouettePoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const SilhouetteOptions& options, const RunContext& context);
SilhouetteResult runSilhouette(const SilhouetteOptions& options, const RunContext& context);

// ---- tvertex: the shading jump and the coverage defects of a T-junction ----
struct TVertexRunOptions {
  double tPosition = 0.5;
  int subpixelBits = 8;            // the rasterizer's vertex snapping (fewer bits: coarser, more defects)
  double cameraRollDegrees = 0.0;  // turns the seam off the pixel rows (camera up vector)
};
// The jump is measured along the seam (the long edge 3-5) as a segment in window space, whatever
// its direction in the image: sample points about one pixel apart, and at each the image on
// either side along the seam's normal, extrapolated to the seam from offsets 1.5 and 3 px so the
// smooth shading gradient of each side drops out (exact for Gouraud's linear triangles). A
// sample is kept when its offset points' bilinear footprints lie inside the image, on pixels
// both renders cover, and clear of every edge other than the seam's (so neither side mixes in
// another triangle): the seam's ends and the T vertex's own edges are skipped. Fewer than
// kMinSeamSamples samples (the seam off screen, or too few pixels long: at the default view a
// 40 px image leaves 5, a 64 px one 15): not measurable.
inline constexpr int kMinSeamSamples = 10;
struct TVertexResult {
  int seamSamples = 0;          // samples along the seam that were measured
  bool seamMeasurable = false;  // seamSamples >= kMinSeamSamples; else the jumps below are 0
  double seamLengthPixels = 0;  // the projected long edge
  // |lower - upper| at the samples, lit by the kind's point light
  double gouraudMaxJump = 0, gouraudMeanJump = 0;
  double truthMaxJump = 0, truthMeanJump = 0;
  // Gouraud's jump at the T vertex itself: each side's samples fitted with a line in the
  // seam's parameter and evaluated there (the mean of the sides that have two samples or more)
  double gouraudJumpAtT = 0;
  // What the scene's lit vertex values predict (the rasterizer's vertex stage, the shared
  // lighting model): the lower side interpolates c3 -> c4 -> c5, the long edge c3 -> c5, so the
  // jump at the T vertex is |c4 - ((1 - t) c3 + t c5)| and falls linearly to 0 at the ends.
  double vertexValue3 = 0, vertexValue4 = 0, vertexValue5 = 0, tOnEdge = 0;
  double predictedJumpAtT = 0;
  double predictedMaxJump = 0, predictedMeanJump = 0;  // the prediction at the measured samples
  double maxDeviation = 0;               // max |measured - predicted| (signed jumps) over the samples
  std::vector<double> sampleParameters;  // each sample's position on the edge 3 -> 5, in [0, 1]
  std::vector<double> gouraudJumpProfile, truthJumpProfile, predictedJumpProfile;
  // coverage defects of the Gouraud rasterization against the tracer's coverage
  CoverageDefectsCount tvertex, watertight;  // watertight: a grid of the same extent
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const TVertexRunOptions& options, const RunContext& context);
TVertexResult runTVertex(const TVertexRunOptions& options, const RunContext& context);

// ---- highlight: how much of the specular peak interpolated shading keeps, and where ----
struct HighlightOptions {
  std::vector<int> segments{8, 16, 32};  // sphere tessellation (rings = segments / 2)
  std::vector<double> shininess{10.0, 50.0, 200.0};
};
struct HighlightPoint {
  int segments = 0;
  double shininess = 0;
  double truthPeak = 0;
  double gouraudPeakFraction = 0, phongPeakFraction = 0;    // method peak / truth peak
  double gouraudCentroidShift = 0, phongCentroidShift = 0;  // pixels, value-weighted centroids
};
struct HighlightResult {
  std::vector<HighlightPoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const HighlightOptions& options, const RunContext& context);
HighlightResult runHighlight(const HighlightOptions& options, const RunContext& context);

// ---- machband: the kink of Gouraud's piecewise-linear shading at triangle edges ----
struct MachbandOptions {
  int segments = 12;       // diffuse sphere, rings = segments / 2
  double rowOffset = 0.3;  // the profile row, as a fraction of the projected radius above centre
  double dogSigma = 1.5;   // pixels
};
struct MachbandMethod {
  std::string name;                          // gouraud, phong, flat, truth
  double meanEdgeJump = 0, maxEdgeJump = 0;  // |slope jump| across the edges the row crosses
  double meanOffEdgeJump = 0;                // |slope jump| away from edges (the baseline)
  double maxDog = 0;                         // max |DoG| over the profile's interior
  double maxDogMinusTruth = 0;               // max |DoG(method) - DoG(truth)|
};
struct MachbandResult {
  int edgeCrossings = 0, row = 0;
  std::vector<MachbandMethod> methods;
  const MachbandMethod& method(const std::string& name) const;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const MachbandOptions& options, const RunContext& context);
MachbandResult runMachband(const MachbandOptions& options, const RunContext& context);

// ---- normals: a corrugated strip whose vertex normals all agree ----
struct NormalsOptions {
  int quads = 8;
  double depth = 0.25;
};
struct MethodError {
  std::string name;
  double rms = 0, max = 0;
};
struct NormalsResult {
  long pixels = 0;
  std::vector<MethodError> methods;  // flat, gouraud, phong against the exact facets
  const MethodError& method(const std::string& name) const;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const NormalsOptions& options, const RunContext& context);
NormalsResult runNormals(const NormalsOptions& options, const RunContext& context);

// ---- fog: per-vertex vs per-pixel, eye-plane vs radial distance as the camera turns ----
struct FogOptions {
  std::vector<double> yawDegrees{0.0, 10.0, 20.0, 30.0};
  double start = 2.0, end = 8.0;  // linear fog
};
struct FogPoint {
  double yaw = 0;
  double eyePlaneVsRadial = 0;                  // max |tracer eye-plane - tracer radial|
  double gouraudEyePlane = 0;                   // max |gouraud - tracer|, eye-plane distance
  double gouraudRadial = 0;                     // max |gouraud - tracer|, radial distance
  double phongEyePlane = 0, phongRadial = 0;    // max |phong - tracer| (the rasterizer's per-fragment path)
  double centreEyePlane = 0, centreRadial = 0;  // tracer value at the wall's centre point
};
struct FogResult {
  std::vector<FogPoint> series;
  double centreSpreadEyePlane = 0, centreSpreadRadial = 0;  // across the yaws
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const FogOptions& options, const RunContext& context);
FogResult runFog(const FogOptions& options, const RunContext& context);

// ---- attenuation: a point light close to a plane, per-vertex vs per-pixel ----
struct AttenuationOptions {
  std::vector<int> cells{2, 4, 8, 16};
  glm::dvec3 attenuation{0.2, 0.0, 2.0};
  double lightHeight = 0.4;
};
struct AttenuationPoint {
  int cells = 0;
  MethodError gouraud, phong;
};
struct AttenuationResult {
  std::vector<AttenuationPoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const AttenuationOptions& options, const RunContext& context);
AttenuationResult runAttenuation(const AttenuationOptions& options, const RunContext& context);

// The kinds `shadelab artefacts` knows, in the order it lists them.
const std::vector<std::string>& artefactKinds();

}  // namespace shadelab::artefacts
