#include "tracer/shading.h"

#include <cmath>
#include <limits>
#include <type_traits>

#include "src/core/shading/shading_context.h"
#include "src/core/util/check.h"
#include "tracer/shade_batch.h"

namespace shadelab::tracer {

bool resolveHit(const EmbreeScene& es, const RTCRayHit& rayhit, const RayRecord& rec, SurfaceSample* out) {
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  const GeomInfo& g = es.geometry(rayhit.hit.geomID);
  out->geom = &g;
  out->geomID = rayhit.hit.geomID;
  out->primID = rayhit.hit.primID;
  const RayD& ray = rec.eye;
  switch (g.kind) {
    case GeomKind::Triangles: {
      // The exact hit of the double ray with the double triangle; its barycentrics are
      // perspective-correct by construction (they are those of the 3D point).
      SHADELAB_CHECK(rec.triangleAccepted);  // finishClosestHit solved it when accepting it
      const TriangleSolve& s = rec.triangle;
      out->t = s.t;
      out->pEye = ray.at(s.t);
      out->front = s.front;
      const double b0 = 1.0 - s.b1 - s.b2;
      out->barycentric = glm::dvec3(b0, s.b1, s.b2);
      const Mesh& mesh = *g.mesh;
      const std::size_t t = out->primID;
      out->nEye = normalizeOrZero(b0 * mesh.cornerNormalEye(t, 0) + s.b1 * mesh.cornerNormalEye(t, 1) +
                                  s.b2 * mesh.cornerNormalEye(t, 2));
      if (mesh.hasVertexColors()) {
        const Triangle& tri = mesh.triangles[t];
        out->vertexColor =
            b0 * mesh.colors[tri.v[0]] + s.b1 * mesh.colors[tri.v[1]] + s.b2 * mesh.colors[tri.v[2]];
      }
      out->sceneTriangle = std::int64_t(g.triangleOffset + t);
      return true;
    }
    case GeomKind::Sphere:
    case GeomKind::Cylinder:
    case GeomKind::Torus:
    case GeomKind::Bilinear: {
      SHADELAB_CHECK(rec.exactHit && rec.geomID == out->geomID && rec.primID == out->primID);
      out->t = rec.root.t;
      out->pEye = ray.at(rec.root.t);
      out->front = rec.front;
      if (g.kind == GeomKind::Bilinear) {
        out->nEye = normalizeOrZero(rec.root.normal);  // solved in eye space
        out->barycentric = glm::dvec3(rec.root.u, rec.root.v, 0.0);
        out->sceneTriangle = std::int64_t(g.triangleOffset + g.quadFirstTriangle[out->primID]);
      } else {
        out->nEye = normalizeOrZero(transformNormal(g.mesh->normalEyeFromModel, rec.root.normal));
        out->sceneTriangle = std::int64_t(g.triangleOffset);
      }
      return true;
    }
    case GeomKind::Subdivision: {
      // Embree's tessellated hit: t is float, the normal the limit surface's at (u, v).
      out->t = double(rayhit.ray.tfar);
      out->pEye = ray.at(out->t);
      const SubdivisionSurfacePoint sp = evaluateSubdivision(g, out->primID, rayhit.hit.u, rayhit.hit.v);
      out->nEye = sp.normalEye;
      out->front = glm::dot(sp.normalEye, ray.direction) < 0.0;
      out->barycentric = glm::dvec3(rayhit.hit.u, rayhit.hit.v, 0.0);
      out->sceneTriangle = std::int64_t(g.triangleOffset + g.faceFirstTriangle[out->primID]);
      return true;
    }
  }
  return false;
}

bool occluded(const EmbreeScene& es, RayRecord& record, const glm::dvec3& pEye, const glm::dvec3& direction,
              double tMin, double tMax) {
  record = RayRecord{};
  record.eye = {pEye, direction};
  record.tMin = tMin;
  record.tMax = tMax;
  record.occlusion = true;
  TraceContext ctx;
  initTraceContext(&ctx, &record, false);
  RTCRay ray;
  ray.org_x = float(pEye.x);
  ray.org_y = float(pEye.y);
  ray.org_z = float(pEye.z);
  ray.dir_x = float(direction.x);
  ray.dir_y = float(direction.y);
  ray.dir_z = float(direction.z);
  // Float bounds a little wider than the double range: the filters decide in double.
  ray.tnear = float(tMin * 0.999);
  ray.tfar = std::isfinite(tMax) ? float(tMax * 1.001) : std::numeric_limits<float>::infinity();
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(es.handle(), &ctx.rtc, &ray);
  return ray.tfar == -std::numeric_limits<float>::infinity();
}

namespace {

// The start of a shadow ray: far enough along it that the surface it leaves, re-solved in
// double, is not found again.
double shadowTMin(const glm::dvec3& pEye, const glm::dvec3& direction) {
  const double len = glm::length(direction);
  return std::max(1e-7, 1e-9 * (1.0 + glm::length(pEye)) / len);
}

struct AreaVisibilityContext {
  const EmbreeScene* es;
  RayRecord* record;
  glm::dvec3 pEye;
  std::int64_t* rays;
};

bool areaPointVisible(void* context, const glm::dvec3& pLightEye) {
  auto* c = static_cast<AreaVisibilityContext*>(context);
  const glm::dvec3 dir = pLightEye - c->pEye;
  if (!(glm::dot(dir, dir) > 0.0)) return true;
  ++*c->rays;
  return !occluded(*c->es, *c->record, c->pEye, dir, shadowTMin(c->pEye, dir), 1.0 - 1e-7);
}

template <typename T>
gl::LightTerms<double> toDouble(const gl::LightTerms<T>& t) {
  gl::LightTerms<double> d;
  d.distance = double(t.distance);
  d.attenuation = double(t.attenuation);
  d.spot = double(t.spot);
  d.nDotL = double(t.nDotL);
  d.specularFactor = double(t.specularFactor);
  d.ambient = glm::dvec3(t.ambient);
  d.diffuse = glm::dvec3(t.diffuse);
  d.specular = glm::dvec3(t.specular);
  return d;
}

}  // namespace

template <typename T>
ShadingSetup<T> makeShadingSetup(const Scene& scene, const EmbreeScene& es, const TraceOptions& o) {
  ShadingSetup<T> s{
      &scene, &es, SurfaceShader<T>(scene, /*includeAreaEmulation=*/false), {}, o.areaTolerance, o.shadows,
      {},     {}};
  for (const AreaLight& a : scene.areaLights) s.areas.push_back(makeAreaLightSetup<T>(a));
  const gl::LightingParams<T>& punctual = s.shader.lighting();
  s.prepared = gl::prepareLighting(punctual, featuresOf(scene).bits, gl::PowerMode::IntegerSquaring);
  s.materials.resize(es.geometryCount());
  for (unsigned id = 0; id < es.geometryCount(); ++id) {
    const Mesh& mesh = *es.geometry(id).materialMesh;
    typename ShadingSetup<T>::GeomMaterials& gm = s.materials[id];
    ColorMaterialMode mode;
    gm.perVertex = colorMaterialApplies(scene.state, mesh, Face::Front, &mode) ||
                   colorMaterialApplies(scene.state, mesh, Face::Back, &mode);
    if (gm.perVertex) continue;
    gl::prepareMaterial(s.prepared, punctual, resolveMaterial<T>(scene, mesh, Face::Front, glm::dvec4(1.0)),
                        &gm.front);
    gl::prepareMaterial(s.prepared, punctual, resolveMaterial<T>(scene, mesh, Face::Back, glm::dvec4(1.0)),
                        &gm.back);
  }
  return s;
}

namespace {

// Whether light i of the scene is hidden from hit.pEye by a shadow ray (the general path's
// test, shared so both give the same answer).
bool punctualLightOccluded(const EmbreeScene& es, const Light& light, const SurfaceSample& hit,
                           const glm::dvec3& nUsed, RayRecord& record, std::int64_t* rays) {
  glm::dvec3 dir;
  double tMax;
  if (light.isPositional()) {
    dir = glm::dvec3(light.positionEye) - hit.pEye;
    tMax = 1.0 - 1e-7;
  } else {
    dir = normalizeOrZero(glm::dvec3(light.positionEye));
    tMax = std::numeric_limits<double>::infinity();
  }
  if (!(glm::dot(dir, nUsed) > 0.0)) return false;  // unlit side: nothing to hide
  ++*rays;
  return occluded(es, record, hit.pEye, dir, shadowTMin(hit.pEye, dir), tMax);
}

// The sequence of shadeSurfacePoint (surface_shading.h) without area lights, on the prepared
// model: lighting off -> face -> normal -> material -> prepared model (shadowed lights keep
// their ambient term) -> clamp -> fog -> clamp. The same operations as the general path,
// except exponents (prepared_lighting.h: integer ones by squaring).
template <typename T>
ShadeResult shadePrepared(const ShadingSetup<T>& setup, const SurfaceSample& hit,
                          ShadingScratch<T>& scratch) {
  const Scene& scene = *setup.scene;
  const SurfaceShader<T>& shader = setup.shader;
  const Mesh& mesh = *hit.geom->materialMesh;
  const Vec3<T> pEye(hit.pEye);
  ShadeResult result;
  Vec3<T> beforeFog;
  if (!shader.lightingEnabled()) {
    result.normalUsed = glm::dvec3(Vec3<T>(hit.nEye));
    beforeFog = clamp01(unlitColor<T>(scene, mesh, hit.vertexColor));
  } else {
    const Face face = lightingFace(scene.state, hit.front);
    const Vec3<T> nEye(hit.nEye);
    const Vec3<T> normalUsed = face == Face::Back ? -nEye : nEye;
    result.normalUsed = glm::dvec3(normalUsed);
    const typename ShadingSetup<T>::GeomMaterials& gm = setup.materials[hit.geomID];
    const gl::PreparedMaterial<T>* m = face == Face::Back ? &gm.back : &gm.front;
    if (gm.perVertex) {
      gl::prepareMaterial(setup.prepared, shader.lighting(),
                          resolveMaterial<T>(scene, mesh, face, hit.vertexColor), &scratch.material);
      m = &scratch.material;
    }
    const std::uint8_t* visible = nullptr;
    if (setup.shadows) {
      const glm::dvec3 nUsed = face == Face::Back ? -hit.nEye : hit.nEye;
      scratch.visible.assign(scene.lights.size(), 1);
      for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (punctualLightOccluded(*setup.embree, scene.lights[i], hit, nUsed, scratch.shadowRecord,
                                  &scratch.shadowRays))
          scratch.visible[i] = 0;
      visible = scratch.visible.data();
    }
    beforeFog = clamp01(gl::evaluatePrepared(setup.prepared, *m, pEye, normalUsed, visible));
  }
  Vec3<T> color = beforeFog;
  if (shader.fogEnabled()) {
    const gl::FogParams<T>& f = shader.fog();
    color = clamp01(gl::applyFog(f, beforeFog, gl::fogFactor(f, gl::fogDistance(f, pEye))));
  }
  result.color = glm::dvec3(color);
  return result;
}

}  // namespace

template <typename T>
ShadeResult shadeSample(const ShadingSetup<T>& setup, const SurfaceSample& hit, ShadingScratch<T>& scratch,
                        ShadeLog* log) {
  if (setup.areas.empty() && !log) return shadePrepared(setup, hit, scratch);
  const Scene& scene = *setup.scene;
  const gl::LightingParams<T>& punctual = setup.shader.lighting();
  const bool general = !setup.areas.empty() || setup.shadows;
  const gl::LightingParams<T>* params = &punctual;
  Vec3<T> unclamped(T(0));
  // The tracer's lit colour: the punctual terms (shadowed lights keep only their ambient term:
  // the model's params are darkened, the formula stays the shared one) plus the integrated
  // area lights; without either, the scene's specialised model.
  auto litColor = [&](const gl::MaterialParams<T>& m, const Vec3<T>& p, const Vec3<T>& n) -> Vec3<T> {
    const glm::dvec3 nUsed = lightingFace(scene.state, hit.front) == Face::Back ? -hit.nEye : hit.nEye;
    if (setup.shadows) {
      scratch.params = punctual;
      if (log) log->lightVisible.assign(scene.lights.size(), true);
      for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (punctualLightOccluded(*setup.embree, scene.lights[i], hit, nUsed, scratch.shadowRecord,
                                  &scratch.shadowRays)) {
          scratch.params.lights[i].diffuse = Vec3<T>(T(0));
          scratch.params.lights[i].specular = Vec3<T>(T(0));
          if (log) log->lightVisible[i] = false;
        }
      }
      params = &scratch.params;
    }
    if (!general) {
      if (log) unclamped = gl::evaluateUnclamped<gl::kAllFeatures>(*params, m, p, n);
      return setup.shader.shadeFunction()(*params, m, p, n);
    }
    unclamped = gl::evaluateUnclamped<gl::kAllFeatures>(*params, m, p, n);
    const Vec3<T> vEye = gl::viewerDirection<gl::kAllFeatures>(*params, p);
    AreaVisibilityContext visContext{setup.embree, &scratch.shadowRecord, hit.pEye, &scratch.shadowRays};
    Visibility visibility;
    if (setup.shadows) visibility = {&areaPointVisible, &visContext};
    for (const AreaLightSetup<T>& area : setup.areas) {
      const AreaIntegral integral = integrateAreaLight(area, m, *params, p, n, vEye, setup.areaTolerance,
                                                       kMaxAreaEvaluations, visibility, *scratch.area);
      if (!integral.converged) ++scratch.unconvergedAreaSamples;
      unclamped += Vec3<T>(integral.contribution());
      if (log) log->areas.push_back(integral);
    }
    return clamp01(unclamped);
  };
  const SurfacePoint<T> point{hit.geom->materialMesh, Vec3<T>(hit.pEye), Vec3<T>(hit.nEye), hit.front,
                              hit.vertexColor};
  const ShadedPoint<T> shaded = shadeSurfacePoint(setup.shader, point, FogHere::Yes, litColor);

