#include "tracer/embree_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "src/core/util/check.h"

namespace shadelab::tracer {

const char* geomKindName(GeomKind kind) {
  switch (kind) {
    case GeomKind::Triangles: return "triangle";
    case GeomKind::Sphere: return "sphere";
    case GeomKind::Cylinder: return "cylinder";
    case GeomKind::Torus: return "torus";
    case GeomKind::Bilinear: return "bilinear patch";
    case GeomKind::Subdivision: return "subdivision face";
  }
  return "?";
}

const char* embreeErrorName(int code) {
  switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
  }
  return "an unknown RTCError";
}

void initTraceContext(TraceContext* ctx, RayRecord* records, bool coherent) {
  rtcInitIntersectContext(&ctx->rtc);
  if (coherent) ctx->rtc.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  ctx->records = records;
}

bool solveTriangle(const Mesh& mesh, std::size_t triangle, const RayD& ray, TriangleSolve* out) {
  const Triangle& tri = mesh.triangles[triangle];
  const glm::dvec3& v0 = mesh.positionsEye[tri.v[0]];
  const glm::dvec3 e1 = mesh.positionsEye[tri.v[1]] - v0;
  const glm::dvec3 e2 = mesh.positionsEye[tri.v[2]] - v0;
  const glm::dvec3 pvec = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, pvec);
  if (!(det != 0.0) || !std::isfinite(det)) return false;
  const double inv = 1.0 / det;
  const glm::dvec3 tvec = ray.origin - v0;
  const glm::dvec3 qvec = glm::cross(tvec, e1);
  out->b1 = glm::dot(tvec, pvec) * inv;
  out->b2 = glm::dot(ray.direction, qvec) * inv;
  out->t = glm::dot(e2, qvec) * inv;
  out->geometricNormal = glm::cross(e1, e2);
  out->front = glm::dot(out->geometricNormal, ray.direction) < 0.0;
  return std::isfinite(out->t);
}

int solveExactPrimitive(const GeomInfo& g, unsigned primID, const RayD& eyeRay, double tMin, double tMax,
                        SurfaceRoot roots[kMaxSurfaceRoots], RayD* frameRay) {
  if (g.kind == GeomKind::Bilinear) {
    *frameRay = eyeRay;
    const auto& q = g.quads[primID];
    const auto& P = g.mesh->positionsEye;
    return intersectBilinear(P[q[0]], P[q[1]], P[q[2]], P[q[3]], eyeRay, tMin, tMax, roots);
  }
  // Affine: the model-space ray keeps the eye ray's parameter t.
  frameRay->origin = glm::dvec3(g.modelFromEye * glm::dvec4(eyeRay.origin, 1.0));
  frameRay->direction = glm::dmat3(g.modelFromEye) * eyeRay.direction;
  const Surface& s = g.surface;
  switch (g.kind) {
    case GeomKind::Sphere: return intersectSphere(s.center, s.radius, *frameRay, tMin, tMax, roots);
    case GeomKind::Cylinder:
      return intersectCylinder(s.center, s.axis, s.radius, s.height, *frameRay, tMin, tMax, roots);
    case GeomKind::Torus:
      return intersectTorus(s.center, s.axis, s.majorRadius, s.minorRadius, *frameRay, tMin, tMax, roots);
    default: return 0;
  }
}

SubdivisionSurfacePoint evaluateSubdivision(const GeomInfo& g, unsigned primID, float u, float v) {
  float P[3], dPdu[3], dPdv[3];
  rtcInterpolate1(g.geometry, primID, u, v, RTC_BUFFER_TYPE_VERTEX, 0, P, dPdu, dPdv, 3);
  SubdivisionSurfacePoint out;
  out.pEye = glm::dvec3(P[0], P[1], P[2]);
  glm::dvec3 n = glm::cross(glm::dvec3(dPdu[0], dPdu[1], dPdu[2]), glm::dvec3(dPdv[0], dPdv[1], dPdv[2]));
  // Embree's (u, v) orientation is its own; the cage face's CCW normal says which side is out.
  if (glm::dot(n, g.faceNormalEye[primID]) < 0.0) n = -n;
  out.normalEye = normalizeOrZero(n);
  return out;
}

