// The catalogue's mistakes (src/analysis/verify/catalogue.h) made without the catalogue's own
// switches and helpers, so that the diagnosis is not graded against itself: each is a scene
// transformed here, with its own arithmetic, that an ordinary renderer (shadelab's rasterizer
// with its default request, or Mesa through GL state) draws as the mistake, or an image
// operation written here. diagnosis_test.cpp draws them with the rasterizer,
// tests/oracle/verify_mesa_test.cpp with Mesa.
//
// The scene transforms need lighting that does not depend on where a vertex is (directional
// lights, an infinite viewer, no fog unless said otherwise): expectPositionFreeLighting checks
// that, and every scene they are used on has it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::verify::independent {

// The colour a vertex is lit with depends on its normal and colour only.
inline void expectPositionFreeLighting(const Scene& s) {
  EXPECT_FALSE(s.state.localViewer);
  EXPECT_TRUE(s.areaLights.empty());
  for (const Light& l : s.lights) EXPECT_EQ(l.positionEye.w, 0.0) << l.name << " is not directional";
}

// Screen-space (affine) interpolation: every vertex moved along its eye ray onto one plane of
// constant eye depth. Its window position is unchanged (x / -z is), its lit colour too (lighting
// independent of position), and with the same w at every vertex the perspective-correct
// interpolation of GL 2.1 eq. 3.8 is the affine one: a correct renderer draws the original
// scene interpolated in screen space. The plane is the depth of the nearest vertex, in front of
// the near plane as every vertex is.
inline Scene flattenedOntoOneDepth(Scene s) {
  expectPositionFreeLighting(s);
  EXPECT_EQ(s.state.fog.mode, FogMode::None) << "fog depends on the eye depth";
  double nearest = -1e300;
  for (const Mesh& m : s.meshes)
    for (const glm::dvec3& p : m.positionsEye) {
      EXPECT_LT(p.z, -s.camera.znear) << "a vertex before the near plane would be clipped";
      nearest = std::max(nearest, p.z);
    }
  for (Mesh& m : s.meshes)
    for (glm::dvec3& p : m.positionsEye) p *= nearest / p.z;
  return s;
}

// Flat shading (GL 2.1 §2.14.7: a primitive takes the colour of its provoking vertex): every
// triangle given its own three vertices, each with the provoking vertex's normal and colour,
// drawn smooth. Lit independently of position, every corner has the provoking vertex's colour.
inline Scene provokingValuesAtEveryCorner(Scene s) {
  expectPositionFreeLighting(s);
  for (Mesh& m : s.meshes) {
    EXPECT_TRUE(m.polygons.empty()) << "triangles only";
    Mesh out = m;
    out.positionsEye.clear();
    out.normalsEye.clear();
    out.colors.clear();
    out.triangles.clear();
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Triangle& tri = m.triangles[t];
      const std::uint32_t provoking = tri.v[tri.provoking];
      const std::uint32_t first = std::uint32_t(out.positionsEye.size());
      for (int c = 0; c < 3; ++c) {
        out.positionsEye.push_back(m.positionsEye[tri.v[c]]);
        if (m.hasVertexNormals()) out.normalsEye.push_back(m.normalsEye[provoking]);
        if (m.hasVertexColors()) out.colors.push_back(m.colors[provoking]);
      }
      out.triangles.push_back(Triangle{{first, first + 1, first + 2}, tri.provoking});
    }
    m = out;
  }
  return s;
}

// Per-fragment lighting (Phong, 1975: the normal interpolated and renormalised at each
// fragment): every triangle cut into n x n triangles, each new vertex at barycentric weights
// (i, j, k) / n of its corners in eye space with the weighted normal renormalised and the
// weighted colour. Eye-space barycentrics are the perspective-correct ones at the vertex's
// window position, so per-vertex lighting of the fine mesh lights at those points exactly as
// per-fragment lighting does; between them it is linear over less than a pixel. The weighted
// sums are taken in the triangle's vertex order with integer weights, so that two triangles
// sharing an edge make the same points on it (no cracks).
inline Scene subdividedForPerFragmentLighting(Scene s, int n) {
  for (Mesh& m : s.meshes) {
    EXPECT_TRUE(m.polygons.empty()) << "triangles only";
    EXPECT_TRUE(m.hasVertexNormals());
    Mesh out = m;
    out.positionsEye.clear();
    out.normalsEye.clear();
    out.colors.clear();
    out.triangles.clear();
    out.facetNormalsEye.clear();
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Triangle& tri = m.triangles[t];
      // Vertex (i, j) of the cut: weights n - i - j, i, j of corners 0, 1, 2.
      auto at = [&](int i, int j) {
        const double w[3] = {double(n - i - j), double(i), double(j)};
        glm::dvec3 p(0.0), nrm(0.0);
        glm::dvec4 c(0.0);
        for (int k = 0; k < 3; ++k) {
          p += w[k] * m.positionsEye[tri.v[k]];
          nrm += w[k] * m.normalsEye[tri.v[k]];
          if (m.hasVertexColors()) c += w[k] * m.colors[tri.v[k]];
        }
        out.positionsEye.push_back(p / double(n));
        out.normalsEye.push_back(s.state.normalize ? glm::normalize(nrm) : nrm / double(n));
        if (m.hasVertexColors()) out.colors.push_back(c / double(n));
        return std::uint32_t(out.positionsEye.size() - 1);
      };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i + j < n; ++i) {
          const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i, j + 1);
          out.triangles.push_back(Triangle{{a, b, c}, 2});
          out.facetNormalsEye.push_back(m.facetNormalsEye[t]);
          if (i + j + 1 < n) {
            const std::uint32_t d = at(i + 1, j + 1);
            out.triangles.push_back(Triangle{{b, d, c}, 2});
            out.facetNormalsEye.push_back(m.facetNormalsEye[t]);
          }
        }
    }
    m = out;
  }
  return s;
}

