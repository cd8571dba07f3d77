// The sequence around the lighting model, written once for the tracer's hits, the
// rasterizer's vertices (flat, Gouraud) and its Phong fragments:
//
//   lighting off -> face -> normal -> material -> shade -> clamp -> fog -> clamp
//
//   * lighting off (GL_LIGHTING disabled): the unlit colour (vertex colour, else the front
//     diffuse colour), and nothing of the model;
//   * face: two-sided lighting picks the back material for a back-facing point (§2.14.1);
//   * normal: the back face lights with the negated normal; the caller gives the normal as the
//     renderer has it (the tracer and Phong normalise first, Gouraud vertices use the scene's
//     normal as GL does, unnormalised when the scene says `normalize: false`);
//   * material: resolveMaterial (colour material from the vertex colour), once per mesh and
//     face unless colour material makes it vary per vertex;
//   * shade: the scene's model prepared once per render (prepared_lighting.h: per-light
//     constants hoisted, only the terms the scene has, integer exponents 1..128 by squaring,
//     as the tracer evaluates them), or the caller's own lit colour (the tracer adds shadows
//     and integrated area lights), clamped;
//   * fog (GL 2.1 §3.10) at the point's own eye-space distance, when the caller fogs here:
//     the rasterizer's vertex stage does not, since GL fogs fragments.
//
// What this does not do: decide facing (the renderer does, from the window-space area or the
// ray), interpolate anything, or integrate area lights.
#pragma once

#include <cstddef>
#include <vector>

#include "src/core/scene/scene.h"
#include "src/core/shading/features.h"
#include "src/core/shading/lighting_model.h"
#include "src/core/shading/prepared_lighting.h"
#include "src/core/shading/shading_context.h"

namespace shadelab {

template <typename T>
struct SurfacePoint {
  const Mesh* mesh = nullptr;
  Vec3<T> pEye{T(0)};
  Vec3<T> nEye{T(0)};  // the front side's normal, as the renderer has it
  bool frontFacing = true;
  glm::dvec4 vertexColor{1.0};  // ignored where the mesh has no vertex colours
};

template <typename T>
struct ShadedPoint {
  Vec3<T> color{T(0)};      // the final colour: clamped, fogged, clamped
  Vec3<T> beforeFog{T(0)};  // clamped, before fog
  bool lit = true;          // false: lighting off
  Face face = Face::Front;
  Vec3<T> normalUsed{T(0)};  // after two-sided negation
  gl::MaterialParams<T> material;
};

// Everything a render needs to shade points of one scene, set up once (per render).
template <typename T>
class SurfaceShader {
 public:
  // includeAreaEmulation: add each area light's m x n point lights to the punctual ones (the
  // rasterizer); the tracer integrates area lights itself and passes false.
  SurfaceShader(const Scene& scene, bool includeAreaEmulation)
      : scene_(&scene),
        lighting_(makeLightingParams<T>(scene, includeAreaEmulation)),
        shade_(gl::selectShade<T>(featuresOf(scene).bits)),
        prepared_(gl::prepareLighting(lighting_, featuresOf(scene).bits, gl::PowerMode::IntegerSquaring)),
        fog_(makeFogParams<T>(scene.state.fog)) {
    for (const Mesh& mesh : scene.meshes) {
      MeshMaterials m;
      ColorMaterialMode mode;
      m.perVertex = colorMaterialApplies(scene.state, mesh, Face::Front, &mode) ||
                    colorMaterialApplies(scene.state, mesh, Face::Back, &mode);
      m.front = resolveMaterial<T>(scene, mesh, Face::Front, glm::dvec4(1.0));
      m.back = resolveMaterial<T>(scene, mesh, Face::Back, glm::dvec4(1.0));
      gl::prepareMaterial(prepared_, lighting_, m.front, &m.preparedFront);
      gl::prepareMaterial(prepared_, lighting_, m.back, &m.preparedBack);
      meshes_.push_back(m);
    }
  }

  const Scene& scene() const { return *scene_; }
  const gl::LightingParams<T>& lighting() const { return lighting_; }
  gl::ShadeFunction<T> shadeFunction() const { return shade_; }
  const gl::FogParams<T>& fog() const { return fog_; }
  bool fogEnabled() const { return fog_.kind != gl::FogKind::None; }
  bool lightingEnabled() const { return scene_->state.lighting; }

