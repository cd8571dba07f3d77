// The tracer's prepared lighting model (src/core/shading/prepared_lighting.h) and its batched
// kernel (tracer/shade_batch.h): with exact powers the prepared model is gl::shade bit for bit;
// integer exponents by squaring stay within the bound the header states; a batch gives each
// hit the scalar path's bits, whatever its size; and render() (batched) agrees with
// traceWindowSample (scalar) and with itself on any thread count.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "src/core/shading/lighting_model.h"
#include "src/core/shading/prepared_lighting.h"
#include "tests/support/scene_builders.h"
#include "tests/tracer/test_scenes.h"
#include "tracer/shade_batch.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

using V3 = glm::dvec3;

V3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(V3(g(rng), g(rng), g(rng)));
}

// Lights of every kind the model has: directional, point, attenuated point, spot, and a light
// whose specular colour is zero.
gl::LightingParams<double> randomParams(std::mt19937_64& rng, bool localViewer, bool phong) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  gl::LightingParams<double> p;
  p.globalAmbient = V3(u(rng), u(rng), u(rng)) * 0.3;
  p.localViewer = localViewer;
  p.phongSpecular = phong;
  for (int kind = 0; kind < 5; ++kind) {
    gl::LightParams<double> l;
    l.ambient = V3(u(rng), u(rng), u(rng)) * 0.2;
    l.diffuse = V3(u(rng), u(rng), u(rng));
    l.specular = kind == 4 ? V3(0.0) : V3(u(rng), u(rng), u(rng));
    if (kind == 0 || kind == 4) {
      const V3 d = randomUnit(rng);
      l.positionEye = glm::dvec4(d, 0.0);
      l.directionToLightEye = d;
    } else {
      l.positional = true;
      l.positionEye = glm::dvec4(randomUnit(rng) * 3.0 + V3(0, 0, -3), 1.0);
      if (kind >= 2) {
        l.k0 = 0.5 + u(rng);
        l.k1 = 0.1 * u(rng);
        l.k2 = 0.05 * u(rng);
      }
      if (kind == 3) {
        l.hasSpot = true;
        l.spotDirectionEye = glm::normalize(V3(0, 0, -3) - V3(l.positionEye));
        l.spotCosCutoff = std::cos(0.6);
        l.spotExponent = 7.0;
      }
    }
    p.lights.push_back(l);
  }
  return p;
}

gl::MaterialParams<double> randomMaterial(std::mt19937_64& rng, double shininess) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  gl::MaterialParams<double> m;
  m.ambient = V3(u(rng), u(rng), u(rng)) * 0.3;
  m.diffuse = V3(u(rng), u(rng), u(rng));
  m.specular = V3(u(rng), u(rng), u(rng));
  m.emission = V3(u(rng), u(rng), u(rng)) * 0.1;
  m.shininess = shininess;
  return m;
}

struct Point {
  V3 pEye, nEye;
};

std::vector<Point> randomPoints(std::mt19937_64& rng, std::size_t count) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < count; ++i) {
    const V3 n = randomUnit(rng);
    out.push_back({V3(0, 0, -3) + n, n});
  }
  return out;
}

bool sameBits(const V3& a, const V3& b) {
  return std::memcmp(&a, &b, sizeof(V3)) == 0;
}

constexpr double kShininesses[] = {0.0, 1.0, 2.5, 30.0, 128.0, 300.0};

