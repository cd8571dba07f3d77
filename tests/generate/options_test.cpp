// The option vocabulary of `shadelab scene`: what parses, and that every mistake is an
// InputError naming the option and saying what to write.
#include <gtest/gtest.h>

#include "src/analysis/generate/options.h"
#include "src/core/util/error.h"

namespace shadelab {
namespace {

using generate::CommonArgs;

// "option: problem" of the InputError `f` throws, or "no error".
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_TRUE(e.file().empty());
    return e.where() + ": " + e.problem();
  }
  return "no error";
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(GenerateOptions, NumbersAndVectors) {
  EXPECT_EQ(generate::parseNumber(" 2.5", "--x"), 2.5);
  EXPECT_EQ(generate::parseVec3("1,-2,3e1", "--x", ""), glm::dvec3(1, -2, 30));
  EXPECT_EQ(generate::parseColor("1,0.5,0", "--c"), glm::dvec4(1, 0.5, 0, 1));
  EXPECT_EQ(generate::parseColor("1,0.5,0,0.25", "--c"), glm::dvec4(1, 0.5, 0, 0.25));
  EXPECT_EQ(generate::parseCells("3x7", "--cells"), glm::ivec2(3, 7));
  EXPECT_EQ(generate::parseNumberList("1,0,1,0", "--values"), (std::vector<double>{1, 0, 1, 0}));
  const auto v = generate::parseVertices("0,0;1,0;0,1;", "--vertices");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2], glm::dvec2(0, 1));

  EXPECT_TRUE(startsWith(errorOf([] { generate::parseNumber("nan", "--yfov"); }), "--yfov: "));
  EXPECT_TRUE(startsWith(errorOf([] { generate::parseNumber("1e999", "--yfov"); }), "--yfov: "));
  const std::string e = errorOf([] { generate::parseVec3("1,2", "--normal", "0,0,1"); });
  EXPECT_TRUE(startsWith(e, "--normal: ")) << e;
  EXPECT_NE(e.find("0,0,1"), std::string::npos) << "says what to write: " << e;
  EXPECT_TRUE(startsWith(errorOf([] { generate::parseColor("1,x,0", "--diffuse"); }), "--diffuse: "));
  EXPECT_TRUE(startsWith(errorOf([] { generate::parseCells("8x", "--cells"); }), "--cells: "));
  EXPECT_TRUE(startsWith(errorOf([] { generate::parseCells("0x3", "--cells"); }), "--cells: "));
  EXPECT_TRUE(startsWith(errorOf([] { generate::parseVertices("0,0;;1,1", "--vertices"); }), "--vertices: "));
  EXPECT_TRUE(startsWith(errorOf([] { generate::parsePattern("dots", "--pattern"); }), "--pattern: "));
}

TEST(GenerateOptions, Lights) {
  const generate::LightSpec d = generate::parseLight("directional:0,-1,0");
  EXPECT_EQ(d.type, LightType::Directional);
  EXPECT_EQ(d.direction, glm::dvec3(0, -1, 0));
  const generate::LightSpec p = generate::parseLight("point:1,2,3");
  EXPECT_EQ(p.type, LightType::Point);
  EXPECT_EQ(p.position, glm::dvec3(1, 2, 3));
  const generate::LightSpec s = generate::parseLight("spot:0,0,3:0,0,-1:25:4");
  EXPECT_EQ(s.type, LightType::Spot);
  EXPECT_EQ(s.position, glm::dvec3(0, 0, 3));
  EXPECT_EQ(s.direction, glm::dvec3(0, 0, -1));
  EXPECT_EQ(s.spotCutoffDegrees, 25.0);
  EXPECT_EQ(s.spotExponent, 4.0);

  for (const char* bad : {"sun:0,0,1", "point:1,2", "spot:0,0,3:0,0,-1:25", "spot:0,0,3:0,0,-1:120:1",
                          "spot:0,0,3:0,0,-1:30:-1", "directional:0,0,0", "directional"}) {
    const std::string e = errorOf([&] { generate::parseLight(bad); });
    EXPECT_TRUE(startsWith(e, "--light: ")) << bad << " -> " << e;
  }
  EXPECT_NE(errorOf([] { generate::parseLight("sun:0,0,1"); }).find("directional:"), std::string::npos);
}