  // The material of `face` at a point with `vertexColor` (resolved once per mesh and face
  // unless colour material applies to the mesh; meshes outside the scene's list, such as the
  // tracer's proxies, are resolved each time).
  gl::MaterialParams<T> material(const Mesh& mesh, Face face, const glm::dvec4& vertexColor) const {
    const std::ptrdiff_t i = &mesh - scene_->meshes.data();
    if (i >= 0 && std::size_t(i) < meshes_.size() && !meshes_[std::size_t(i)].perVertex)
      return face == Face::Back ? meshes_[std::size_t(i)].back : meshes_[std::size_t(i)].front;
    return resolveMaterial<T>(*scene_, mesh, face, vertexColor);
  }

  // The clamped lit colour of the scene's model at (pEye, nEye) with `material`, the material()
  // of `face` of `mesh` at that point: from the materials prepared once per mesh and face, or,
  // where colour material makes the material vary, prepared here (into per-thread storage).
  Vec3<T> shade(const Mesh& mesh, Face face, const gl::MaterialParams<T>& material, const Vec3<T>& pEye,
                const Vec3<T>& nEye) const {
    const std::ptrdiff_t i = &mesh - scene_->meshes.data();
    if (i >= 0 && std::size_t(i) < meshes_.size() && !meshes_[std::size_t(i)].perVertex) {
      const MeshMaterials& m = meshes_[std::size_t(i)];
      return clamp01(
          gl::evaluatePrepared(prepared_, face == Face::Back ? m.preparedBack : m.preparedFront, pEye, nEye));
    }
    thread_local gl::PreparedMaterial<T> scratch;
    gl::prepareMaterial(prepared_, lighting_, material, &scratch);
    return clamp01(gl::evaluatePrepared(prepared_, scratch, pEye, nEye));
  }

 private:
  struct MeshMaterials {
    bool perVertex = false;
    gl::MaterialParams<T> front, back;
    gl::PreparedMaterial<T> preparedFront, preparedBack;
  };
  const Scene* scene_;
  gl::LightingParams<T> lighting_;
  gl::ShadeFunction<T> shade_;
  gl::PreparedLighting<T> prepared_;
  gl::FogParams<T> fog_;
  std::vector<MeshMaterials> meshes_;
};

enum class FogHere { Yes, No };

// The sequence above with the caller's lit colour: litColor(material, pEye, normalUsed) returns
// the clamped lit colour (the tracer's shadows and area lights).
template <typename T, typename LitColor>
ShadedPoint<T> shadeSurfacePoint(const SurfaceShader<T>& shader, const SurfacePoint<T>& p, FogHere fog,
                                 LitColor&& litColor) {
  ShadedPoint<T> out;
  const Scene& scene = shader.scene();
  if (!shader.lightingEnabled()) {
    out.lit = false;
    out.normalUsed = p.nEye;
    out.beforeFog = clamp01(unlitColor<T>(scene, *p.mesh, p.vertexColor));
  } else {
    out.face = lightingFace(scene.state, p.frontFacing);
    out.normalUsed = out.face == Face::Back ? -p.nEye : p.nEye;
    out.material = shader.material(*p.mesh, out.face, p.vertexColor);
    out.beforeFog = clamp01(litColor(out.material, p.pEye, out.normalUsed));
  }
  out.color = out.beforeFog;
  if (fog == FogHere::Yes && shader.fogEnabled()) {
    const gl::FogParams<T>& f = shader.fog();
    out.color = clamp01(gl::applyFog(f, out.beforeFog, gl::fogFactor(f, gl::fogDistance(f, p.pEye))));
  }
  return out;
}

// The sequence with the scene's own model over the shader's lights (SurfaceShader::shade).
template <typename T>
ShadedPoint<T> shadeSurfacePoint(const SurfaceShader<T>& shader, const SurfacePoint<T>& p, FogHere fog) {
  const Face face =
      shader.lightingEnabled() ? lightingFace(shader.scene().state, p.frontFacing) : Face::Front;
  return shadeSurfacePoint(
      shader, p, fog,
      [&shader, &p, face](const gl::MaterialParams<T>& m, const Vec3<T>& pEye, const Vec3<T>& n) {
        return shader.shade(*p.mesh, face, m, pEye, n);
      });
}

}  // namespace shadelab
