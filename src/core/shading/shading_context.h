// From the render-ready scene to the lighting model's parameters: the glue both renderers use
// so that they resolve faces, colour material and fog identically.
//
//  * makeLightingParams: the scene's punctual lights, plus (for local-model renderers) each
//    area light's m x n emulation; the tracer passes includeAreaEmulation = false and
//    integrates the area lights itself.
//  * resolveMaterial: which face's material a sample uses (two-sided lighting), with colour
//    material applied from the vertex colour.
//  * unlitColor: the colour with lighting off (vertex colour, else the material's diffuse).
#pragma once

#include "src/core/scene/scene.h"
#include "src/core/shading/features.h"
#include "src/core/shading/lighting_model.h"

namespace shadelab {

template <typename T>
gl::LightParams<T> makeLightParams(const Light& light) {
  gl::LightParams<T> p;
  p.positionEye = Vec4<T>(light.positionEye);
  p.positional = light.isPositional();
  p.directionToLightEye =
      p.positional ? Vec3<T>(T(0), T(0), T(1)) : Vec3<T>(normalizeOrZero(glm::dvec3(light.positionEye)));
  p.spotDirectionEye = Vec3<T>(normalizeOrZero(light.spotDirectionEye));
  p.ambient = Vec3<T>(light.ambient);
  p.diffuse = Vec3<T>(light.diffuse);
  p.specular = Vec3<T>(light.specular);
  p.k0 = T(light.attenuation.x);
  p.k1 = T(light.attenuation.y);
  p.k2 = T(light.attenuation.z);
  p.spotExponent = T(light.spotExponent);
  p.hasSpot = light.hasSpot();
  p.spotCosCutoff = cosDegrees(T(light.spotCutoffDegrees));
  return p;
}

template <typename T>
gl::LightingParams<T> makeLightingParams(const Scene& scene, bool includeAreaEmulation) {
  gl::LightingParams<T> p;
  p.globalAmbient = Vec3<T>(glm::dvec3(scene.state.lightModelAmbient));
  p.localViewer = scene.state.localViewer;
  p.phongSpecular = scene.state.specular == SpecularModel::Phong;
  for (const Light& l : scene.lights) p.lights.push_back(makeLightParams<T>(l));
  if (includeAreaEmulation)
    for (const AreaLight& a : scene.areaLights)
      for (const Light& l : a.emulation()) p.lights.push_back(makeLightParams<T>(l));
  return p;
}

template <typename T>
gl::FogParams<T> makeFogParams(const Fog& fog) {
  gl::FogParams<T> p;
  switch (fog.mode) {
    case FogMode::None: p.kind = gl::FogKind::None; break;
    case FogMode::Linear: p.kind = gl::FogKind::Linear; break;
    case FogMode::Exp: p.kind = gl::FogKind::Exp; break;
    case FogMode::Exp2: p.kind = gl::FogKind::Exp2; break;
    case FogMode::DepthCue: p.kind = gl::FogKind::DepthCue; break;
  }
  p.radial = fog.distance == FogDistance::Radial;
  p.color = Vec3<T>(fog.color);
  p.start = T(fog.start);
  p.end = T(fog.end);
  p.density = T(fog.density);
  p.nearDistance = T(fog.nearDistance);
  p.farDistance = T(fog.farDistance);
  p.nearScale = T(fog.nearScale);
  p.farScale = T(fog.farScale);
  return p;
}

// Whether colour material applies to `face` (Front or Back) under the scene's state, including
// the plain-glTF rule for this mesh.
inline bool colorMaterialApplies(const SceneState& state, const Mesh& mesh, Face face,
                                 ColorMaterialMode* mode) {
  if (!mesh.hasVertexColors()) return false;
  if (state.colorMaterial.enabled) {
    const Face f = state.colorMaterial.face;
    if (f != Face::FrontAndBack && f != face) return false;
    *mode = state.colorMaterial.mode;
    return true;
  }
  if (mesh.vertexColorDrivesMaterial) {
    *mode = ColorMaterialMode::AmbientAndDiffuse;
    return true;
  }
  return false;
}

// The material of `face` for a sample with vertex colour `vertexColor` (ignored when the mesh
// has none). face is Face::Front or Face::Back, already decided by two-sided lighting: with
// twoSide off every sample uses Face::Front.
template <typename T>
gl::MaterialParams<T> resolveMaterial(const Scene& scene, const Mesh& mesh, Face face,
                                      const glm::dvec4& vertexColor) {
  const Material& mat = materialOf(scene, mesh);
  const MaterialFace& mf = face == Face::Back ? mat.back : mat.front;
  gl::MaterialParams<T> m;
  m.ambient = Vec3<T>(glm::dvec3(mf.ambient));
  m.diffuse = Vec3<T>(glm::dvec3(mf.diffuse));
  m.specular = Vec3<T>(glm::dvec3(mf.specular));
  m.emission = Vec3<T>(glm::dvec3(mf.emission));
  m.shininess = T(mf.shininess);
  ColorMaterialMode mode;
  if (colorMaterialApplies(scene.state, mesh, face, &mode)) {
    const Vec3<T> c = Vec3<T>(glm::dvec3(vertexColor));
    switch (mode) {
      case ColorMaterialMode::Ambient: m.ambient = c; break;
      case ColorMaterialMode::Diffuse: m.diffuse = c; break;
      case ColorMaterialMode::Specular: m.specular = c; break;
      case ColorMaterialMode::Emission: m.emission = c; break;
      case ColorMaterialMode::AmbientAndDiffuse:
        m.ambient = c;
        m.diffuse = c;
        break;
    }
  }
  return m;
}

// Lighting off: the vertex colour where the mesh has one, else the front diffuse colour.
template <typename T>
Vec3<T> unlitColor(const Scene& scene, const Mesh& mesh, const glm::dvec4& vertexColor) {
  if (mesh.hasVertexColors()) return Vec3<T>(glm::dvec3(vertexColor));
  return Vec3<T>(glm::dvec3(materialOf(scene, mesh).front.diffuse));
}

// Two-sided lighting: which face's material and which normal a sample uses.
// frontFacing comes from the window-space area (rasterizer) or the geometric normal against
// the ray (tracer).
inline Face lightingFace(const SceneState& state, bool frontFacing) {
  return (state.twoSide && !frontFacing) ? Face::Back : Face::Front;
}

}  // namespace shadelab