TEST(GenerateOptions, Fog) {
  Fog f;
  generate::parseFog("linear:1:10", f);
  EXPECT_EQ(f.mode, FogMode::Linear);
  EXPECT_EQ(f.start, 1.0);
  EXPECT_EQ(f.end, 10.0);
  generate::parseFog("exp2:0.3", f);
  EXPECT_EQ(f.mode, FogMode::Exp2);
  EXPECT_EQ(f.density, 0.3);
  generate::parseFog("depthcue:1:5:1:0.25", f);
  EXPECT_EQ(f.mode, FogMode::DepthCue);
  EXPECT_EQ(f.nearDistance, 1.0);
  EXPECT_EQ(f.farDistance, 5.0);
  EXPECT_EQ(f.nearScale, 1.0);
  EXPECT_EQ(f.farScale, 0.25);
  for (const char* bad : {"linear:1", "exp:a", "fog", "depthcue:1:2:3"}) {
    const std::string e = errorOf([&] {
      Fog g;
      generate::parseFog(bad, g);
    });
    EXPECT_TRUE(startsWith(e, "--fog: ")) << bad << " -> " << e;
  }
}

TEST(GenerateOptions, CommonArgsBecomeOptions) {
  CommonArgs a;
  a.cameraPos = "0,1,5";
  a.lookAt = "0,0.5,0";
  a.yfov = "30";
  a.znear = "0.5";
  a.zfar = "100";
  a.lights = {"point:0,2,2", "spot:0,0,3:0,0,-1:20:8"};
  a.lightAttenuation = "1,0.1,0.01";
  a.lightAmbient = "0.1,0.1,0.1";
  a.diffuse = "1,0,0";
  a.specular = "0.5,0.5,0.5";
  a.shininess = "64";
  a.backDiffuse = "0,0,1";
  a.doubleSided = true;
  a.localViewer = a.twoSide = a.noNormalize = true;
  a.specularModel = "phong";
  a.fog = "exp:0.2";
  a.fogColor = "0.5,0.5,0.5";
  a.fogDistance = "radial";
  a.colorMaterial = "diffuse";
  a.colorMaterialFace = "front";
  a.provoking = "first";
  a.background = "0.1,0.1,0.1";
  a.globalAmbient = "0,0,0";
  const generate::CommonOptions o = generate::commonOptionsFrom(a);
  EXPECT_EQ(*o.camera.position, glm::dvec3(0, 1, 5));
  EXPECT_EQ(*o.camera.lookAt, glm::dvec3(0, 0.5, 0));
  EXPECT_EQ(o.camera.yfovDegrees, 30.0);
  EXPECT_EQ(*o.camera.znear, 0.5);
  EXPECT_EQ(*o.camera.zfar, 100.0);
  ASSERT_EQ(o.lights.lights.size(), 2u);
  EXPECT_EQ(*o.lights.attenuation, glm::dvec3(1, 0.1, 0.01));
  EXPECT_EQ(o.lights.ambient, glm::dvec4(0.1, 0.1, 0.1, 1));
  EXPECT_EQ(o.material.front.diffuse, glm::dvec4(1, 0, 0, 1));
  EXPECT_EQ(o.material.front.shininess, 64.0);
  EXPECT_EQ(*o.material.backDiffuse, glm::dvec4(0, 0, 1, 1));
  EXPECT_TRUE(o.material.doubleSided);
  EXPECT_TRUE(o.state.localViewer && o.state.twoSide && !o.state.normalize && o.state.lighting);
  EXPECT_EQ(o.state.specular, SpecularModel::Phong);
  EXPECT_EQ(o.state.fog.mode, FogMode::Exp);
  EXPECT_EQ(o.state.fog.color, glm::dvec3(0.5));
  EXPECT_EQ(o.state.fog.distance, FogDistance::Radial);
  EXPECT_TRUE(o.colorMaterialExplicit && o.state.colorMaterial.enabled);
  EXPECT_EQ(o.state.colorMaterial.mode, ColorMaterialMode::Diffuse);
  EXPECT_EQ(o.state.colorMaterial.face, Face::Front);
  EXPECT_EQ(o.state.provokingVertex, ProvokingVertex::First);
  EXPECT_EQ(o.state.lightModelAmbient, glm::dvec4(0, 0, 0, 1));

  CommonArgs none;
  none.lights = {"none"};
  none.noLighting = true;
  const generate::CommonOptions n = generate::commonOptionsFrom(none);
  EXPECT_TRUE(n.lights.none);
  EXPECT_FALSE(n.state.lighting);
}