namespace {

TraceContext* traceContext(const RTCIntersectContext* c) {
  return reinterpret_cast<TraceContext*>(const_cast<RTCIntersectContext*>(c));
}

// Embree's traversal uses the float ray; the exact ray of a sample differs from it by about
// one float ulp of the distance travelled, so bounds are padded by well over that.
void writePaddedBounds(const glm::dvec3& lo, const glm::dvec3& hi, RTCBounds* out) {
  const double extent = std::max(
      {std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
  const double pad = 1e-6 * extent + 1e-6 * glm::length(hi - lo) + 1e-30;
  auto down = [](double x) { return std::nextafter(float(x), -std::numeric_limits<float>::infinity()); };
  auto up = [](double x) { return std::nextafter(float(x), std::numeric_limits<float>::infinity()); };
  out->lower_x = down(lo.x - pad);
  out->lower_y = down(lo.y - pad);
  out->lower_z = down(lo.z - pad);
  out->upper_x = up(hi.x + pad);
  out->upper_y = up(hi.y + pad);
  out->upper_z = up(hi.z + pad);
}

void exactBounds(const RTCBoundsFunctionArguments* args) {
  const GeomInfo& g = *static_cast<const GeomInfo*>(args->geometryUserPtr);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  if (g.kind == GeomKind::Bilinear) {
    for (std::uint32_t v : g.quads[args->primID]) {
      lo = glm::min(lo, g.mesh->positionsEye[v]);
      hi = glm::max(hi, g.mesh->positionsEye[v]);
    }
  } else {
    glm::dvec3 mlo, mhi;
    surfaceBoundsModel(g.surface, &mlo, &mhi);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 pModel((corner & 1) ? mhi.x : mlo.x, (corner & 2) ? mhi.y : mlo.y,
                              (corner & 4) ? mhi.z : mlo.z);
      const glm::dvec3 pEye = transformPoint(g.mesh->eyeFromModel, pModel);
      lo = glm::min(lo, pEye);
      hi = glm::max(hi, pEye);
    }
  }
  writePaddedBounds(lo, hi, args->bounds_o);
}

// The t below which an exact hit is accepted: the stashed double t when Embree's current tfar
// is that stashed hit's float, else Embree's tfar.
double currentTFar(const RayRecord& rec, float tfar) {
  if (rec.exactHit && float(rec.root.t) == tfar) return rec.root.t;
  return double(tfar);
}

void exactIntersect(const RTCIntersectFunctionNArguments* args) {
  const GeomInfo& g = *static_cast<const GeomInfo*>(args->geometryUserPtr);
  TraceContext* ctx = traceContext(args->context);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    RayRecord& rec = ctx->records[RTCRayN_id(ray, args->N, i)];
    SurfaceRoot roots[kMaxSurfaceRoots];
    RayD frameRay;
    // A re-trace past a rejected triangle starts at its float t: nothing before it may count.
    const double tLo = std::max(rec.tMin, double(RTCRayN_tnear(ray, args->N, i)));
    const int n = solveExactPrimitive(g, args->primID, rec.eye, tLo, rec.tMax, roots, &frameRay);
    const double tFar = currentTFar(rec, RTCRayN_tfar(ray, args->N, i));
    for (int k = 0; k < n; ++k) {
      const SurfaceRoot& r = roots[k];
      if (!(r.t < tFar)) break;
      const bool front = glm::dot(r.normal, frameRay.direction) < 0.0;
      if (!rec.occlusion && g.cullBackFaces && !front) continue;
      RTCRayN_tfar(ray, args->N, i) = float(r.t);
      RTCHitN_Ng_x(hit, args->N, i) = float(r.normal.x);
      RTCHitN_Ng_y(hit, args->N, i) = float(r.normal.y);
      RTCHitN_Ng_z(hit, args->N, i) = float(r.normal.z);
      RTCHitN_u(hit, args->N, i) = float(r.u);
      RTCHitN_v(hit, args->N, i) = float(r.v);
      RTCHitN_primID(hit, args->N, i) = args->primID;
      RTCHitN_geomID(hit, args->N, i) = args->geomID;
      RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
      rec.exactHit = true;
      rec.geomID = args->geomID;
      rec.primID = args->primID;
      rec.root = r;
      rec.front = front;
      break;
    }
  }
}

void exactOccluded(const RTCOccludedFunctionNArguments* args) {
  const GeomInfo& g = *static_cast<const GeomInfo*>(args->geometryUserPtr);
  TraceContext* ctx = traceContext(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    RayRecord& rec = ctx->records[RTCRayN_id(args->ray, args->N, i)];
    SurfaceRoot roots[kMaxSurfaceRoots];
    RayD frameRay;
    if (solveExactPrimitive(g, args->primID, rec.eye, rec.tMin, rec.tMax, roots, &frameRay) > 0)
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

// Decides triangle hits of shadow rays in double: depth range from the exact ray.
void triangleFilter(const RTCFilterFunctionNArguments* args) {
  const GeomInfo& g = *static_cast<const GeomInfo*>(args->geometryUserPtr);
  TraceContext* ctx = traceContext(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const RayRecord& rec = ctx->records[RTCRayN_id(args->ray, args->N, i)];
    TriangleSolve s;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    if (!solveTriangle(*g.mesh, prim, rec.eye, &s) || !(s.t >= rec.tMin && s.t <= rec.tMax) ||
        (!rec.occlusion && g.cullBackFaces && !s.front))
      args->valid[i] = 0;
  }
}

void subdivisionFilter(const RTCFilterFunctionNArguments* args) {
  const GeomInfo& g = *static_cast<const GeomInfo*>(args->geometryUserPtr);
  TraceContext* ctx = traceContext(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const RayRecord& rec = ctx->records[RTCRayN_id(args->ray, args->N, i)];
    const double t = RTCRayN_tfar(args->ray, args->N, i);
    if (!(t >= rec.tMin && t <= rec.tMax)) {
      args->valid[i] = 0;
      continue;
    }
    if (rec.occlusion || !g.cullBackFaces) continue;
    const SubdivisionSurfacePoint sp =
        evaluateSubdivision(g, RTCHitN_primID(args->hit, args->N, i), RTCHitN_u(args->hit, args->N, i),
                            RTCHitN_v(args->hit, args->N, i));
    if (!(glm::dot(sp.normalEye, rec.eye.direction) < 0.0)) args->valid[i] = 0;
  }
}

// Float eye-space positions for traversal, 16 bytes per vertex with w = 0: Embree loads four
// floats per vertex, and the subdivision kernels check all four (a garbage w after the last
// vertex made them assert at random).
void writeVertexBuffer(RTCGeometry geom, const Mesh& mesh) {
  auto* vertex = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 4 * sizeof(float), mesh.positionsEye.size()));
  for (std::size_t v = 0; v < mesh.positionsEye.size(); ++v) {
    for (int k = 0; k < 3; ++k) vertex[4 * v + k] = float(mesh.positionsEye[v][k]);
    vertex[4 * v + 3] = 0.0f;
  }
}

glm::dvec3 newellNormal(const Mesh& mesh, const std::uint32_t* idx, std::uint32_t count) {
  glm::dvec3 n(0.0);
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::dvec3& a = mesh.positionsEye[idx[i]];
    const glm::dvec3& b = mesh.positionsEye[idx[(i + 1) % count]];
    n += glm::cross(a, b);
  }
  return n;
}

}  // namespace

