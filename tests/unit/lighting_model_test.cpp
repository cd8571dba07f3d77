// The shared lighting model (shading/lighting_model.h) against values computed by hand from
// OpenGL 2.1 §2.14.1, in float and double, with every boundary the header promises.
#include "src/core/shading/lighting_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/scene/scene.h"
#include "src/core/shading/shading_context.h"
#include "src/core/shading/features.h"

namespace shadelab {
namespace {

template <typename T>
class LightingModel : public ::testing::Test {
 protected:
  // Tolerance per scalar type: a few ulps of the result's magnitude.
  static T tol() { return std::is_same_v<T, float> ? T(2e-6) : T(1e-14); }

  static gl::LightParams<T> directional(Vec3<T> toLight) {
    gl::LightParams<T> l;
    l.positionEye = Vec4<T>(toLight, T(0));
    l.directionToLightEye = glm::normalize(toLight);
    l.ambient = Vec3<T>(0);
    l.diffuse = Vec3<T>(1);
    l.specular = Vec3<T>(1);
    return l;
  }
  static gl::LightParams<T> point(Vec3<T> p) {
    gl::LightParams<T> l = directional(Vec3<T>(0, 0, 1));
    l.positionEye = Vec4<T>(p, T(1));
    l.positional = true;
    return l;
  }
  static gl::MaterialParams<T> material() {
    gl::MaterialParams<T> m;
    m.ambient = Vec3<T>(0.1, 0.2, 0.3);
    m.diffuse = Vec3<T>(0.5, 0.25, 0.125);
    m.specular = Vec3<T>(0.0);
    m.emission = Vec3<T>(0.0);
    m.shininess = T(0);
    return m;
  }
  static gl::LightingParams<T> params(std::initializer_list<gl::LightParams<T>> lights) {
    gl::LightingParams<T> p;
    p.globalAmbient = Vec3<T>(0);
    p.lights = lights;
    return p;
  }
  void expectNear(const Vec3<T>& a, const Vec3<T>& b) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol()) << "component " << i;
  }
};
using ScalarTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(LightingModel, ScalarTypes);

constexpr std::uint32_t kAll = gl::kAllFeatures;

TYPED_TEST(LightingModel, EmissionPlusGlobalAmbient) {
  using T = TypeParam;
  auto m = this->material();
  m.emission = Vec3<T>(0.05, 0.0, 0.1);
  auto p = this->params({});
  p.globalAmbient = Vec3<T>(0.2, 0.4, 0.5);
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0, 0, -5), Vec3<T>(0, 0, 1));
  this->expectNear(c, Vec3<T>(0.05 + 0.1 * 0.2, 0.2 * 0.4, 0.1 + 0.3 * 0.5));
}

TYPED_TEST(LightingModel, LambertDiffuseIsCosine) {
  using T = TypeParam;
  const T angle = T(0.6);
  auto p = this->params({this->directional(Vec3<T>(std::sin(angle), 0, std::cos(angle)))});
  const auto m = this->material();
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0, 0, -3), Vec3<T>(0, 0, 1));
  this->expectNear(c, m.diffuse * std::cos(angle));
}

TYPED_TEST(LightingModel, LightBehindSurfaceGivesNoDiffuseNoSpecular) {
  using T = TypeParam;
  auto p = this->params({this->directional(Vec3<T>(0, 0, -1))});
  auto m = this->material();
  m.specular = Vec3<T>(1);
  const auto terms =
      gl::evaluateLight<kAll>(p.lights[0], m, p, Vec3<T>(0), Vec3<T>(0, 0, 1), Vec3<T>(0, 0, 1));
  EXPECT_EQ(terms.nDotL, T(0));
  EXPECT_EQ(terms.specularFactor, T(0));  // f_i = 0 gates the specular term
  this->expectNear(terms.contribution(), Vec3<T>(0));
}

