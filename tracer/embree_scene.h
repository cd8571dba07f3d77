// The Embree 3 side of the tracer: one device, one scene, and the glue that makes Embree's
// float traversal report hits that are decided in double precision.
//
//  * Triangles (every mesh in --geometry mesh, meshes without a surface otherwise) are
//    Embree triangle meshes built from Mesh::positionsEye rounded to float, for traversal
//    only. The closest hit is re-solved against the triangle's double eye-space vertices
//    (solveTriangle) and, when its double t is outside the depth range or it is a back face
//    of a single-sided material, the ray is traced again from just past it
//    (finishClosestHit). Shadow rays use an occlusion filter doing the same test per hit.
//  * Sphere, cylinder, torus and bilinear patches are user geometry intersected in double
//    (exact_surfaces.h) with the exact ray of the sample, which every Embree ray carries by
//    index (RTCRay::id into the TraceContext's RayRecord array). The accepted root is stashed
//    in that record, so shading never re-derives it from a float t.
//  * Subdivision cages (Catmull-Clark) are Embree subdivision geometry at the requested
//    tessellation rate; their hit point is Embree's (float) and the normal is the limit
//    surface's, from rtcInterpolate. These are the only hits not solved in double.
//
// Conventions: a front face is counter-clockwise seen from the eye, i.e. its geometric normal
// (v1 - v0) x (v2 - v0) points against the ray. Embree's own Ng is never used for facing.
//
// What this does not do: shading, sampling or threading; see shading.h, primary_rays.h and
// tracer.cpp.
#pragma once

#include <embree3/rtcore.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "src/core/scene/scene.h"
#include "tracer/exact_surfaces.h"

