// The lighting model of lighting_model.h (GL 2.1 §2.14.1, eq. 2.1 to 2.5) with everything that
// does not vary from point to point computed once per render: the renderer's per-point loop
// then pays only for the terms the scene has ("model only what a scene requires").
//
// Prepared once, from the scene's LightingParams and its model bits (selectShade's bits):
//   * per light: which of position, attenuation and spot it needs. A light with attenuation
//     (1, 0, 0) skips the division (1 / (1 + 0 d + 0 d^2) is exactly 1); a light with neither
//     attenuation nor spot skips the multiplication by att * spot = 1 (exact). A directional
//     light under the infinite viewer has a constant Blinn half vector, normalised once with the
//     very expression evaluateLight uses.
//   * per material and light: the products a_m a_i, d_m d_i, s_m s_i (the same products
//     evaluateLight forms, so the same values), and emission + a_m a_s; the specular term is
//     skipped where s_m s_i is zero (evaluateLight would add f_i spec_i * 0 = 0 for every
//     finite spec_i, and spec_i <= 1 + a few ulps for unit vectors).
//   * exponents (shininess, spot exponent): PreparedPower below.
// The sum runs over the lights in the same order with the same operations as
// gl::evaluateUnclamped<F>, so with PowerMode::Exact the result is bit-identical to
// gl::shade<F> (tests/tracer/prepared_lighting_test.cpp checks this on random inputs).
//
// PowerMode::IntegerSquaring: an integer exponent n in [1, 128] (GL's shininess and spot
// exponent range) is evaluated by binary powering in double instead of std::pow. Any chain of
// n - 1 rounded multiplications returns x^n (1 + theta), |theta| <= gamma_{n-1} =
// (n - 1) u / (1 - (n - 1) u) (Higham 2002, Accuracy and Stability of Numerical Algorithms,
// §3.1, by induction on the chain): at most 1.5e-14 relative in double for n = 128, far inside
// the tracer's 1e-6 closed-form tolerance; in float (computed in double, rounded once) within
// one float ulp of the exact power. Other exponents (fractional, or above 128) use std::pow.
//
// Both renderers evaluate the model through it with PowerMode::IntegerSquaring: the tracer
// (tracer/shading.cpp, shade_batch.h) and, through SurfaceShader::shade (surface_shading.h),
// the rasterizer's vertices and Phong fragments, so a power is evaluated the same way
// everywhere.
//
// What this does not do: two-sided lighting, colour material, fog, area lights or shadows
// (the caller resolves the face and material, fogs, and passes a per-light visibility mask).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "src/core/shading/lighting_model.h"

namespace shadelab::gl {

enum class PowerMode { Exact, IntegerSquaring };

// x^s for x >= 0 with GL's x^0 = 1 (powClamped after its clamp), specialised per exponent.
template <typename T>
struct PreparedPower {
  T exponent = T(0);
  int integer = 0;  // > 0: evaluate by binary powering; 0 with exponent 0: the constant 1
  bool general = false;

  static PreparedPower make(T s, PowerMode mode) {
    PreparedPower p;
    p.exponent = s;
    if (s == T(0)) return p;
    if (mode == PowerMode::IntegerSquaring && s >= T(1) && s <= T(128) && s == std::floor(s)) {
      p.integer = int(s);
      return p;
    }
    p.general = true;
    return p;
  }