TYPED_TEST(LightingModel, GrazingLightNDotLZeroGatesSpecularEvenWithShininessZero) {
  using T = TypeParam;
  // n . l = 0 exactly: (n.h)^0 would be 1, but f_i = 0 removes it.
  auto p = this->params({this->directional(Vec3<T>(1, 0, 0))});
  auto m = this->material();
  m.specular = Vec3<T>(1);
  m.shininess = T(0);
  const auto t = gl::evaluateLight<kAll>(p.lights[0], m, p, Vec3<T>(0), Vec3<T>(0, 0, 1), Vec3<T>(0, 0, 1));
  EXPECT_EQ(t.nDotL, T(0));
  EXPECT_EQ(t.specularFactor, T(0));
}

TYPED_TEST(LightingModel, ShininessZeroGivesFullSpecularWhereLit) {
  using T = TypeParam;
  // 0^0 = 1 and x^0 = 1: with s = 0 the specular term is s_m s_l wherever n . l > 0.
  auto p = this->params({this->directional(Vec3<T>(1, 0, 0.01))});
  auto m = this->material();
  m.diffuse = Vec3<T>(0);
  m.ambient = Vec3<T>(0);
  m.specular = Vec3<T>(0.25, 0.5, 1.0);
  m.shininess = T(0);
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0), Vec3<T>(0, 0, 1));
  this->expectNear(c, Vec3<T>(0.25, 0.5, 1.0));
}

TYPED_TEST(LightingModel, BlinnHalfVectorInfiniteViewer) {
  using T = TypeParam;
  const T a = T(0.4);
  auto p = this->params({this->directional(Vec3<T>(std::sin(a), 0, std::cos(a)))});
  auto m = this->material();
  m.diffuse = Vec3<T>(0);
  m.ambient = Vec3<T>(0);
  m.specular = Vec3<T>(1);
  m.shininess = T(10);
  // h bisects l and (0, 0, 1): its angle to n = (0, 0, 1) is a/2.
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(5, 5, -5), Vec3<T>(0, 0, 1));
  const T expected = std::pow(std::cos(a / 2), T(10));
  this->expectNear(c, Vec3<T>(expected));
}

TYPED_TEST(LightingModel, PhongReflectionVector) {
  using T = TypeParam;
  const T a = T(0.3);
  auto p = this->params({this->directional(Vec3<T>(std::sin(a), 0, std::cos(a)))});
  p.phongSpecular = true;
  auto m = this->material();
  m.diffuse = Vec3<T>(0);
  m.ambient = Vec3<T>(0);
  m.specular = Vec3<T>(1);
  m.shininess = T(7);
  // r is l mirrored about n: angle 2a from v = (0, 0, 1)... r makes angle a on the other side,
  // so r . v = cos(a).
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0, 0, -1), Vec3<T>(0, 0, 1));
  this->expectNear(c, Vec3<T>(std::pow(std::cos(a), T(7))));
}

TYPED_TEST(LightingModel, LocalViewerUsesDirectionToEye) {
  using T = TypeParam;
  // Point at (1, 0, -1): VP_e = (-1, 0, 1)/sqrt2. Light straight above the normal.
  auto p = this->params({this->directional(Vec3<T>(0, 0, 1))});
  p.localViewer = true;
  auto m = this->material();
  m.diffuse = Vec3<T>(0);
  m.ambient = Vec3<T>(0);
  m.specular = Vec3<T>(1);
  m.shininess = T(4);
  const Vec3<T> pEye(1, 0, -1);
  const Vec3<T> h = glm::normalize(Vec3<T>(0, 0, 1) + glm::normalize(-pEye));
  const T expected = std::pow(h.z, T(4));
  this->expectNear(gl::shade<kAll>(p, m, pEye, Vec3<T>(0, 0, 1)), Vec3<T>(expected));
  p.localViewer = false;  // infinite viewer: h = n, full highlight
  this->expectNear(gl::shade<kAll>(p, m, pEye, Vec3<T>(0, 0, 1)), Vec3<T>(1));
}