namespace shadelab::tracer {

enum class GeomKind { Triangles, Sphere, Cylinder, Torus, Bilinear, Subdivision };
const char* geomKindName(GeomKind kind);

// The name of an Embree error code as rtcore_device.h spells it ("RTC_ERROR_INVALID_ARGUMENT").
// The code is taken as the integer it is: a code a later Embree adds lies outside RTCError's
// range as C++ sees it (0 to 7), and holding it in the enum would be undefined behaviour.
const char* embreeErrorName(int code);

// The double solution of a ray against one triangle (solveTriangle below).
struct TriangleSolve {
  double t = 0.0, b1 = 0.0, b2 = 0.0;  // hit = (1 - b1 - b2) v0 + b1 v1 + b2 v2
  glm::dvec3 geometricNormal{0.0};     // (v1 - v0) x (v2 - v0)
  bool front = true;
};

// One ray's exact data, indexed by RTCRay::id.
struct RayRecord {
  RayD eye;                       // the double eye-space ray (direction z = -1 for primary rays)
  double tMin = 0.0, tMax = 0.0;  // accepted t range, in double
  bool occlusion = false;         // shadow ray: every surface blocks, no culling
  // Written by the user-geometry callbacks when they accept a root.
  bool exactHit = false;
  unsigned geomID = RTC_INVALID_GEOMETRY_ID, primID = 0;
  SurfaceRoot root;  // t, normal in the surface's frame (model or eye), u, v
  bool front = true;
  // Written by finishClosestHit for an accepted triangle hit, so shading does not solve again.
  TriangleSolve triangle;
  bool triangleAccepted = false;
};

// Passed to every rtcIntersect/rtcOccluded call; Embree hands the same pointer to callbacks.
struct TraceContext {
  RTCIntersectContext rtc;  // first member: callbacks cast the pointer back
  RayRecord* records = nullptr;
};
void initTraceContext(TraceContext* ctx, RayRecord* records, bool coherent);

struct GeomInfo {
  GeomKind kind = GeomKind::Triangles;
  int meshIndex = -1;
  const Mesh* mesh = nullptr;
  // The mesh whose material and vertex colours shading uses: the mesh itself for triangles, a
  // copy without vertex colours for exact surfaces (docs/SCENE_FORMAT.md §2.2: colours unused).
  const Mesh* materialMesh = nullptr;
  Mesh colorlessMesh;
  bool cullBackFaces = true;     // material not double-sided
  glm::dmat4 modelFromEye{1.0};  // sphere, cylinder, torus are solved in model space
  Surface surface;
  // Bilinear: each patch's corners (p00, p10, p11, p01) as vertex indices, and the triangle
  // (within the mesh) its primid AOV reports.
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<std::uint32_t> quadFirstTriangle;
  // Subdivision: the cage faces' first triangle (primid) and their CCW normal (for facing).
  std::vector<std::uint32_t> faceFirstTriangle;
  std::vector<glm::dvec3> faceNormalEye;
  std::uint64_t triangleOffset = 0;  // first triangle of this mesh in the concatenated meshes
  RTCGeometry geometry = nullptr;    // kept for rtcInterpolate (subdivision)
};

// Möller-Trumbore in double against the triangle's eye-space vertices, relative to v0.
// Returns false for a degenerate triangle or a ray in its plane.
bool solveTriangle(const Mesh& mesh, std::size_t triangle, const RayD& ray, TriangleSolve* out);

// The exact roots of one user-geometry primitive for a ray, in the surface's frame.
int solveExactPrimitive(const GeomInfo& g, unsigned primID, const RayD& eyeRay, double tMin, double tMax,
                        SurfaceRoot roots[kMaxSurfaceRoots], RayD* frameRay);

struct SubdivisionSurfacePoint {
  glm::dvec3 normalEye{0.0};  // unit limit normal, oriented with the cage face (CCW front)
  glm::dvec3 pEye{0.0};       // limit surface point at the hit's (u, v)
};
SubdivisionSurfacePoint evaluateSubdivision(const GeomInfo& g, unsigned primID, float u, float v);

class EmbreeScene;

// After rtcIntersect*: accepts the closest hit or re-traces past rejected triangle hits until
// one is accepted or the ray misses. Returns whether it had to re-trace.
bool finishClosestHit(const EmbreeScene& es, RTCRayHit& rayhit, RayRecord& record,
                      RTCIntersectContext* context);

class EmbreeScene {
 public:
  // Expects a scene as the loader makes it: a bilinear mesh made of quads, a subdivision cage
  // with faces (docs/SCENE_FORMAT.md §2.2); anything else fails a SHADELAB_CHECK. Throws
  // std::runtime_error when Embree reports an error while building.
  EmbreeScene(const Scene& scene, bool useExactSurfaces, int subdivisionLevel);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  const GeomInfo& geometry(unsigned geomID) const { return *geoms_[geomID]; }
  std::size_t geometryCount() const { return geoms_.size(); }
  bool usesExactSurfaces() const { return exactCount_ > 0; }
  bool usesSubdivision() const { return subdivisionCount_ > 0; }
  // Bytes Embree reported through its memory monitor: peak over the build, and now.
  std::int64_t peakBytes() const { return peakBytes_.load(); }
  std::int64_t currentBytes() const { return currentBytes_.load(); }
  // Throws std::runtime_error, starting with `what` and naming Embree's error code and
  // message, if the device has reported an error since it was created. Embree reports errors
  // raised inside rtcIntersect/rtcOccluded and the callbacks only to the device's error
  // function, never to the caller, so every render checks this after tracing (the
  // constructor checks it after the build). The first error is kept: later ones are
  // usually its consequences.
  void checkNoError(const char* what) const;

 private:
  void build(const Scene& scene, bool useExactSurfaces, int subdivisionLevel);
  void createDeviceAndScene();
  // One per kind of geometry; each fills in `info`, creates its Embree geometry and attaches it.
  void addTriangleMesh(std::unique_ptr<GeomInfo> info);
  void addAnalyticSurface(std::unique_ptr<GeomInfo> info);  // sphere, cylinder, torus
  void addBilinearPatches(std::unique_ptr<GeomInfo> info);
  void addSubdivisionSurface(std::unique_ptr<GeomInfo> info, int subdivisionLevel);
  static void prepareExactSurface(GeomInfo& info);
  RTCGeometry newUserGeometry(GeomInfo& info, unsigned primitives);
  void attach(RTCGeometry geom, std::unique_ptr<GeomInfo> info);
  static void errorCallback(void* self, RTCError code, const char* message);
  static bool memoryCallback(void* self, ssize_t bytes, bool post);

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<std::unique_ptr<GeomInfo>> geoms_;  // by geomID
  int exactCount_ = 0, subdivisionCount_ = 0;
  mutable std::mutex errorMutex_;  // the error function may be called from any thread
  std::string firstError_;
  std::atomic<std::int64_t> currentBytes_{0}, peakBytes_{0};
};

}  // namespace shadelab::tracer
