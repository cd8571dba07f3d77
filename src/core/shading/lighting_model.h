// The OpenGL 2.1 fixed-function local lighting model (§2.14.1, equations 2.1 to 2.5) and fog
// (§3.10), once, for both renderers. Header-only, templated on the scalar type (float or
// double) and on the model bits that cost work (ModelBit below; features.h derives a
// scene's bits from its content). Depends on src/core/math alone.
//
// Everything is in eye space. For a point P with unit normal n, material m and lights i:
//
//   c = e_m + a_m a_s + sum_i att_i spot_i [ a_m a_i + (n . VP_i)+ d_m d_i + f_i spec_i s_m s_i ]
//
//   VP_i    unit vector from P to the light (for w = 0 lights, the light's direction)
//   att_i   1 / (k0 + k1 d + k2 d^2) for positional lights, 1 for directional ones
//   spot_i  (PV_i . s_i)+ ^ spotExponent when PV_i . s_i >= cos(cutoff), else 0; 1 at cutoff 180
//   f_i     1 when n . VP_i > 0, else 0 (GL's gating of the specular term)
//   spec_i  Blinn: (n . h)+ ^ shininess, h = normalize(VP_i + VP_e)
//           Phong: (r . VP_e)+ ^ shininess, r = 2 (n . VP_i) n - VP_i
//   VP_e    local viewer: unit vector from P to the eye at the origin; else (0, 0, 1)
//   x^0 = 1 for every x, including 0 (GL's rule), so shininess 0 gives spec = f_i.
// The colour is then clamped to [0, 1] (clampColor) and fog mixes it with the fog colour.
//
// Boundary rules this header decides (tested in tests/unit/lighting_model_test.cpp):
//   * A light exactly at P (d = 0) has no direction: VP_i = 0, so no diffuse and no specular;
//     its attenuated ambient still counts. A zero attenuation denominator is taken as the
//     smallest normal number, so the result is huge-but-finite and clamps, never NaN.
//   * A zero normal (a degenerate interpolated normal) likewise lights only ambient+emission.
//   * The spot test is `>=`: a point exactly on the cone is lit.
//
// What this does not do: choose the face or the material (two-sided lighting and colour
// material are resolved by the caller, see shading_context.h), area-light integration (the
// tracer integrates evaluateLight over the rectangle), textures, shadows.
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "src/core/math/vecmath.h"