TYPED_TEST(LightingModel, AttenuationScalesAmbientToo) {
  using T = TypeParam;
  auto l = this->point(Vec3<T>(0, 0, 2));
  l.ambient = Vec3<T>(1);
  l.k0 = T(0.5);
  l.k1 = T(0.25);
  l.k2 = T(0.125);
  auto p = this->params({l});
  const auto m = this->material();
  // Point at origin, d = 2: att = 1 / (0.5 + 0.5 + 0.5).
  const T att = T(1) / T(1.5);
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0), Vec3<T>(0, 0, 1));
  this->expectNear(c, att * (m.ambient + m.diffuse));
  const auto t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(0), Vec3<T>(0, 0, 1), Vec3<T>(0, 0, 1));
  EXPECT_NEAR(t.distance, T(2), this->tol());
  EXPECT_NEAR(t.attenuation, att, this->tol());
}

TYPED_TEST(LightingModel, DirectionalLightsAreNotAttenuated) {
  using T = TypeParam;
  auto l = this->directional(Vec3<T>(0, 0, 1));
  l.k0 = T(4);  // ignored for w = 0
  auto p = this->params({l});
  const auto m = this->material();
  this->expectNear(gl::shade<kAll>(p, m, Vec3<T>(0, 0, -100), Vec3<T>(0, 0, 1)), m.diffuse);
}

TYPED_TEST(LightingModel, SpotWarnExponentAndCutoffBoundary) {
  using T = TypeParam;
  // A spot at the origin pointing down -Z; surface points on the plane z = -1 facing +Z.
  auto l = this->point(Vec3<T>(0));
  l.hasSpot = true;
  l.spotDirectionEye = Vec3<T>(0, 0, -1);
  l.spotExponent = T(3);
  l.spotCosCutoff = cosDegrees(T(45));
  auto p = this->params({l});
  const auto m = this->material();
  const Vec3<T> n(0, 0, 1);
  // Inside at 30 degrees: spot = cos(30)^3.
  const T x30 = std::tan(T(M_PI / 6));
  auto t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(x30, 0, -1), n, Vec3<T>(0, 0, 1));
  EXPECT_NEAR(t.spot, std::pow(std::cos(T(M_PI / 6)), T(3)), 4 * this->tol());
  // Outside at 50 degrees: 0.
  t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(std::tan(T(50 * M_PI / 180)), 0, -1), n, Vec3<T>(0, 0, 1));
  EXPECT_EQ(t.spot, T(0));
  // Exactly on a 90-degree cone (the plane z = 0): `>=` lights it, spot = 0^0... exponent 0.
  l.spotCosCutoff = cosDegrees(T(90));
  l.spotExponent = T(0);
  t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(1, 0, 0), Vec3<T>(-1, 0, 0), Vec3<T>(0, 0, 1));
  EXPECT_EQ(t.spot, T(1));
  // Exactly at the cutoff for an exactly representable cone: cutoff 0 is the axis itself.
  l.spotCosCutoff = cosDegrees(T(0));
  t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(0, 0, -2), n, Vec3<T>(0, 0, 1));
  EXPECT_EQ(t.spot, T(1));
  t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(1e-3, 0, -2), n, Vec3<T>(0, 0, 1));
  EXPECT_EQ(t.spot, T(0));
}

TYPED_TEST(LightingModel, LightExactlyOnTheSurfaceIsFiniteAndHasOnlyAmbient) {
  using T = TypeParam;
  auto l = this->point(Vec3<T>(1, 2, -3));
  l.ambient = Vec3<T>(0.5);
  l.k0 = T(0);
  l.k1 = T(0);
  l.k2 = T(1);  // inverse square: 1/0 at d = 0
  auto p = this->params({l});
  auto m = this->material();
  m.specular = Vec3<T>(1);
  const auto t = gl::evaluateLight<kAll>(l, m, p, Vec3<T>(1, 2, -3), Vec3<T>(0, 0, 1), Vec3<T>(0, 0, 1));
  EXPECT_EQ(t.distance, T(0));
  EXPECT_EQ(t.nDotL, T(0));
  EXPECT_EQ(t.specularFactor, T(0));
  EXPECT_TRUE(std::isfinite(t.attenuation));
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(1, 2, -3), Vec3<T>(0, 0, 1));
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(c[i]));
    EXPECT_EQ(c[i], T(1));  // huge ambient clamps to 1
  }
}