// The prepared model under `mode` against the general one on random lights (four
// configurations), materials (every kShininesses) and points: check(got, expected, what).
template <typename Check>
void comparePreparedWithGeneral(unsigned seed, gl::PowerMode mode, Check check) {
  std::mt19937_64 rng(seed);
  for (int config = 0; config < 4; ++config) {
    const gl::LightingParams<double> params = randomParams(rng, config & 1, config & 2);
    const gl::PreparedLighting<double> prepared = gl::prepareLighting(params, gl::kAllFeatures, mode);
    for (double shininess : kShininesses) {
      const gl::MaterialParams<double> m = randomMaterial(rng, shininess);
      gl::PreparedMaterial<double> pm;
      gl::prepareMaterial(prepared, params, m, &pm);
      for (const Point& pt : randomPoints(rng, 200)) {
        const V3 expected = gl::evaluateUnclamped<gl::kAllFeatures>(params, m, pt.pEye, pt.nEye);
        const V3 got = gl::evaluatePrepared(prepared, pm, pt.pEye, pt.nEye);
        check(got, expected, "config " + std::to_string(config) + " shininess " + std::to_string(shininess));
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
}

TEST(PreparedLighting, ExactPowersGiveTheGeneralModelBitForBit) {
  comparePreparedWithGeneral(7, gl::PowerMode::Exact,
                             [](const V3& got, const V3& expected, const std::string& what) {
                               ASSERT_TRUE(sameBits(got, expected)) << what;
                             });
}

TEST(PreparedLighting, IntegerPowersStayWithinTheStatedBound) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double unit = std::ldexp(1.0, -53);
  for (int n = 1; n <= 128; ++n) {
    const auto power = gl::PreparedPower<double>::make(double(n), gl::PowerMode::IntegerSquaring);
    ASSERT_EQ(power.integer, n);
    for (int k = 0; k < 200; ++k) {
      const double x = u(rng);
      const double exact = std::pow(x, double(n));  // correctly rounded to within an ulp
      const double bound =
          (double(n - 1) * unit / (1.0 - double(n - 1) * unit) + 2.0 * unit) * exact + 1e-300;  // underflow
      ASSERT_LE(std::abs(power(x) - exact), bound) << "x " << x << " n " << n;
    }
  }
  EXPECT_EQ(gl::PreparedPower<double>::make(0.0, gl::PowerMode::IntegerSquaring)(0.0), 1.0);  // GL's 0^0
  EXPECT_TRUE(gl::PreparedPower<double>::make(129.0, gl::PowerMode::IntegerSquaring).general);
  EXPECT_TRUE(gl::PreparedPower<double>::make(2.5, gl::PowerMode::IntegerSquaring).general);
}

TEST(PreparedLighting, IntegerSquaringColoursAreWithinTheBoundOfTheGeneralModel) {
  comparePreparedWithGeneral(13, gl::PowerMode::IntegerSquaring,
                             [](const V3& got, const V3& expected, const std::string& what) {
                               // Five lights, each within 1.5e-14 relative of terms <= a few units.
                               for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], expected[c], 1e-13) << what;
                             });
}

TEST(ShadeBatch, EveryLaneHasTheScalarPathsBits) {
  std::mt19937_64 rng(17);
  const gl::FogKind fogKinds[] = {gl::FogKind::None, gl::FogKind::Linear, gl::FogKind::Exp, gl::FogKind::Exp2,
                                  gl::FogKind::DepthCue};
  for (int config = 0; config < 4; ++config) {
    const gl::LightingParams<double> params = randomParams(rng, config & 1, config & 2);
    const gl::PreparedLighting<double> prepared =
        gl::prepareLighting(params, gl::kAllFeatures, gl::PowerMode::IntegerSquaring);
    for (double shininess : kShininesses)
      for (gl::FogKind kind : fogKinds)
        for (std::size_t count : {std::size_t(1), std::size_t(7), kShadeBatchLanes, std::size_t(150)}) {
          gl::FogParams<double> fog;
          fog.kind = kind;
          fog.radial = count % 2 == 0;
          fog.color = V3(0.3, 0.5, 0.7);
          fog.start = 2.0;
          fog.end = 4.5;
          fog.density = 0.3;
          fog.nearDistance = 2.5;
          fog.farDistance = 3.5;
          fog.nearScale = 0.9;
          fog.farScale = 0.2;
          const gl::MaterialParams<double> m = randomMaterial(rng, shininess);
          gl::PreparedMaterial<double> pm;
          gl::prepareMaterial(prepared, params, m, &pm);
          const std::vector<Point> points = randomPoints(rng, count);
          std::vector<double> soa[9];
          for (std::vector<double>& v : soa) v.resize(count);
          for (std::size_t i = 0; i < count; ++i)
            for (int c = 0; c < 3; ++c) {
              soa[c][i] = points[i].pEye[c];
              soa[3 + c][i] = points[i].nEye[c];
            }
          ShadeBatchInput in{{soa[0].data(), soa[1].data(), soa[2].data()},
                             {soa[3].data(), soa[4].data(), soa[5].data()}};
          double* color[3] = {soa[6].data(), soa[7].data(), soa[8].data()};
          shadeBatch(prepared, pm, fog, count, in, color);
          for (std::size_t i = 0; i < count; ++i) {
            const V3 beforeFog = clamp01(gl::evaluatePrepared(prepared, pm, points[i].pEye, points[i].nEye));
            V3 expected = beforeFog;
            if (kind != gl::FogKind::None)
              expected = clamp01(
                  gl::applyFog(fog, beforeFog, gl::fogFactor(fog, gl::fogDistance(fog, points[i].pEye))));
            ASSERT_TRUE(sameBits(V3(color[0][i], color[1][i], color[2][i]), expected))
                << "config " << config << " shininess " << shininess << " lane " << i << " of " << count;
          }
        }
  }
}