TEST(GenerateOptions, CommonArgsMistakesNameTheOption) {
  const auto where = [](const CommonArgs& a) {
    const std::string e = errorOf([&] { generate::commonOptionsFrom(a); });
    return e.substr(0, e.find(':'));
  };
  CommonArgs a;
  a.ortho = "1";
  EXPECT_EQ(where(a), "--ortho");
  a = {};
  a.ortho = "1,1";
  a.yfov = "30";
  EXPECT_EQ(where(a), "--yfov");
  a = {};
  a.lights = {"none", "point:0,0,1"};
  EXPECT_EQ(where(a), "--light");
  a = {};
  a.specularModel = "cook-torrance";
  EXPECT_EQ(where(a), "--specular-model");
  a = {};
  a.fogColor = "1,1,1";
  EXPECT_EQ(where(a), "--fog-color");
  a = {};
  a.fog = "linear:1:2";
  a.fogDistance = "manhattan";
  EXPECT_EQ(where(a), "--fog-distance");
  a = {};
  a.colorMaterial = "shininess";
  EXPECT_EQ(where(a), "--color-material");
  a = {};
  a.colorMaterialFace = "front";
  EXPECT_EQ(where(a), "--color-material-face");
  a = {};
  a.provoking = "middle";
  EXPECT_EQ(where(a), "--provoking");
  a = {};
  a.shininess = "lots";
  EXPECT_EQ(where(a), "--shininess");
  a = {};
  a.background = "1,1";
  EXPECT_EQ(where(a), "--background");
}