TYPED_TEST(LightingModel, ZeroNormalLightsOnlyAmbientAndEmission) {
  using T = TypeParam;
  auto p = this->params({this->directional(Vec3<T>(0, 0, 1))});
  p.globalAmbient = Vec3<T>(0.5);
  auto m = this->material();
  m.specular = Vec3<T>(1);
  m.emission = Vec3<T>(0.01);
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0, 0, -1), normalizeOrZero(Vec3<T>(0)));
  this->expectNear(c, m.emission + T(0.5) * m.ambient);
}

TYPED_TEST(LightingModel, ExtremeShininessStaysFinite) {
  using T = TypeParam;
  auto p = this->params({this->directional(Vec3<T>(0.001, 0, 1))});
  auto m = this->material();
  m.diffuse = Vec3<T>(0);
  m.ambient = Vec3<T>(0);
  m.specular = Vec3<T>(1);
  m.shininess = T(1e6);
  const Vec3<T> on = gl::shade<kAll>(p, m, Vec3<T>(0), Vec3<T>(0, 0, 1));
  EXPECT_TRUE(std::isfinite(on.x));
  // (n.h)^1e6 with h 0.0005 rad off n: cos^1e6 = exp(-1e6 * 1.25e-7) ~ 0.8825.
  const T bound = std::is_same_v<T, float> ? T(2e-2) : T(1e-9);
  EXPECT_NEAR(on.x, std::pow(std::cos(std::atan(T(0.001)) / 2), T(1e6)), bound);
  const Vec3<T> off = gl::shade<kAll>(p, m, Vec3<T>(0), glm::normalize(Vec3<T>(0.1, 0, 1)));
  EXPECT_EQ(off.x, T(0));  // underflows to exactly 0, not NaN
}

TYPED_TEST(LightingModel, ClampAfterSummingLights) {
  using T = TypeParam;
  auto p = this->params({this->directional(Vec3<T>(0, 0, 1)), this->directional(Vec3<T>(0, 0, 1))});
  auto m = this->material();
  m.diffuse = Vec3<T>(0.75);
  const Vec3<T> c = gl::shade<kAll>(p, m, Vec3<T>(0), Vec3<T>(0, 0, 1));
  this->expectNear(c, Vec3<T>(1));  // 1.5 clamps
  const Vec3<T> u = gl::evaluateUnclamped<kAll>(p, m, Vec3<T>(0), Vec3<T>(0, 0, 1));
  this->expectNear(u, Vec3<T>(1.5));
}