// A scene the batched path takes: exact and tessellated spheres, two materials (one two-sided),
// point, attenuated spot and directional lights, local viewer, fog.
Scene batchedScene() {
  Scene s;
  s.camera.yfovRadians = 50.0 * kPi / 180.0;
  s.state.twoSide = true;
  s.state.localViewer = true;
  s.state.fog.mode = FogMode::Exp2;
  s.state.fog.density = 0.1;
  s.materials.push_back(makeMaterial({0.2, 0.1, 0.05}, {0.7, 0.5, 0.3}, {0.6, 0.6, 0.6}, 30.0));
  Material twoSided = makeMaterial({0.1, 0.2, 0.1}, {0.3, 0.8, 0.3}, {0.2, 0.2, 0.2}, 8.0);
  twoSided.doubleSided = true;
  twoSided.back.diffuse = glm::dvec4(0.8, 0.2, 0.2, 1.0);
  s.materials.push_back(twoSided);
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 12,
                                 .slices = 24,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(-0.8, 0, -4)),
                                 .exactSurface = true},
                                0));
  Mesh tess = sphereMesh({.radius = 0.8,
                          .stacks = 6,
                          .slices = 12,
                          .style = SphereStyle::OpenPoles,
                          .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.3, -4.5)),
                          .exactSurface = true},
                         1);
  tess.surface.reset();
  s.meshes.push_back(tess);
  s.meshes.push_back(quadMesh({.corner = {-3, -1.5, -6}, .u = {6, 0, 0}, .v = {0, 0, 3}}, 1));
  Light point;
  point.positionEye = glm::dvec4(1, 2, 0, 1);
  s.lights.push_back(point);
  Light spot;
  spot.positionEye = glm::dvec4(-1, 1, -1, 1);
  spot.attenuation = {1, 0.05, 0.01};
  spot.spotDirectionEye = glm::normalize(glm::dvec3(0.3, -1, -3));
  spot.spotCutoffDegrees = 40.0;
  spot.spotExponent = 3.0;
  s.lights.push_back(spot);
  Light dir;
  dir.positionEye = glm::dvec4(-1, 1, 1, 0);
  s.lights.push_back(dir);
  return s;
}

TEST(ShadeBatch, RenderAgreesWithTheScalarSampleAtEveryPixelCentre) {
  const Scene s = batchedScene();
  TraceOptions o;
  o.viewport = {24, 18};
  o.progress = false;
  const RenderOutput image = render(s, o);
  int hits = 0;
  for (int y = 0; y < o.viewport.height; ++y)
    for (int x = 0; x < o.viewport.width; ++x) {
      const int glRow = o.viewport.height - 1 - y;
      const SampleTruth t = traceWindowSample(s, o, x + 0.5, glRow + 0.5);
      hits += t.hit;
      const float* c = image.color.pixel(x, y);
      ASSERT_EQ(std::memcmp(c, &t.color, sizeof(float) * 3), 0) << "pixel " << x << "," << y;
    }
  EXPECT_GT(hits, 100);
}

TEST(ShadeBatch, BatchedRendersAreBitIdenticalOnAnyThreadCount) {
  const Scene s = batchedScene();
  TraceOptions o;
  o.viewport = {96, 64};
  o.spp = 4;
  o.progress = false;
  RenderOutput one, many;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = render(s, o);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 8);
    many = render(s, o);
  }
  ASSERT_EQ(one.color.data().size(), many.color.data().size());
  EXPECT_EQ(0, std::memcmp(one.color.data().data(), many.color.data().data(),
                           one.color.data().size() * sizeof(float)));
}

}  // namespace
}  // namespace shadelab::tracer