namespace shadelab::gl {

// The terms whose work a specialisation can leave out. A bit that is off skips its work and
// takes the term's identity value (att 1, spot 1, no specular, infinite viewer, directional
// lights only, Blinn). The scene feature mask (features.h) uses the same bit values.
enum ModelBit : std::uint32_t {
  kModelSpecular = 1u << 0,
  kModelAttenuation = 1u << 1,
  kModelSpot = 1u << 2,
  kModelLocalViewer = 1u << 3,
  kModelPositional = 1u << 4,
  kModelPhongSpecular = 1u << 12,
};

template <typename T>
struct LightParams {
  Vec4<T> positionEye{T(0), T(0), T(1), T(0)};    // GL_POSITION in eye space
  Vec3<T> directionToLightEye{T(0), T(0), T(1)};  // unit; used when positionEye.w == 0
  Vec3<T> spotDirectionEye{T(0), T(0), T(-1)};    // unit
  Vec3<T> ambient{T(0)}, diffuse{T(1)}, specular{T(1)};
  T k0 = T(1), k1 = T(0), k2 = T(0);
  T spotExponent = T(0);
  T spotCosCutoff = T(-1);
  bool positional = false;
  bool hasSpot = false;  // cutoff != 180
};

template <typename T>
struct MaterialParams {
  Vec3<T> ambient{T(0.2)}, diffuse{T(0.8)}, specular{T(0)}, emission{T(0)};
  T shininess = T(0);
};

template <typename T>
struct LightingParams {
  Vec3<T> globalAmbient{T(0.2)};
  bool localViewer = false;
  bool phongSpecular = false;  // false: Blinn half vector (GL)
  std::vector<LightParams<T>> lights;
};

// Every term of one light at one point, for `inspect` and for area-light integration.
template <typename T>
struct LightTerms {
  T distance = T(0);                                     // |VP| for positional lights, 0 for directional
  T attenuation = T(1);                                  // att_i
  T spot = T(1);                                         // spot_i
  T nDotL = T(0);                                        // (n . VP_i)+
  T specularFactor = T(0);                               // f_i spec_i
  Vec3<T> ambient{T(0)}, diffuse{T(0)}, specular{T(0)};  // before att and spot
  Vec3<T> contribution() const { return (attenuation * spot) * (ambient + diffuse + specular); }
};

// A mask with every feature bit: the general (unspecialised) evaluation.
inline constexpr std::uint32_t kAllFeatures = ~0u;

// One light's terms at pEye with unit (or zero) normal nEye; vEye is VP_e (unit vector to the
// viewer). Feature bits that are off skip their work and take their identity value.
template <std::uint32_t F, typename T>
inline LightTerms<T> evaluateLight(const LightParams<T>& light, const MaterialParams<T>& m,
                                   const LightingParams<T>& params, const Vec3<T>& pEye, const Vec3<T>& nEye,
                                   const Vec3<T>& vEye) {
  LightTerms<T> t;
  Vec3<T> l = light.directionToLightEye;
  if ((F & kModelPositional) && light.positional) {
    const Vec3<T> toLight = Vec3<T>(light.positionEye) - pEye;
    t.distance = std::sqrt(glm::dot(toLight, toLight));
    l = normalizeOrZero(toLight);
    if (F & kModelAttenuation) {
      T denominator = light.k0 + light.k1 * t.distance + light.k2 * (t.distance * t.distance);
      if (!(denominator >= std::numeric_limits<T>::min())) denominator = std::numeric_limits<T>::min();
      t.attenuation = T(1) / denominator;
    }
  }
  if ((F & kModelSpot) && light.hasSpot) {
    const T cosAngle = -glm::dot(l, light.spotDirectionEye);  // PV . s
    t.spot = cosAngle >= light.spotCosCutoff ? powClamped(cosAngle, light.spotExponent) : T(0);
  }
  t.ambient = m.ambient * light.ambient;
  const T nDotL = glm::dot(nEye, l);
  t.nDotL = nDotL > T(0) ? nDotL : T(0);
  t.diffuse = t.nDotL * (m.diffuse * light.diffuse);
  if ((F & kModelSpecular) && t.nDotL > T(0)) {
    T base;
    if ((F & kModelPhongSpecular) && params.phongSpecular) {
      const Vec3<T> r = (T(2) * nDotL) * nEye - l;
      base = glm::dot(r, vEye);
    } else {
      base = glm::dot(nEye, normalizeOrZero(l + vEye));
    }
    t.specularFactor = powClamped(base, m.shininess);
    t.specular = t.specularFactor * (m.specular * light.specular);
  }
  return t;
}

// VP_e: the unit vector from pEye to the viewer.
template <std::uint32_t F, typename T>
inline Vec3<T> viewerDirection(const LightingParams<T>& params, const Vec3<T>& pEye) {
  if ((F & kModelLocalViewer) && params.localViewer) return normalizeOrZero(-pEye);
  return Vec3<T>(T(0), T(0), T(1));
}

// The unclamped colour of eq. 2.1: emission + global ambient + every light.
template <std::uint32_t F, typename T>
inline Vec3<T> evaluateUnclamped(const LightingParams<T>& params, const MaterialParams<T>& m,
                                 const Vec3<T>& pEye, const Vec3<T>& nEye) {
  Vec3<T> c = m.emission + m.ambient * params.globalAmbient;
  const Vec3<T> vEye = viewerDirection<F>(params, pEye);
  for (const LightParams<T>& light : params.lights)
    c += evaluateLight<F>(light, m, params, pEye, nEye, vEye).contribution();
  return c;
}

// The lit colour, clamped to [0, 1] as GL does before fog.
template <std::uint32_t F, typename T>
inline Vec3<T> shade(const LightingParams<T>& params, const MaterialParams<T>& m, const Vec3<T>& pEye,
                     const Vec3<T>& nEye) {
  return clamp01(evaluateUnclamped<F>(params, m, pEye, nEye));
}

// ---- specialisation: a function pointer chosen once per scene ----

template <typename T>
using ShadeFunction = Vec3<T> (*)(const LightingParams<T>&, const MaterialParams<T>&, const Vec3<T>&,
                                  const Vec3<T>&);

// The bits that select a specialisation; other feature bits do not change the evaluation.
inline constexpr std::uint32_t kModelBits = kModelSpecular | kModelAttenuation | kModelSpot |
                                            kModelLocalViewer | kModelPositional | kModelPhongSpecular;

namespace detail {
template <typename T, std::uint32_t... Masks>
constexpr ShadeFunction<T> pickShade(std::uint32_t bits, std::integer_sequence<std::uint32_t, Masks...>) {
  ShadeFunction<T> result = &shade<kAllFeatures, T>;
  ((bits == Masks ? (result = &shade<Masks, T>, 0) : 0), ...);
  return result;
}
// Expands a compact index 0..63 into the six model bits.
constexpr std::uint32_t expandModelBits(std::uint32_t i) {
  std::uint32_t out = 0, bit = 0;
  for (std::uint32_t b = 0; b < 32; ++b)
    if (kModelBits & (1u << b)) {
      if (i & (1u << bit)) out |= 1u << b;
      ++bit;
    }
  return out;
}
template <typename T, std::uint32_t... I>
constexpr ShadeFunction<T> pickShadeIndexed(std::uint32_t bits, std::integer_sequence<std::uint32_t, I...>) {
  return pickShade<T>(bits, std::integer_sequence<std::uint32_t, expandModelBits(I)...>{});
}
}  // namespace detail

// The shade function specialised for a set of model bits (a scene's: featuresOf(scene).bits);
// only their terms are evaluated.
template <typename T>
inline ShadeFunction<T> selectShade(std::uint32_t featureBits) {
  return detail::pickShadeIndexed<T>(featureBits & kModelBits,
                                     std::make_integer_sequence<std::uint32_t, 64>{});
}

// ---- fog (GL 2.1 §3.10, plus the classic depth cue) ----

enum class FogKind { None, Linear, Exp, Exp2, DepthCue };

template <typename T>
struct FogParams {
  FogKind kind = FogKind::None;
  bool radial = false;  // false: c = |z_eye| (eye plane); true: c = |pEye|
  Vec3<T> color{T(0)};
  T start = T(0), end = T(1), density = T(1);
  T nearDistance = T(0), farDistance = T(1), nearScale = T(1), farScale = T(0);
};

template <typename T>
inline T fogDistance(const FogParams<T>& fog, const Vec3<T>& pEye) {
  return fog.radial ? std::sqrt(glm::dot(pEye, pEye)) : std::abs(pEye.z);
}

// The fog factor f in [0, 1] at distance c: 1 keeps the colour, 0 is all fog.
template <typename T>
inline T fogFactor(const FogParams<T>& fog, T c) {
  T f = T(1);
  switch (fog.kind) {
    case FogKind::None: return T(1);
    case FogKind::Linear:
      f = fog.end != fog.start ? (fog.end - c) / (fog.end - fog.start) : (c < fog.end ? T(1) : T(0));
      break;
    case FogKind::Exp: f = std::exp(-fog.density * c); break;
    case FogKind::Exp2: {
      const T dc = fog.density * c;
      f = std::exp(-(dc * dc));
      break;
    }
    case FogKind::DepthCue:
      if (c <= fog.nearDistance)
        f = fog.nearScale;
      else if (c >= fog.farDistance)
        f = fog.farScale;
      else
        f = fog.nearScale +
            (fog.farScale - fog.nearScale) * ((c - fog.nearDistance) / (fog.farDistance - fog.nearDistance));
      break;
  }
  return clamp01(f);
}

// C' = f C + (1 - f) fogColor.
template <typename T>
inline Vec3<T> applyFog(const FogParams<T>& fog, const Vec3<T>& color, T f) {
  if (fog.kind == FogKind::None) return color;
  return f * color + (T(1) - f) * fog.color;
}

}  // namespace shadelab::gl