void EmbreeScene::errorCallback(void* self, RTCError code, const char* message) {
  auto* es = static_cast<EmbreeScene*>(self);
  std::lock_guard lock(es->errorMutex_);
  if (es->firstError_.empty())
    es->firstError_ = std::string("Embree error ") + embreeErrorName(int(code)) + " (" +
                      std::to_string(int(code)) + "): " + (message ? message : "(no message)");
}

bool EmbreeScene::memoryCallback(void* self, ssize_t bytes, bool) {
  auto* es = static_cast<EmbreeScene*>(self);
  const std::int64_t now = es->currentBytes_.fetch_add(bytes) + bytes;
  std::int64_t peak = es->peakBytes_.load();
  while (now > peak && !es->peakBytes_.compare_exchange_weak(peak, now)) {
  }
  return true;
}

void EmbreeScene::checkNoError(const char* what) const {
  std::lock_guard lock(errorMutex_);
  // An Embree error here is a bug or an exhausted machine, not bad input.
  if (!firstError_.empty()) throw std::runtime_error(std::string(what) + ": " + firstError_);
}

EmbreeScene::EmbreeScene(const Scene& scene, bool useExactSurfaces, int subdivisionLevel) {
  try {
    build(scene, useExactSurfaces, subdivisionLevel);
  } catch (...) {
    // A constructor that throws runs no destructor: release what Embree already holds.
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
    throw;
  }
}