TEST(GenerateOptions, TransformAndAreaLight) {
  EXPECT_EQ(generate::parseRotation("45", "--rotate"), glm::dvec3(0, 0, 45));
  EXPECT_EQ(generate::parseRotation("10,20,30", "--rotate"), glm::dvec3(10, 20, 30));
  EXPECT_EQ(generate::parseScale("0.5", "--scale"), glm::dvec3(0.5));
  EXPECT_EQ(generate::parseScale("1,2,3", "--scale"), glm::dvec3(1, 2, 3));
  const generate::AreaLightSpec a = generate::parseAreaLight("0,1,2:3,4");
  EXPECT_EQ(a.position, glm::dvec3(0, 1, 2));
  EXPECT_EQ(a.size, glm::dvec2(3, 4));
  EXPECT_EQ(a.emulation, glm::ivec2(2, 2));
  EXPECT_EQ(generate::parseAreaLight("0,1,2:3,4:2,8").emulation, glm::ivec2(2, 8));
  glm::dvec3 corners[4];
  generate::parseCorners("0,0,0;1,0,0;1,1,1;0,1,0", "--corners", corners);
  EXPECT_EQ(corners[2], glm::dvec3(1, 1, 1));

  CommonArgs args;
  args.translate = "1,2,3";
  args.rotate = "90";
  args.scale = "2,1,1";
  args.areaLights = {"0,0,3:1,1", "1,1,1:2,2:1,1"};
  const generate::CommonOptions o = generate::commonOptionsFrom(args);
  EXPECT_EQ(o.transform.translation, glm::dvec3(1, 2, 3));
  EXPECT_EQ(o.transform.rotationDegrees, glm::dvec3(0, 0, 90));
  EXPECT_EQ(o.transform.scale, glm::dvec3(2, 1, 1));
  ASSERT_EQ(o.areaLights.size(), 2u);
  EXPECT_EQ(o.areaLights[1].emulation, glm::ivec2(1, 1));

  for (const char* bad : {"1,2", "x", "1,2,3,4"})
    EXPECT_TRUE(startsWith(errorOf([&] { generate::parseRotation(bad, "--rotate"); }), "--rotate: ")) << bad;
  for (const char* bad : {"1,2", "big"})
    EXPECT_TRUE(startsWith(errorOf([&] { generate::parseScale(bad, "--scale"); }), "--scale: ")) << bad;
  for (const char* bad : {"0,0,1", "0,0,1:1", "0,0:1,1", "0,0,1:0,1", "0,0,1:1,-1", "0,0,1:1,1:0,1",
                          "0,0,1:1,1:4", "0,0,1:1,1:4,4:1", "0,0,1:1,1:5000,1", "0,0,1:1,1:2.5,2"}) {
    const std::string e = errorOf([&] { generate::parseAreaLight(bad); });
    EXPECT_TRUE(startsWith(e, "--area-light: ")) << bad << " -> " << e;
  }
  for (const char* bad : {"0,0,0;1,0,0;1,1,1", "0,0,0;1,0,0;1,1;0,1,0", "a"}) {
    const std::string e = errorOf([&] { generate::parseCorners(bad, "--corners", corners); });
    EXPECT_TRUE(startsWith(e, "--corners: ")) << bad << " -> " << e;
  }
  CommonArgs t;
  t.translate = "1,2";
  EXPECT_TRUE(startsWith(errorOf([&] { generate::commonOptionsFrom(t); }), "--translate: "));
}

TEST(GenerateOptions, NewKindRangesNameTheOption) {
  const auto where = [](auto&& make) {
    const std::string e = errorOf(make);
    return e.substr(0, e.find(':'));
  };
  generate::CylinderOptions cyl;
  cyl.segments = 2;
  EXPECT_EQ(where([&] { generate::makeCylinderScene(cyl, {}); }), "--segments");
  cyl = {};
  cyl.height = 0.0;
  EXPECT_EQ(where([&] { generate::makeCylinderScene(cyl, {}); }), "--height");
  cyl = {};
  cyl.radius = -1.0;
  EXPECT_EQ(where([&] { generate::makeCylinderScene(cyl, {}); }), "--radius");
  generate::TorusOptions tor;
  tor.minor = 1.0;
  EXPECT_EQ(where([&] { generate::makeTorusScene(tor, {}); }), "--minor");
  tor = {};
  tor.rings = 2;
  EXPECT_EQ(where([&] { generate::makeTorusScene(tor, {}); }), "--rings");
  tor = {};
  tor.major = 0.0;
  EXPECT_EQ(where([&] { generate::makeTorusScene(tor, {}); }), "--major");
  generate::BilinearOptions bil;
  for (glm::dvec3& c : bil.corners) c = glm::dvec3(1.0);
  EXPECT_EQ(where([&] { generate::makeBilinearScene(bil, {}); }), "--corners");
  bil = {};
  bil.corners[2] = bil.corners[1];  // two corners coincide: a degenerate corner
  EXPECT_EQ(where([&] { generate::makeBilinearScene(bil, {}); }), "--corners");
  bil = {};
  bil.cellsU = 0;
  EXPECT_EQ(where([&] { generate::makeBilinearScene(bil, {}); }), "--cells");
  generate::SubdivisionOptions sub;
  sub.size = 0.0;
  EXPECT_EQ(where([&] { generate::makeSubdivisionScene(sub, {}); }), "--size");
  generate::CommonOptions c;
  c.transform.scale = {1.0, 1.0, 0.0};
  EXPECT_EQ(where([&] { generate::makeGridScene({}, c); }), "--scale");
}

}  // namespace
}  // namespace shadelab