  ShadeResult result;
  result.normalUsed = glm::dvec3(shaded.normalUsed);
  result.color = glm::dvec3(shaded.color);
  if (log) {
    const Vec3<T> p = point.pEye;
    log->lighting = shaded.lit;
    log->normalUsed = result.normalUsed;
    if (!shaded.lit) {
      log->unclamped = glm::dvec3(unlitColor<T>(scene, *point.mesh, hit.vertexColor));
    } else {
      const gl::MaterialParams<T>& m = shaded.material;
      log->face = shaded.face;
      log->material.ambient = glm::dvec3(m.ambient);
      log->material.diffuse = glm::dvec3(m.diffuse);
      log->material.specular = glm::dvec3(m.specular);
      log->material.emission = glm::dvec3(m.emission);
      log->material.shininess = double(m.shininess);
      const Vec3<T> vEye = gl::viewerDirection<gl::kAllFeatures>(*params, p);
      for (const gl::LightParams<T>& l : params->lights)
        log->lights.push_back(
            toDouble(gl::evaluateLight<gl::kAllFeatures>(l, m, *params, p, shaded.normalUsed, vEye)));
      log->unclamped = glm::dvec3(unclamped);
    }
    log->clamped = glm::dvec3(shaded.beforeFog);
    const gl::FogParams<T>& fog = setup.shader.fog();
    if (fog.kind != gl::FogKind::None) {
      log->fogDistance = double(gl::fogDistance(fog, p));
      log->fogFactor = double(gl::fogFactor(fog, T(log->fogDistance)));
    }
    // The colour render() gives this sample (integer exponents by squaring); the terms above
    // are the general model's, equal to within the bound of prepared_lighting.h.
    if (setup.areas.empty()) result.color = shadePrepared(setup, hit, scratch).color;
    log->color = result.color;
  }
  return result;
}