TYPED_TEST(LightingModel, FogModesAndDistances) {
  using T = TypeParam;
  gl::FogParams<T> fog;
  fog.color = Vec3<T>(1, 0, 0);
  const Vec3<T> pEye(3, 0, -4);
  EXPECT_NEAR(gl::fogDistance(fog, pEye), T(4), this->tol());
  fog.radial = true;
  EXPECT_NEAR(gl::fogDistance(fog, pEye), T(5), this->tol());

  fog.kind = gl::FogKind::Linear;
  fog.start = T(2);
  fog.end = T(10);
  EXPECT_NEAR(gl::fogFactor(fog, T(4)), T(0.75), this->tol());
  EXPECT_EQ(gl::fogFactor(fog, T(12)), T(0));  // clamped
  EXPECT_EQ(gl::fogFactor(fog, T(1)), T(1));
  fog.kind = gl::FogKind::Exp;
  fog.density = T(0.5);
  EXPECT_NEAR(gl::fogFactor(fog, T(4)), std::exp(T(-2)), this->tol());
  fog.kind = gl::FogKind::Exp2;
  EXPECT_NEAR(gl::fogFactor(fog, T(4)), std::exp(T(-4)), this->tol());
  fog.kind = gl::FogKind::DepthCue;
  fog.nearDistance = T(2);
  fog.farDistance = T(6);
  fog.nearScale = T(1);
  fog.farScale = T(0.2);
  EXPECT_EQ(gl::fogFactor(fog, T(1)), T(1));
  EXPECT_NEAR(gl::fogFactor(fog, T(4)), T(0.6), this->tol());
  EXPECT_NEAR(gl::fogFactor(fog, T(9)), T(0.2), this->tol());
  // C' = f C + (1 - f) fogColor.
  this->expectNear(gl::applyFog(fog, Vec3<T>(0, 1, 0), T(0.25)), Vec3<T>(0.75, 0.25, 0));
}

// Specialised evaluations skip work but must give bit-identical results to the general one.
TYPED_TEST(LightingModel, SpecialisationsAgreeBitForBitWithTheGeneralModel) {
  using T = TypeParam;
  auto dir = this->directional(Vec3<T>(0.3, 0.4, 0.8));
  auto m = this->material();
  const Vec3<T> pEye(0.2, -0.1, -3), n = glm::normalize(Vec3<T>(0.1, 0.2, 1));
  auto p = this->params({dir});
  FeatureMask diffuseOnly;  // directional, no specular: the minimal variant
  const auto fMin = gl::selectShade<T>(diffuseOnly.bits);
  EXPECT_NE(fMin, (&gl::shade<kAll, T>));
  EXPECT_EQ(fMin(p, m, pEye, n), (gl::shade<kAll>(p, m, pEye, n)));

  auto spot = this->point(Vec3<T>(1, 1, 1));
  spot.hasSpot = true;
  spot.spotCosCutoff = cosDegrees(T(60));
  spot.spotExponent = T(2);
  spot.spotDirectionEye = glm::normalize(Vec3<T>(-0.1, -0.3, -1));
  spot.k2 = T(0.1);
  m.specular = Vec3<T>(0.7);
  m.shininess = T(20);
  p = this->params({dir, spot});
  p.localViewer = true;
  FeatureMask full;
  full.bits = gl::kModelBits & ~kFeaturePhongSpecular;
  EXPECT_EQ(gl::selectShade<T>(full.bits)(p, m, pEye, n), (gl::shade<kAll>(p, m, pEye, n)));
}

// The glue that turns a Scene into model parameters.
TEST(ShadingContext, ColorMaterialReplacesTheNamedColoursOnTheNamedFaces) {
  Scene scene;
  Material mat;
  mat.hasExtension = true;
  mat.front.diffuse = {0.1, 0.1, 0.1, 1};
  mat.back.diffuse = {0.2, 0.2, 0.2, 1};
  scene.materials.push_back(mat);
  Mesh mesh;
  mesh.material = 0;
  mesh.colors = {{1, 0, 0, 1}};
  const glm::dvec4 vc(1, 0.5, 0.25, 1);

  // Extension material without colorMaterial ignores the vertex colour.
  auto m = resolveMaterial<double>(scene, mesh, Face::Front, vc);
  EXPECT_EQ(m.diffuse, glm::dvec3(0.1));

  scene.state.colorMaterial = {true, Face::Back, ColorMaterialMode::Diffuse};
  EXPECT_EQ(resolveMaterial<double>(scene, mesh, Face::Front, vc).diffuse, glm::dvec3(0.1));
  EXPECT_EQ(resolveMaterial<double>(scene, mesh, Face::Back, vc).diffuse, glm::dvec3(vc));

  scene.state.colorMaterial = {true, Face::FrontAndBack, ColorMaterialMode::Emission};
  m = resolveMaterial<double>(scene, mesh, Face::Front, vc);
  EXPECT_EQ(m.emission, glm::dvec3(vc));
  EXPECT_EQ(m.diffuse, glm::dvec3(0.1));

  // The plain-glTF rule: vertex colour drives ambient and diffuse.
  scene.state.colorMaterial = {};
  mesh.vertexColorDrivesMaterial = true;
  m = resolveMaterial<double>(scene, mesh, Face::Front, vc);
  EXPECT_EQ(m.ambient, glm::dvec3(vc));
  EXPECT_EQ(m.diffuse, glm::dvec3(vc));
}