  // x already clamped to >= 0.
  T operator()(T x) const {
    if (general) return std::pow(x, exponent);
    if (integer == 0) return T(1);
    double base = double(x), result = 1.0;
    for (unsigned k = unsigned(integer);;) {
      if (k & 1u) result *= base;
      k >>= 1;
      if (k == 0) break;
      base *= base;
    }
    return T(result);
  }
};

template <typename T>
struct PreparedLight {
  bool positional = false;  // (F & kModelPositional) && light.positional
  bool attenuated = false;  // (F & kModelAttenuation), positional, k != (1, 0, 0)
  bool spot = false;        // (F & kModelSpot) && light.hasSpot
  bool constantHalf = false;
  Vec3<T> position{T(0)};                      // positional: eye-space position
  Vec3<T> directionToLight{T(0), T(0), T(1)};  // directional: unit VP_i
  Vec3<T> halfVector{T(0)};                    // constantHalf: normalizeOrZero(VP_i + (0, 0, 1))
  T k0 = T(1), k1 = T(0), k2 = T(0);
  Vec3<T> spotDirection{T(0), T(0), T(-1)};
  T spotCosCutoff = T(-1);
  PreparedPower<T> spotPower;
};

// The lights and model switches of one render.
template <typename T>
struct PreparedLighting {
  std::uint32_t bits = 0;  // the model bits (kModelBits & the scene's feature bits)
  bool localViewer = false;
  bool phong = false;
  bool specular = false;  // kModelSpecular
  PowerMode powerMode = PowerMode::Exact;
  Vec3<T> globalAmbient{T(0)};
  std::vector<PreparedLight<T>> lights;
};

template <typename T>
PreparedLighting<T> prepareLighting(const LightingParams<T>& params, std::uint32_t featureBits,
                                    PowerMode mode) {
  PreparedLighting<T> p;
  const std::uint32_t F = featureBits & kModelBits;
  p.bits = F;
  p.localViewer = (F & kModelLocalViewer) && params.localViewer;
  p.phong = (F & kModelPhongSpecular) && params.phongSpecular;
  p.specular = (F & kModelSpecular) != 0;
  p.powerMode = mode;
  p.globalAmbient = params.globalAmbient;
  for (const LightParams<T>& l : params.lights) {
    PreparedLight<T> q;
    q.positional = (F & kModelPositional) && l.positional;
    q.attenuated = q.positional && (F & kModelAttenuation) && !(l.k0 == T(1) && l.k1 == T(0) && l.k2 == T(0));
    q.spot = (F & kModelSpot) && l.hasSpot;
    q.position = Vec3<T>(l.positionEye);
    q.directionToLight = l.directionToLightEye;
    q.constantHalf = !q.positional && !p.localViewer && !p.phong;
    if (q.constantHalf) q.halfVector = normalizeOrZero(l.directionToLightEye + Vec3<T>(T(0), T(0), T(1)));
    q.k0 = l.k0;
    q.k1 = l.k1;
    q.k2 = l.k2;
    q.spotDirection = l.spotDirectionEye;
    q.spotCosCutoff = l.spotCosCutoff;
    q.spotPower = PreparedPower<T>::make(l.spotExponent, mode);
    p.lights.push_back(q);
  }
  return p;
}

// One material under the prepared lights.
template <typename T>
struct PreparedMaterial {
  struct PerLight {
    Vec3<T> ambient{T(0)}, diffuse{T(0)}, specular{T(0)};  // a_m a_i, d_m d_i, s_m s_i
    bool specularTerm = false;                             // kModelSpecular and s_m s_i != 0
  };
  Vec3<T> base{T(0)};  // e_m + a_m a_s
  PreparedPower<T> shininess;
  std::vector<PerLight> lights;
};

// `params` are the LightingParams `lighting` was prepared from. Reuses out's storage, so a
// caller that must prepare per point (colour material) does not allocate per point.
template <typename T>
void prepareMaterial(const PreparedLighting<T>& lighting, const LightingParams<T>& params,
                     const MaterialParams<T>& m, PreparedMaterial<T>* out) {
  out->base = m.emission + m.ambient * lighting.globalAmbient;
  out->shininess = PreparedPower<T>::make(m.shininess, lighting.powerMode);
  out->lights.resize(params.lights.size());
  for (std::size_t i = 0; i < params.lights.size(); ++i) {
    const LightParams<T>& l = params.lights[i];
    typename PreparedMaterial<T>::PerLight& q = out->lights[i];
    q.ambient = m.ambient * l.ambient;
    q.diffuse = m.diffuse * l.diffuse;
    q.specular = m.specular * l.specular;
    q.specularTerm = lighting.specular && q.specular != Vec3<T>(T(0));
  }
}

// The unclamped colour of eq. 2.1 (gl::evaluateUnclamped<F> with the prepared constants).
// visible: nullptr, or one flag per light; a light that is not visible keeps its ambient term
// only (as gl::shade with that light's diffuse and specular colours set to zero).
template <typename T>
inline Vec3<T> evaluatePrepared(const PreparedLighting<T>& lighting, const PreparedMaterial<T>& m,
                                const Vec3<T>& pEye, const Vec3<T>& nEye,
                                const std::uint8_t* visible = nullptr) {
  Vec3<T> c = m.base;
  const Vec3<T> vEye = lighting.localViewer ? normalizeOrZero(-pEye) : Vec3<T>(T(0), T(0), T(1));
  const std::size_t count = lighting.lights.size();
  for (std::size_t i = 0; i < count; ++i) {
    const PreparedLight<T>& light = lighting.lights[i];
    const typename PreparedMaterial<T>::PerLight& ml = m.lights[i];
    Vec3<T> l = light.directionToLight;
    T attenuation = T(1), spot = T(1);
    if (light.positional) {
      const Vec3<T> toLight = light.position - pEye;
      const T distance = std::sqrt(glm::dot(toLight, toLight));
      l = normalizeOrZero(toLight);
      if (light.attenuated) {
        T denominator = light.k0 + light.k1 * distance + light.k2 * (distance * distance);
        if (!(denominator >= std::numeric_limits<T>::min())) denominator = std::numeric_limits<T>::min();
        attenuation = T(1) / denominator;
      }
    }
    if (light.spot) {
      const T cosAngle = -glm::dot(l, light.spotDirection);
      spot = cosAngle >= light.spotCosCutoff ? light.spotPower(cosAngle > T(0) ? cosAngle : T(0)) : T(0);
    }
    const bool lit = visible == nullptr || visible[i] != 0;
    Vec3<T> diffuse(T(0)), specular(T(0));
    const T nDotL = glm::dot(nEye, l);
    const T nDotLClamped = nDotL > T(0) ? nDotL : T(0);
    if (lit) diffuse = nDotLClamped * ml.diffuse;
    if (lit && ml.specularTerm && nDotLClamped > T(0)) {
      T base;
      if (lighting.phong) {
        const Vec3<T> r = (T(2) * nDotL) * nEye - l;
        base = glm::dot(r, vEye);
      } else if (light.constantHalf) {
        base = glm::dot(nEye, light.halfVector);
      } else {
        base = glm::dot(nEye, normalizeOrZero(l + vEye));
      }
      specular = m.shininess(base > T(0) ? base : T(0)) * ml.specular;
    }
    const Vec3<T> sum = ml.ambient + diffuse + specular;
    if (light.attenuated || light.spot)
      c += (attenuation * spot) * sum;
    else
      c += sum;
  }
  return c;
}

}  // namespace shadelab::gl