template <typename T>
void shadeSamples(const ShadingSetup<T>& setup, const SurfaceSample* hits, const std::uint8_t* isHit,
                  std::size_t count, ShadingScratch<T>& scratch, ShadeResult* results) {
  const Scene& scene = *setup.scene;
  const bool batchable =
      std::is_same_v<T, double> && setup.areas.empty() && !setup.shadows && setup.shader.lightingEnabled();
  if constexpr (std::is_same_v<T, double>) {
    if (batchable) {
      for (std::vector<double>& b : scratch.batch) b.resize(count);
      scratch.batchIndex.clear();
      scratch.batchMaterial.clear();
      for (std::size_t i = 0; i < count; ++i) {
        if (!isHit[i]) continue;
        const SurfaceSample& hit = hits[i];
        const typename ShadingSetup<T>::GeomMaterials& gm = setup.materials[hit.geomID];
        if (gm.perVertex) {
          results[i] = shadeSample(setup, hit, scratch);
          continue;
        }
        const Face face = lightingFace(scene.state, hit.front);
        const glm::dvec3 n = face == Face::Back ? -hit.nEye : hit.nEye;
        const std::size_t k = scratch.batchIndex.size();
        for (int c = 0; c < 3; ++c) {
          scratch.batch[c][k] = hit.pEye[c];
          scratch.batch[3 + c][k] = n[c];
        }
        scratch.batchIndex.push_back(i);
        scratch.batchMaterial.push_back(face == Face::Back ? &gm.back : &gm.front);
        results[i].normalUsed = n;
      }
      // Runs of one material, in order.
      const std::size_t batched = scratch.batchIndex.size();
      for (std::size_t start = 0; start < batched;) {
        std::size_t end = start + 1;
        while (end < batched && scratch.batchMaterial[end] == scratch.batchMaterial[start]) ++end;
        ShadeBatchInput in;
        double* color[3];
        for (int c = 0; c < 3; ++c) {
          in.pEye[c] = scratch.batch[c].data() + start;
          in.normalUsed[c] = scratch.batch[3 + c].data() + start;
          color[c] = scratch.batch[6 + c].data() + start;
        }
        shadeBatch(setup.prepared, *scratch.batchMaterial[start], setup.shader.fog(), end - start, in, color);
        start = end;
      }
      for (std::size_t k = 0; k < batched; ++k)
        results[scratch.batchIndex[k]].color =
            glm::dvec3(scratch.batch[6][k], scratch.batch[7][k], scratch.batch[8][k]);
      return;
    }
  }
  for (std::size_t i = 0; i < count; ++i)
    if (isHit[i]) results[i] = shadeSample(setup, hits[i], scratch);
}

template ShadingSetup<double> makeShadingSetup<double>(const Scene&, const EmbreeScene&, const TraceOptions&);
template ShadingSetup<float> makeShadingSetup<float>(const Scene&, const EmbreeScene&, const TraceOptions&);
template ShadeResult shadeSample<double>(const ShadingSetup<double>&, const SurfaceSample&,
                                         ShadingScratch<double>&, ShadeLog*);
template ShadeResult shadeSample<float>(const ShadingSetup<float>&, const SurfaceSample&,
                                        ShadingScratch<float>&, ShadeLog*);
template void shadeSamples<double>(const ShadingSetup<double>&, const SurfaceSample*, const std::uint8_t*,
                                   std::size_t, ShadingScratch<double>&, ShadeResult*);
template void shadeSamples<float>(const ShadingSetup<float>&, const SurfaceSample*, const std::uint8_t*,
                                  std::size_t, ShadingScratch<float>&, ShadeResult*);

}  // namespace shadelab::tracer