// One Embree geometry per mesh, in mesh order (so geomIDs follow it): triangles where the
// mesh declares no surface or exact surfaces are off, else the declared surface's own kind.
void EmbreeScene::build(const Scene& scene, bool useExactSurfaces, int subdivisionLevel) {
  createDeviceAndScene();
  std::uint64_t triangleOffset = 0;
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const Mesh& mesh = scene.meshes[mi];
    auto info = std::make_unique<GeomInfo>();
    info->meshIndex = int(mi);
    info->mesh = &mesh;
    info->materialMesh = &mesh;
    info->cullBackFaces = !materialOf(scene, mesh).doubleSided;
    info->triangleOffset = triangleOffset;
    triangleOffset += mesh.triangles.size();
    if (!useExactSurfaces || !mesh.surface) {
      addTriangleMesh(std::move(info));
      continue;
    }
    switch (mesh.surface->type) {
      case Surface::Type::Sphere:
      case Surface::Type::Cylinder:
      case Surface::Type::Torus: addAnalyticSurface(std::move(info)); break;
      case Surface::Type::Bilinear: addBilinearPatches(std::move(info)); break;
      case Surface::Type::Subdivision: addSubdivisionSurface(std::move(info), subdivisionLevel); break;
    }
  }
  rtcCommitScene(scene_);
  checkNoError("building the Embree scene");
}

void EmbreeScene::createDeviceAndScene() {
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw std::runtime_error("Embree: rtcNewDevice failed (error " +
                             std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device_, &EmbreeScene::errorCallback, this);
  rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeScene::memoryCallback, this);
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
}

// Commits `geom`, attaches it to the scene and files `info` under its geomID.
void EmbreeScene::attach(RTCGeometry geom, std::unique_ptr<GeomInfo> info) {
  rtcSetGeometryUserData(geom, info.get());
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene_, geom);
  info->geometry = geom;
  rtcReleaseGeometry(geom);  // the scene holds it
  if (geoms_.size() <= id) geoms_.resize(id + 1);
  geoms_[id] = std::move(info);
}

// Exact surfaces shade with the mesh's material but not its vertex colours
// (docs/SCENE_FORMAT.md §2.2), so shading reads a colourless copy of the mesh's material fields.
void EmbreeScene::prepareExactSurface(GeomInfo& info) {
  const Mesh& mesh = *info.mesh;
  Mesh& proxy = info.colorlessMesh;
  proxy.name = mesh.name;
  proxy.material = mesh.material;
  proxy.vertexColorDrivesMaterial = false;
  info.materialMesh = &proxy;
  info.surface = *mesh.surface;
}

// User geometry of `primitives` primitives, intersected in double by exactIntersect.
RTCGeometry EmbreeScene::newUserGeometry(GeomInfo& info, unsigned primitives) {
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, primitives);
  rtcSetGeometryUserData(geom, &info);
  rtcSetGeometryBoundsFunction(geom, &exactBounds, nullptr);
  rtcSetGeometryIntersectFunction(geom, &exactIntersect);
  rtcSetGeometryOccludedFunction(geom, &exactOccluded);
  ++exactCount_;
  return geom;
}

// The mesh's triangles, traversed in float; hits are re-solved in double (finishClosestHit,
// triangleFilter). A mesh without triangles adds nothing.
void EmbreeScene::addTriangleMesh(std::unique_ptr<GeomInfo> info) {
  const Mesh& mesh = *info->mesh;
  if (mesh.triangles.empty()) return;
  info->kind = GeomKind::Triangles;
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  writeVertexBuffer(geom, mesh);
  auto* index = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.triangles.size()));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) index[3 * t + k] = mesh.triangles[t].v[k];
  // Closest hits are checked after traversal (finishClosestHit): a filter on every
  // candidate costs more than re-tracing the rare rejected one. Shadow rays take any hit,
  // so there the filter decides.
  rtcSetGeometryOccludedFilterFunction(geom, &triangleFilter);
  attach(geom, std::move(info));
}

// A sphere, cylinder or torus: one user-geometry primitive, solved in the node's model space.
void EmbreeScene::addAnalyticSurface(std::unique_ptr<GeomInfo> info) {
  prepareExactSurface(*info);
  switch (info->surface.type) {
    case Surface::Type::Sphere: info->kind = GeomKind::Sphere; break;
    case Surface::Type::Cylinder: info->kind = GeomKind::Cylinder; break;
    default: info->kind = GeomKind::Torus; break;
  }
  info->modelFromEye = glm::inverse(info->mesh->eyeFromModel);
  RTCGeometry geom = newUserGeometry(*info, 1);
  attach(geom, std::move(info));
}