TEST(ShadingContext, TwoSidedLightingPicksTheBackFaceOnlyWhenEnabled) {
  SceneState s;
  EXPECT_EQ(lightingFace(s, false), Face::Front);
  s.twoSide = true;
  EXPECT_EQ(lightingFace(s, false), Face::Back);
  EXPECT_EQ(lightingFace(s, true), Face::Front);
}

TEST(ShadingContext, GlDefaultMaterialWhenThePrimitiveHasNone) {
  Scene scene;
  Mesh mesh;
  const auto m = resolveMaterial<double>(scene, mesh, Face::Front, glm::dvec4(1));
  EXPECT_EQ(m.ambient, glm::dvec3(0.2));
  EXPECT_EQ(m.diffuse, glm::dvec3(0.8));
  EXPECT_EQ(m.specular, glm::dvec3(0.0));
  EXPECT_EQ(m.shininess, 0.0);
}

TEST(ShadingContext, AreaLightEmulationWeightsAndPositions) {
  AreaLight a;
  a.centerEye = {0, 0, -2};
  a.uEye = {2, 0, 0};
  a.vEye = {0, 1, 0};
  a.emulationM = 2;
  a.emulationN = 1;
  a.pointLight.diffuse = {1, 1, 1, 1};
  const auto lights = a.emulation();
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0].positionEye, glm::dvec4(-0.5, 0, -2, 1));
  EXPECT_EQ(lights[1].positionEye, glm::dvec4(0.5, 0, -2, 1));
  EXPECT_EQ(lights[0].diffuse, glm::dvec4(0.5, 0.5, 0.5, 1));
}

TEST(FeatureMask, DiffuseDirectionalSceneNeedsNoExpensiveTerms) {
  Scene scene;
  Light l;
  l.type = LightType::Directional;
  l.positionEye = {0, 0, 1, 0};
  l.specular = {1, 1, 1, 1};
  scene.lights.push_back(l);
  scene.meshes.push_back(Mesh{});  // GL default material: no specular
  EXPECT_FALSE(featuresOf(scene).has(kFeatureSpecular));
  EXPECT_FALSE(featuresOf(scene).has(kFeatureAttenuation));
  EXPECT_FALSE(featuresOf(scene).has(kFeatureSpot));
  EXPECT_FALSE(featuresOf(scene).has(kFeaturePositional));
  EXPECT_FALSE(featuresOf(scene).has(kFeatureFog));
  EXPECT_TRUE(featuresOf(scene).has(kFeatureLighting));

  Light spot;
  spot.positionEye = {0, 1, 0, 1};
  spot.spotCutoffDegrees = 30;
  spot.attenuation = {0, 0, 1};
  scene.lights.push_back(spot);
  Material shiny;
  shiny.front.specular = {1, 1, 1, 1};
  scene.materials.push_back(shiny);
  scene.meshes[0].material = 0;
  EXPECT_TRUE(featuresOf(scene).has(kFeatureSpecular));
  EXPECT_TRUE(featuresOf(scene).has(kFeatureAttenuation));
  EXPECT_TRUE(featuresOf(scene).has(kFeatureSpot));
  EXPECT_TRUE(featuresOf(scene).has(kFeaturePositional));
}

}  // namespace
}  // namespace shadelab
