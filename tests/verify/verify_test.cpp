// shadelab verify against the rasterizer's own images: a correct image (any evaluation, any
// thread count) verifies with zero violating pixels, and each mistake of the catalogue, made
// here independently (a rasterizer switch, a scene-state change, a reloaded file, an image
// operation), is refused and diagnosed as itself. Mesa's images are in tests/oracle
// (verify_mesa_test.cpp). Scenes: the gallery (scenes/), small sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/verify/verify.h"
#include "src/core/scene/gltf_loader.h"

namespace shadelab::verify {
namespace {

constexpr int kSize = 128;

// A gallery scene by name, or a file by its absolute path.
std::string galleryScene(const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  return std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + name + ".gltf";
}

// The gallery's fog scenes are tessellated finely enough that interpolating the factor stays
// within a step: a coarse floor in dense exp2 fog shows the mistake (tests/data/verify/
// fog-coarse.gltf: `shadelab scene receding --cells 2x4 --fog exp2:0.15 --fog-color 0.5,0.5,0.5`).
std::string coarseFogScene() {
  return std::string(SHADELAB_TEST_DATA) + "/verify/fog-coarse.gltf";
}

Scene load(const std::string& name, const std::function<void(SceneState&)>& adjust = {}) {
  LoadOptions o;
  o.viewport = {kSize, kSize};
  o.adjustState = adjust;
  return loadScene(galleryScene(name), o);
}

SceneReloader reloaderFor(const std::string& name) {
  return [name](const std::function<void(SceneState&)>& adjust) { return load(name, adjust); };
}

VerifyOptions optionsFor(render::Method method) {
  VerifyOptions o;
  o.envelope.method = method;
  o.envelope.viewport = {kSize, kSize};
  return o;
}

Image renderWith(const Scene& scene, render::Method method,
                 const std::function<void(render::Request&)>& change = {}) {
  render::Request r;
  r.method = method;
  r.viewport = {kSize, kSize};
  r.progress = false;
  if (change) change(r);
  return render::render(scene, r).color;
}

TEST(VerifyOwnImages, TheRasterizersDefaultImagesAreConformant) {
  const std::vector<std::string> scenes{"light-point",          "light-spot",           "term-specular-low",
                                        "perspective-receding", "silhouette-sphere-12", "fog-exp",
                                        "two-side-on",          "viewer-local",         "scaled-no-normalize",
                                        "orientation-quad-45",  "tvertex-patch-lit",    "strip-normals",
                                        "color-material",       "unlit-vertex-colours"};
  for (const std::string& name : scenes)
    for (render::Method m : {render::Method::Flat, render::Method::Gouraud, render::Method::Phong}) {
      const Scene scene = load(name);
      const Image image = renderWith(scene, m);  // incremental float evaluation, 8 subpixel bits
      const VerifyResult r = verifyImage(scene, reloaderFor(name), optionsFor(m), image);
      EXPECT_EQ(r.verdict.violating, 0) << name << " " << render::methodName(m) << "\n"
                                        << describe(r, optionsFor(m));
      EXPECT_EQ(r.verdict.outcome, Outcome::Conformant);
      EXPECT_FALSE(r.diagnosis.has_value());
    }
}

TEST(VerifyOwnImages, OtherThreadCountsSamplesAndTheOtherFillRuleAreConformant) {
  const Scene scene = load("silhouette-sphere-6");
  const Image one = renderWith(scene, render::Method::Gouraud, [](render::Request& r) { r.threads = 1; });
  EXPECT_EQ(verifyImage(scene, {}, optionsFor(render::Method::Gouraud), one).verdict.violating, 0);
  // GL 2.1 §3.5.1 leaves the owner of a shared edge to the implementation.
  const Image mirrored = renderWith(scene, render::Method::Flat, [](render::Request& r) {
    r.raster.ownership = render::EdgeOwnership::RightTop;
  });
  EXPECT_EQ(verifyImage(scene, {}, optionsFor(render::Method::Flat), mirrored).verdict.violating, 0);
  VerifyOptions four = optionsFor(render::Method::Gouraud);
  four.envelope.spp = 4;
  const Image multi = renderWith(scene, render::Method::Gouraud, [](render::Request& r) { r.spp = 4; });
  EXPECT_EQ(verifyImage(scene, {}, four, multi).verdict.violating, 0);
}

TEST(VerifyOwnImages, TheVerdictIsTheSameOnAnyThreadCount) {
  const Scene scene = load("silhouette-sphere-12");
  const Image wrong = renderWith(scene, render::Method::Gouraud, [](render::Request& r) {
    r.raster.interpolation = render::Interpolation::Screen;
  });
  VerifyOptions one = optionsFor(render::Method::Gouraud), two = one;
  one.envelope.threads = 1;
  two.envelope.threads = 2;
  const VerifyResult a = verifyImage(scene, {}, one, wrong), b = verifyImage(scene, {}, two, wrong);
  EXPECT_GT(a.verdict.violating, 0);
  EXPECT_EQ(a.envelope.lowCodes, b.envelope.lowCodes);
  EXPECT_EQ(a.envelope.highCodes, b.envelope.highCodes);
  EXPECT_EQ(a.verdict.excess, b.verdict.excess);
  ASSERT_TRUE(a.diagnosis && b.diagnosis);
  for (std::size_t i = 0; i < a.diagnosis->ranked.size(); ++i)
    EXPECT_EQ(a.diagnosis->ranked[i].explained, b.diagnosis->ranked[i].explained);
}

struct Mistake {
  std::string expected;  // catalogue id
  std::string scene;
  render::Method method;  // the method the image claims
  std::function<Image()> image;
};

std::vector<Mistake> mistakes() {
  using render::Method;
  auto stateChanged = [](const std::string& name, Method m, std::function<void(SceneState&)> f) {
    return [=] {
      Scene s = load(name);
      f(s.state);
      return renderWith(s, m);
    };
  };
  return {
      {"screen-space-interpolation", "perspective-receding", Method::Gouraud,
       [] {
         return renderWith(load("perspective-receding"), Method::Gouraud, [](render::Request& r) {
           r.raster.interpolation = render::Interpolation::Screen;
         });
       }},
      {"flat-vs-smooth", "term-diffuse", Method::Gouraud,
       [] { return renderWith(load("term-diffuse"), Method::Flat); }},
      {"per-fragment-lighting", "term-specular-low", Method::Gouraud,
       [] { return renderWith(load("term-specular-low"), Method::Phong); }},
      {"viewer", "viewer-local", Method::Gouraud,
       stateChanged("viewer-local", Method::Gouraud, [](SceneState& s) { s.localViewer = false; })},
      {"two-sided", "two-side-on", Method::Gouraud,
       stateChanged("two-side-on", Method::Gouraud, [](SceneState& s) { s.twoSide = false; })},
      {"specular-model", "term-specular-low", Method::Gouraud,
       stateChanged("term-specular-low", Method::Gouraud,
                    [](SceneState& s) { s.specular = SpecularModel::Phong; })},
      {"fog-factor", coarseFogScene(), Method::Gouraud,
       [] {
         return renderWith(load(coarseFogScene()), Method::Gouraud, [](render::Request& r) {
           r.raster.fogInterpolation = render::FogInterpolation::Factor;
         });
       }},
      {"fog-distance", coarseFogScene(), Method::Gouraud,
       stateChanged(coarseFogScene(), Method::Gouraud,
                    [](SceneState& s) { s.fog.distance = FogDistance::Radial; })},
      {"flipped-rows", "light-point", Method::Gouraud,
       [] {
         Image i = renderWith(load("light-point"), Method::Gouraud);
         compare::flipRows(i);
         return i;
       }},
      {"srgb-encoded", "term-diffuse", Method::Gouraud,
       [] {
         Image i = renderWith(load("term-diffuse"), Method::Gouraud);
         compare::encodeSrgb(i);
         return i;
       }},
      {"provoking-vertex", "light-point", Method::Flat,
       [] {
         return renderWith(
             load("light-point", [](SceneState& s) { s.provokingVertex = ProvokingVertex::First; }),
             Method::Flat);
       }},
      {"normalize", "scaled-normalize", Method::Gouraud,
       [] {
         return renderWith(load("scaled-normalize", [](SceneState& s) { s.normalize = false; }),
                           Method::Gouraud);
       }},
      {"other-triangulation", "silhouette-sphere-12", Method::Gouraud,
       [] {
         // The sphere's quads between rings are triangle pairs (a, b, c), (a, c, d): drawn
         // across the other diagonal, (b, c, d), (b, d, a) (the pole fans stay).
         Scene s = load("silhouette-sphere-12");
         std::size_t flipped = 0;
         for (Mesh& m : s.meshes)
           for (std::size_t k = 0; k + 1 < m.triangles.size(); k += 2) {
             const Triangle t0 = m.triangles[k], t1 = m.triangles[k + 1];
             if (t0.v[0] != t1.v[0] || t0.v[2] != t1.v[1]) continue;
             const std::uint32_t a = t0.v[0], b = t0.v[1], c = t0.v[2], d = t1.v[2];
             m.triangles[k] = Triangle{{b, c, d}, 2};
             m.triangles[k + 1] = Triangle{{b, d, a}, 2};
             ++flipped;
           }
         EXPECT_GT(flipped, 40u);
         return renderWith(s, Method::Gouraud);
       }},
  };
}

TEST(VerifyCatalogue, EveryMistakeIsRefusedAndDiagnosedAsItself) {
  std::set<std::string> covered;
  for (const Mistake& m : mistakes()) {
    const Scene scene = load(m.scene);
    const VerifyOptions options = optionsFor(m.method);
    const VerifyResult r = verifyImage(scene, reloaderFor(m.scene), options, m.image());
    SCOPED_TRACE(m.expected + " on " + m.scene + "\n" + describe(r, options));
    EXPECT_EQ(r.verdict.outcome, Outcome::NotConformant);
    ASSERT_TRUE(r.diagnosis.has_value());
    const std::vector<Explanation>& ranked = r.diagnosis->ranked;
    ASSERT_FALSE(ranked.empty());
    EXPECT_EQ(ranked.front().status, EntryStatus::Ranked);
    // The expected entry explains the most violating pixels (ties allowed), and most of them.
    const auto it = std::find_if(ranked.begin(), ranked.end(),
                                 [&](const Explanation& e) { return e.entry.id == m.expected; });
    ASSERT_NE(it, ranked.end());
    EXPECT_EQ(it->fraction, ranked.front().fraction);
    EXPECT_GE(it->fraction, 0.8);
    covered.insert(m.expected);
  }
  // Every catalogue entry but the conformant fill rule has its mistake here.
  for (const std::string& id : catalogueIds())
    if (id != "edge-ownership") {
      EXPECT_TRUE(covered.count(id)) << id;
    }
}

TEST(VerifyCatalogue, EntriesThatCannotDifferAreNotRendered) {
  const Scene scene = load("light-point");  // no fog, Gouraud
  const VerifyOptions options = optionsFor(render::Method::Gouraud);
  Image wrong = renderWith(scene, render::Method::Flat);
  const VerifyResult r = verifyImage(scene, {}, options, wrong);
  ASSERT_TRUE(r.diagnosis.has_value());
  for (const Explanation& e : r.diagnosis->ranked) {
    if (e.entry.id == "fog-factor" || e.entry.id == "fog-distance" || e.entry.id == "provoking-vertex") {
      EXPECT_EQ(e.status, EntryStatus::NotApplicable) << e.entry.id;
    }
    if (e.entry.id == "normalize") {
      EXPECT_EQ(e.status, EntryStatus::NotApplicable) << "no reloader was given";
    }
  }
}

// GL 2.1 §3.5.1 requires of a polygon of more than three edges only that each fragment's value
// be a convex combination of the vertex values: the fan from another vertex is conformant.
TEST(VerifyEnvelopeRules, APolygonDrawnAsAnotherFanIsConformant) {
  Scene s = load("orientation-quad-0");
  for (Mesh& m : s.meshes)
    for (const Polygon& p : m.polygons) {
      ASSERT_EQ(p.count, 4u);
      const std::uint32_t* v = &m.polygonVertices[p.first];
      m.triangles[p.firstTriangle] = Triangle{{v[1], v[2], v[3]}, 2};
      m.triangles[p.firstTriangle + 1] = Triangle{{v[1], v[3], v[0]}, 2};
    }
  const Image image = renderWith(s, render::Method::Gouraud, [](render::Request& r) {
    r.raster.polygons = render::PolygonMode::Triangulate;
  });
  VerifyOptions o = optionsFor(render::Method::Gouraud);
  o.diagnose = false;
  const VerifyResult r = verifyImage(load("orientation-quad-0"), {}, o, image);
  EXPECT_EQ(r.verdict.violating, 0) << describe(r, o);
}

TEST(VerifyVerdict, ToleranceAndExitCodes) {
  const Scene scene = load("term-diffuse");
  Image image = renderWith(scene, render::Method::Gouraud);
  image.at(10, 10, 0) = image.at(10, 10, 0) > 0.5f ? 0.0f : 1.0f;  // one wrong pixel
  VerifyOptions o = optionsFor(render::Method::Gouraud);
  o.diagnose = false;
  o.tolerancePercent = 0.01;
  VerifyResult r = verifyImage(scene, {}, o, image);
  EXPECT_EQ(r.verdict.violating, 1);
  EXPECT_EQ(r.verdict.worst.front().x, 10);
  EXPECT_EQ(r.verdict.worst.front().y, 10);
  EXPECT_EQ(r.verdict.outcome, Outcome::WithinTolerance);
  EXPECT_EQ(exitCode(r.verdict.outcome), 1);
  o.tolerancePercent = 0.0;
  r = verifyImage(scene, {}, o, image);
  EXPECT_EQ(exitCode(r.verdict.outcome), 2);
  const nlohmann::json j = toJson(r, o, "s.gltf", "i.png");
  EXPECT_EQ(j["violating"], 1);
  EXPECT_EQ(j["result"], "not-conformant");
  EXPECT_EQ(j["envelope"]["kind"], "traversal");
  EXPECT_EQ(j["envelope"]["renders"], 0);
  EXPECT_FALSE(j.contains("diagnosis"));
}

TEST(VerifyEnvelope, OffsetsSurroundTheSnappingDisc) {
  const std::vector<glm::dvec2> offsets = envelopeOffsets();
  ASSERT_EQ(offsets.size(), 4u);
  EXPECT_EQ(offsets[0], glm::dvec2(0.0));
  // For every edge direction n, some moved render carries the edge at least eps across the
  // centre each way (the argument of envelope.h).
  for (int a = 0; a < 360; ++a) {
    const glm::dvec2 n(std::cos(a * 0.0174532925199433), std::sin(a * 0.0174532925199433));
    double most = -1e9, least = 1e9;
    for (std::size_t i = 1; i < offsets.size(); ++i) {
      most = std::max(most, glm::dot(offsets[i], n));
      least = std::min(least, glm::dot(offsets[i], n));
    }
    EXPECT_GE(most, snappingRadius() - 1e-12);
    EXPECT_LE(least, -snappingRadius() + 1e-12);
  }
  EXPECT_NEAR(snappingRadius(), std::sqrt(2.0) / 32.0, 1e-15);
}

}  // namespace
}  // namespace shadelab::verify