// One bilinear patch per quad of the mesh, solved in eye space: the polygons, or else the
// triangles taken in pairs (quadOfTrianglePair). The loader has refused every bilinear mesh
// that is not made of quads (docs/SCENE_FORMAT.md §2.2), so a failure here is a bug.
void EmbreeScene::addBilinearPatches(std::unique_ptr<GeomInfo> info) {
  prepareExactSurface(*info);
  info->kind = GeomKind::Bilinear;
  const Mesh& mesh = *info->mesh;
  if (!mesh.polygons.empty()) {
    for (const Polygon& p : mesh.polygons) {
      SHADELAB_CHECK_EQ(p.count, 4u);
      const std::uint32_t* v = &mesh.polygonVertices[p.first];
      info->quads.push_back({v[0], v[1], v[2], v[3]});
      info->quadFirstTriangle.push_back(p.firstTriangle);
    }
  } else {
    SHADELAB_CHECK_EQ(mesh.triangles.size() % 2, 0u);
    for (std::size_t t = 0; t + 1 < mesh.triangles.size(); t += 2) {
      const auto quad = quadOfTrianglePair(mesh.triangles[t], mesh.triangles[t + 1]);
      SHADELAB_CHECK(quad.has_value());
      info->quads.push_back(*quad);
      info->quadFirstTriangle.push_back(std::uint32_t(t));
    }
  }
  RTCGeometry geom = newUserGeometry(*info, unsigned(info->quads.size()));
  attach(geom, std::move(info));
}

// The mesh as a Catmull-Clark cage (its polygons, or else its triangles) at the given
// tessellation rate; hits come from Embree's tessellation, normals from the limit surface.
// Every loaded primitive has at least one triangle, so the cage has faces.
void EmbreeScene::addSubdivisionSurface(std::unique_ptr<GeomInfo> info, int subdivisionLevel) {
  prepareExactSurface(*info);
  info->kind = GeomKind::Subdivision;
  const Mesh& mesh = *info->mesh;
  std::vector<std::uint32_t> counts, indices;
  if (!mesh.polygons.empty()) {
    for (const Polygon& p : mesh.polygons) {
      counts.push_back(p.count);
      info->faceFirstTriangle.push_back(p.firstTriangle);
      for (std::uint32_t k = 0; k < p.count; ++k) indices.push_back(mesh.polygonVertices[p.first + k]);
    }
  } else {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      counts.push_back(3);
      info->faceFirstTriangle.push_back(std::uint32_t(t));
      for (int k = 0; k < 3; ++k) indices.push_back(mesh.triangles[t].v[k]);
    }
  }
  SHADELAB_CHECK(!counts.empty());
  std::size_t offset = 0;
  for (std::uint32_t c : counts) {
    info->faceNormalEye.push_back(newellNormal(mesh, &indices[offset], c));
    offset += c;
  }
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SUBDIVISION);
  auto* face = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_FACE, 0, RTC_FORMAT_UINT, sizeof(std::uint32_t), counts.size()));
  std::copy(counts.begin(), counts.end(), face);
  auto* index = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(std::uint32_t), indices.size()));
  std::copy(indices.begin(), indices.end(), index);
  writeVertexBuffer(geom, mesh);
  rtcSetGeometryTessellationRate(geom, float(subdivisionLevel));
  rtcSetGeometryIntersectFilterFunction(geom, &subdivisionFilter);
  rtcSetGeometryOccludedFilterFunction(geom, &subdivisionFilter);
  ++subdivisionCount_;
  attach(geom, std::move(info));
}

bool finishClosestHit(const EmbreeScene& es, RTCRayHit& rh, RayRecord& rec, RTCIntersectContext* context) {
  bool retraced = false;
  const float tfarStart = rec.tMax == std::numeric_limits<double>::infinity()
                              ? std::numeric_limits<float>::infinity()
                              : float(rec.tMax * (1.0 + 1e-6));
  while (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    const GeomInfo& g = es.geometry(rh.hit.geomID);
    if (g.kind != GeomKind::Triangles) return retraced;  // decided exactly during traversal
    TriangleSolve s;
    const bool solved = solveTriangle(*g.mesh, rh.hit.primID, rec.eye, &s);
    if (solved && s.t > rec.tMax) {
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;  // beyond the far plane: so is everything after
      return retraced;
    }
    if (solved && s.t >= rec.tMin && !(g.cullBackFaces && !s.front)) {
      rec.triangle = s;
      rec.triangleAccepted = true;
      return retraced;
    }
    // Rejected (nearer than znear, a culled back face, or degenerate): continue past it.
    retraced = true;
    rh.ray.tnear = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity());
    rh.ray.tfar = tfarStart;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rec.exactHit = false;
    if (!(rh.ray.tnear <= rh.ray.tfar)) return retraced;
    rtcIntersect1(es.handle(), context, &rh);
  }
  return retraced;
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

}  // namespace shadelab::tracer