// The other triangulation of a quad mesh: each quad between a sphere's rings is a triangle
// pair (a, b, c), (a, c, d), drawn across its other diagonal as (b, c, d), (b, d, a); the pole
// fans stay. Returns the pairs turned. (A polygon drawn as another fan is conformant: GL 2.1
// §3.5.1.)
inline std::size_t otherDiagonalOfEachTrianglePair(Scene& s) {
  std::size_t turned = 0;
  for (Mesh& m : s.meshes)
    for (std::size_t k = 0; k + 1 < m.triangles.size(); k += 2) {
      const Triangle t0 = m.triangles[k], t1 = m.triangles[k + 1];
      if (t0.v[0] != t1.v[0] || t0.v[2] != t1.v[1]) continue;
      const std::uint32_t a = t0.v[0], b = t0.v[1], c = t0.v[2], d = t1.v[2];
      m.triangles[k] = Triangle{{b, c, d}, 2};
      m.triangles[k + 1] = Triangle{{b, d, a}, 2};
      ++turned;
    }
  return turned;
}

// GL 2.1 §3.10's fog factor of a fog coordinate c (eq. 3.24 to 3.26), clamped to [0, 1].
inline double fogFactorClosedForm(const Fog& fog, double c) {
  double f = 1.0;
  switch (fog.mode) {
    case FogMode::Linear: f = (fog.end - c) / (fog.end - fog.start); break;
    case FogMode::Exp: f = std::exp(-fog.density * c); break;
    case FogMode::Exp2: f = std::exp(-(fog.density * c) * (fog.density * c)); break;
    default: ADD_FAILURE() << "no such fog mode here"; break;
  }
  return std::clamp(f, 0.0, 1.0);
}

// The fog factor interpolated instead of the fog coordinate, in two ordinary renders: this
// scene, unlit and unfogged, carries each vertex's fog factor (computed here from its eye-plane
// or radial distance) as its grey colour, so a correct renderer interpolates the factor
// perspective-correctly as GL interpolates colours; foggedByInterpolatedFactor then blends the
// unfogged render with the fog colour by it, C' = f C + (1 - f) C_fog (eq. 3.27). Its
// background is white, a factor of 1, which leaves the unfogged background as it is: fog
// colours fragments only.
inline Scene fogFactorAsColour(Scene s) {
  const Fog fog = s.state.fog;
  s.state.lighting = false;
  s.state.background = {1.0, 1.0, 1.0};
  s.state.fog.mode = FogMode::None;
  for (Mesh& m : s.meshes) {
    m.colors.clear();
    for (const glm::dvec3& p : m.positionsEye) {
      const double c = fog.distance == FogDistance::Radial ? glm::length(p) : std::abs(p.z);
      const double f = fogFactorClosedForm(fog, c);
      m.colors.push_back({f, f, f, 1.0});
    }
    m.vertexColorDrivesMaterial = false;
  }
  return s;
}

inline Scene withoutFog(Scene s) {
  s.state.fog.mode = FogMode::None;
  return s;
}

inline Image foggedByInterpolatedFactor(const Image& unfogged, const Image& factor,
                                        const glm::dvec3& fogColor) {
  Image out = unfogged;
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      const double f = factor.at(x, y, 0);
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = float(f * unfogged.at(x, y, c) + (1.0 - f) * fogColor[c]);
    }
  return out;
}

// glReadPixels' bottom-first rows written top-first: row y of the result is row H - 1 - y.
inline Image rowsReversedByIndex(const Image& in) {
  Image out = in;
  for (int y = 0; y < in.height(); ++y)
    for (int x = 0; x < in.width(); ++x)
      for (int c = 0; c < in.channels(); ++c) out.at(x, y, c) = in.at(x, in.height() - 1 - y, c);
  return out;
}

// The sRGB encode of IEC 61966-2-1: 12.92 c below 0.0031308, else 1.055 c^(1/2.4) - 0.055.
inline double srgbEncodeClosedForm(double c) {
  return c < 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

inline Image srgbEncodedByClosedForm(const Image& in) {
  Image out = in;
  for (int y = 0; y < in.height(); ++y)
    for (int x = 0; x < in.width(); ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = float(srgbEncodeClosedForm(in.at(x, y, c)));
  return out;
}

}  // namespace shadelab::verify::independent
