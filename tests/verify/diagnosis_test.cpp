// verify's diagnosis (src/analysis/verify/catalogue.h) on the rasterizer's own images: every
// mistake of the catalogue, made here without the catalogue's switches and image helpers (a
// scene-state change, a reloaded file, or the scene or image transformed with the test's own
// arithmetic, independent_mistakes.h: affine interpolation as a scene on one depth, flat shading
// as the provoking vertex's values at every corner, per-fragment lighting as a mesh finer than a
// pixel, the interpolated fog factor as a render of the factors, rows reversed by index, the
// closed-form sRGB encode), drawn by the rasterizer's default request, is refused and
// confidently diagnosed as itself, the conformant edge-ownership entry never; a correct image with a handful
// of pixels perturbed (1, 3, 10, at edges and inside) never is; entries that cannot differ are not rendered;
// the JSON and the text say the rule, the figures and the status. Mesa's images are in tests/oracle
// (verify_mesa_test.cpp).
//
// Scenes: the gallery (scenes/) and tests/data/verify/, written by `shadelab scene`:
//   fog-coarse.gltf        receding --cells 2x4 --fog exp2:0.15 --fog-color 0.5,0.5,0.5
//   three-lights.gltf      sphere --camera-pos 1.5,1,3 --light directional:-1,-0.5,-1
//                          --light point:2,1,2 --light spot:0,2,2:0,-1,-1:35:6
//                          --light-attenuation 1,0.15,0.02
//   sphere-stretched.gltf  sphere --scale 1,0.5,1 --camera-pos 0.8,0.6,3 --light point:1,2,2
//   emission.gltf          sphere --emission 0.25,0.1,0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/verify/verify.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/verify/independent_mistakes.h"
#include "tests/verify/verify_fixtures.h"

namespace shadelab::verify {
namespace {

using namespace testing;

const Explanation* entry(const Diagnosis& d, const std::string& id) {
  for (const Explanation& e : d.ranked)
    if (e.entry.id == id) return &e;
  return nullptr;
}

struct Mistake {
  std::string expected;  // catalogue id
  std::string scene;
  render::Method method;  // the method the image claims
  std::function<Image()> image;
};

// The scene's lights replaced by the world-space values of the command that wrote the file,
// given to GL as if they were eye coordinates. Checks first that they are the file's lights.
Scene withWorldLights(Scene s, const std::vector<glm::dvec4>& positionsWorld,
                      const std::vector<glm::dvec3>& spotDirectionsWorld) {
  EXPECT_EQ(s.lights.size(), positionsWorld.size());
  for (std::size_t i = 0; i < s.lights.size() && i < positionsWorld.size(); ++i) {
    Light& l = s.lights[i];
    const glm::dvec4 world = s.camera.worldFromEye * l.positionEye;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(world[k], positionsWorld[i][k], 1e-6) << l.name;
    l.positionEye = positionsWorld[i];
    if (l.hasSpot()) {
      const glm::dvec3 dirWorld = glm::normalize(spotDirectionsWorld[i]);
      const glm::dvec3 fromFile = glm::dmat3(s.camera.worldFromEye) * l.spotDirectionEye;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(fromFile[k], dirWorld[k], 1e-6) << l.name;
      l.spotDirectionEye = dirWorld;
    }
  }
  return s;
}

// A unit sphere's model-space normal is its model-space position: carried to eye space by the
// modelview's upper 3x3 (the mistake), renormalised when the scene says so.
Scene sphereNormalsByModelview(Scene s) {
  for (Mesh& m : s.meshes) {
    const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
    for (std::size_t v = 0; v < m.normalsEye.size(); ++v) {
      const glm::dvec3 pModel = glm::dvec3(modelFromEye * glm::dvec4(m.positionsEye[v], 1.0));
      const glm::dvec3 n = glm::dmat3(m.eyeFromModel) * glm::normalize(pModel);
      m.normalsEye[v] = s.state.normalize ? glm::normalize(n) : n;
    }
  }
  return s;
}

// The cuts of each edge that bring term-specular-low's triangles (about 5 pixels across at
// 128 x 128) below a pixel.
constexpr int kCuts = 8;

// `subpixelBits` 0 draws every mistake as the rasterizer does by default; 4 as a renderer with
// GL's coarsest snapping (SUBPIXEL_BITS 4) would.
std::vector<Mistake> mistakes(int subpixelBits = 0) {
  using render::Method;
  const auto draw = [subpixelBits](const Scene& scene, Method method,
                                   const std::function<void(render::Request&)>& change = {}) {
    return renderWith(scene, method, [&](render::Request& r) {
      if (subpixelBits) r.raster.subpixelBits = subpixelBits;
      if (change) change(r);
    });
  };
  auto stateChanged = [draw](const std::string& name, Method m, std::function<void(SceneState&)> f) {
    return [=] {
      Scene s = load(name);
      f(s.state);
      return draw(s, m);
    };
  };
  auto sceneChanged = [draw](const std::string& name, Method m, std::function<void(Scene&)> f) {
    return [=] {
      Scene s = load(name);
      f(s);
      return draw(s, m);
    };
  };
  return {
      // The scene's vertices on one plane of constant depth: perspective-correct is affine.
      {"screen-space-interpolation", "perspective-receding", Method::Gouraud,
       [=] {
         return draw(independent::flattenedOntoOneDepth(load("perspective-receding")), Method::Gouraud);
       }},
      // Every corner with its triangle's provoking vertex's normal and colour, drawn smooth.
      {"flat-vs-smooth", "term-diffuse", Method::Gouraud,
       [=] {
         return draw(independent::provokingValuesAtEveryCorner(load("term-diffuse")), Method::Gouraud);
       }},
      // Per-vertex lighting of a mesh cut into triangles smaller than a pixel.
      {"per-fragment-lighting", "term-specular-low", Method::Gouraud,
       [=] {
         return draw(independent::subdividedForPerFragmentLighting(load("term-specular-low"), kCuts),
                     Method::Gouraud);
       }},
      {"viewer", "viewer-local", Method::Gouraud,
       stateChanged("viewer-local", Method::Gouraud, [](SceneState& s) { s.localViewer = false; })},
      {"two-sided", "two-side-on", Method::Gouraud,
       stateChanged("two-side-on", Method::Gouraud, [](SceneState& s) { s.twoSide = false; })},
      {"specular-model", "term-specular-low", Method::Gouraud,
       stateChanged("term-specular-low", Method::Gouraud,
                    [](SceneState& s) { s.specular = SpecularModel::Phong; })},
      // The unfogged render blended with the fog colour by a render of the vertices' factors.
      {"fog-factor", "data:fog-coarse", Method::Gouraud,
       [=] {
         const Scene s = load("data:fog-coarse");
         return independent::foggedByInterpolatedFactor(
             draw(independent::withoutFog(s), Method::Gouraud),
             draw(independent::fogFactorAsColour(s), Method::Gouraud), s.state.fog.color);
       }},
      {"fog-distance", "data:fog-coarse", Method::Gouraud,
       stateChanged("data:fog-coarse", Method::Gouraud,
                    [](SceneState& s) { s.fog.distance = FogDistance::Radial; })},
      {"flipped-rows", "light-point", Method::Gouraud,
       [=] { return independent::rowsReversedByIndex(draw(load("light-point"), Method::Gouraud)); }},
      {"srgb-encoded", "term-diffuse", Method::Gouraud,
       [=] { return independent::srgbEncodedByClosedForm(draw(load("term-diffuse"), Method::Gouraud)); }},
      {"provoking-vertex", "light-point", Method::Flat,
       [=] {
         return draw(load("light-point", [](SceneState& s) { s.provokingVertex = ProvokingVertex::First; }),
                     Method::Flat);
       }},
      {"normalize", "scaled-normalize", Method::Gouraud,
       [=] {
         return draw(load("scaled-normalize", [](SceneState& s) { s.normalize = false; }), Method::Gouraud);
       }},
      {"other-triangulation", "silhouette-sphere-12", Method::Gouraud,
       [=] {
         Scene s = load("silhouette-sphere-12");
         EXPECT_GT(independent::otherDiagonalOfEachTrianglePair(s), 40u);
         return draw(s, Method::Gouraud);
       }},
      // glLightfv before the view matrix: the world-space values of the generating command.
      {"light-world-space", "light-point", Method::Gouraud,
       [=] {
         return draw(withWorldLights(load("light-point"), {{0, 0, 1, 1}}, {{}}), Method::Gouraud);
       }},
      {"light-world-space", "data:three-lights", Method::Phong,
       [=] {
         // directional:-1,-0.5,-1 shines along that vector: GL's position is toward the light.
         const Scene s = withWorldLights(load("data:three-lights"),
                                         {{2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0, 0.0}, {2, 1, 2, 1}, {0, 2, 2, 1}},
                                         {{}, {}, {0, -1, -1}});
         return draw(s, Method::Phong);
       }},
      {"normals-inverted", "term-diffuse", Method::Gouraud,
       sceneChanged("term-diffuse", Method::Gouraud,
                    [](Scene& s) {
                      for (Mesh& m : s.meshes)
                        for (glm::dvec3& n : m.normalsEye) n *= -1.0;
                    })},
      {"normals-inverted", "light-point", Method::Flat,
       sceneChanged("light-point", Method::Flat,
                    [](Scene& s) {
                      for (Mesh& m : s.meshes)
                        for (glm::dvec3& n : m.normalsEye) n *= -1.0;
                    })},
      {"normal-matrix-modelview", "data:sphere-stretched", Method::Gouraud,
       [=] { return draw(sphereNormalsByModelview(load("data:sphere-stretched")), Method::Gouraud); }},
      {"normal-matrix-modelview", "scaled-no-normalize", Method::Gouraud,
       [=] { return draw(sphereNormalsByModelview(load("scaled-no-normalize")), Method::Gouraud); }},
      {"dropped-term.global-ambient", "light-point", Method::Gouraud,
       stateChanged("light-point", Method::Gouraud,
                    [](SceneState& s) {
                      s.lightModelAmbient = {0, 0, 0, 1};
                    })},
      {"dropped-term.emission", "data:emission", Method::Gouraud,
       sceneChanged("data:emission", Method::Gouraud,
                    [](Scene& s) {
                      ASSERT_EQ(s.materials.size(), 1u);
                      s.materials[0].front.emission = s.materials[0].back.emission = {0, 0, 0, 1};
                    })},
      {"dropped-term.attenuation", "attenuation-linear", Method::Gouraud,
       sceneChanged("attenuation-linear", Method::Gouraud,
                    [](Scene& s) {
                      s.lights.at(0).attenuation = {1, 0, 0};
                    })},
      {"dropped-term.attenuation", "data:three-lights", Method::Flat,
       sceneChanged("data:three-lights", Method::Flat,
                    [](Scene& s) {
                      for (Light& l : s.lights) l.attenuation = {1, 0, 0};
                    })},
      {"dropped-term.spot-exponent", "light-warn-8", Method::Gouraud,
       sceneChanged("light-warn-8", Method::Gouraud, [](Scene& s) { s.lights.at(0).spotExponent = 0; })},
      // The material's specular colour 0: the same image as every light's (the catalogue's way).
      {"dropped-term.specular", "term-specular-low", Method::Gouraud,
       sceneChanged("term-specular-low", Method::Gouraud,
                    [](Scene& s) {
                      for (Material& m : s.materials) m.front.specular = m.back.specular = {0, 0, 0, 1};
                    })},
      {"light-count.first-1", "data:three-lights", Method::Gouraud,
       sceneChanged("data:three-lights", Method::Gouraud, [](Scene& s) { s.lights.resize(1); })},
      {"light-count.first-2", "data:three-lights", Method::Flat,
       sceneChanged("data:three-lights", Method::Flat, [](Scene& s) { s.lights.resize(2); })},
  };
}

// The figures behind the rule: the named entry's support and consistency, and the best
// consistency of any other entry that explains at least the default support (a partial
// overlap: the image agrees with it where the two mistakes draw alike), with a renderer that
// snaps as the rasterizer does and one that snaps to GL's coarsest 4 subpixel bits.
void expectEveryMistakeDiagnosed(int subpixelBits) {
  std::set<std::string> covered;
  double weakest = 1.0, strongestOther = 0.0;
  long edgeOwnershipRanked = 0, edgeOwnershipIndistinguishable = 0;
  for (const Mistake& m : mistakes(subpixelBits)) {
    const Scene scene = load(m.scene);
    const VerifyOptions options = optionsFor(m.method);
    const VerifyResult r = verifyImage(scene, reloaderFor(m.scene), options, m.image());
    SCOPED_TRACE(m.expected + " on " + m.scene + ", subpixel bits " + std::to_string(subpixelBits) + "\n" +
                 describe(r, options));
    EXPECT_EQ(r.verdict.outcome, Outcome::NotConformant);
    ASSERT_TRUE(r.diagnosis.has_value());
    const Diagnosis& d = *r.diagnosis;
    EXPECT_EQ(d.status, DiagnosisStatus::Diagnosed);
    ASSERT_FALSE(d.ranked.empty());
    const Explanation& top = d.ranked.front();
    EXPECT_EQ(top.status, EntryStatus::Ranked);
    // The expected entry is supported and explains the most violating pixels (ties allowed:
    // two entries may draw the same image here), and most of them.
    const Explanation* it = entry(d, m.expected);
    ASSERT_NE(it, nullptr);
    EXPECT_TRUE(it->supported);
    EXPECT_EQ(it->fraction, top.fraction) << "top: " << top.entry.id;
    EXPECT_GE(it->fraction, 0.8);
    const Explanation* other = nullptr;
    for (const Explanation& e : d.ranked)
      if (e.status == EntryStatus::Ranked && e.entry.id != m.expected && e.explained >= kDefaultMinSupport &&
          e.fraction < it->fraction && (!other || e.consistency > other->consistency))
        other = &e;
    std::printf(
        "[ diagnosis ] bits %d %-28s %-22s %-7s violating %5ld: explained %5ld, agrees at %5ld of %5ld "
        "(%.3f); next: %s %.3f\n",
        subpixelBits ? subpixelBits : 8, m.expected.c_str(), m.scene.c_str(), render::methodName(m.method),
        d.violating, it->explained, it->agreeing, it->differing, it->consistency,
        other ? other->entry.id.c_str() : "-", other ? other->consistency : 0.0);
    weakest = std::min(weakest, it->consistency);
    if (other) strongestOther = std::max(strongestOther, other->consistency);
    // Had the catalogue lacked this mistake, no other entry would have been named.
    if (other) {
      EXPECT_FALSE(other->supported) << other->entry.id << " would be the diagnosis without " << m.expected;
    }
    // The conformant entry (the other fill rule, GL 2.1 §3.5.1) is drawn on every scene and never
    // a diagnosis: it changes a few pixels on shared edges through centres (ranked, below the
    // rule) or none ("indistinguishable": nothing changed, after every ranked entry).
    const Explanation* own = entry(d, "edge-ownership");
    ASSERT_NE(own, nullptr);
    EXPECT_FALSE(own->supported);
    EXPECT_NE(top.entry.id, "edge-ownership");
    if (own->status == EntryStatus::Indistinguishable) {
      ++edgeOwnershipIndistinguishable;
      // (It may explain a violating pixel here: these images are float, and a value 0.4 step past
      // the admitted code still has a code within one step of the correct image's. Mesa's 8-bit
      // images cannot: verify_mesa_test.cpp asserts it explains none.)
      EXPECT_EQ(own->differing, 0);
      EXPECT_EQ(own->note.rfind("changes no pixel of", 0), 0u) << own->note;
    } else {
      EXPECT_EQ(own->status, EntryStatus::Ranked);
      ++edgeOwnershipRanked;
      EXPECT_GT(own->differing, 0);
    }
    bool othersBegun = false;
    for (const Explanation& e : d.ranked) {
      othersBegun = othersBegun || e.status != EntryStatus::Ranked;
      if (othersBegun) {
        EXPECT_NE(e.status, EntryStatus::Ranked) << e.entry.id << " is ranked after an entry that is not";
      }
      if (e.status == EntryStatus::Indistinguishable) {
        EXPECT_EQ(e.differing, 0) << e.entry.id;
        EXPECT_FALSE(e.supported) << e.entry.id;
      }
    }
    covered.insert(m.expected);
  }
  // Both of edge-ownership's behaviours occurred: the spheres have no shared edge through a
  // centre, light-point's diagonal runs through centres.
  EXPECT_GT(edgeOwnershipRanked, 0);
  EXPECT_GT(edgeOwnershipIndistinguishable, 0);
  std::printf("[ diagnosis ] bits %d: the named entries agree at %.3f or more; another entry at most %.3f\n",
              subpixelBits ? subpixelBits : 8, weakest, strongestOther);
  // Every catalogue entry but the conformant fill rule has its mistake here; the light-count
  // entries beyond the scenes' three lights have none.
  for (const std::string& id : catalogueIds())
    if (id != "edge-ownership" && id.rfind("light-count.", 0) != 0) {
      EXPECT_TRUE(covered.count(id)) << id;
    }
}

TEST(Diagnosis, EveryMistakeIsRefusedAndConfidentlyDiagnosedAsItself) {
  expectEveryMistakeDiagnosed(0);
}

TEST(Diagnosis, EveryMistakeIsDiagnosedWhenDrawnWithCoarserSnapping) {
  expectEveryMistakeDiagnosed(4);
}

// The sRGB-encoded mistake is made with the closed form of IEC 61966-2-1 written in
// independent_mistakes.h; the catalogue's entry with compare::encodeSrgb. They must be the same
// function (and the decode its inverse, as verify --input-srgb uses it): checked at every 8-bit
// code and at the breakpoint.
TEST(Diagnosis, TheSrgbEncodeIsTheClosedFormOfIec61966) {
  Image ramp(258, 1, {"R", "G", "B"});
  for (int k = 0; k < 256; ++k)
    for (int c = 0; c < 3; ++c) ramp.at(k, 0, c) = float(k / 255.0);
  for (int c = 0; c < 3; ++c) {
    ramp.at(256, 0, c) = 0.0031308f;
    ramp.at(257, 0, c) = 0.0031307f;
  }
  Image encoded = ramp;
  compare::encodeSrgb(encoded);
  for (int k = 0; k < ramp.width(); ++k)
    for (int c = 0; c < 3; ++c) {
      const double linear = ramp.at(k, 0, c);
      EXPECT_NEAR(encoded.at(k, 0, c), independent::srgbEncodeClosedForm(linear), 1e-6) << k;
    }
  // Two fixed points of the closed form by hand: 12.92 x 0.001 and 1.055 x 0.5^(1/2.4) - 0.055.
  EXPECT_NEAR(independent::srgbEncodeClosedForm(0.001), 0.01292, 1e-12);
  EXPECT_NEAR(independent::srgbEncodeClosedForm(0.5), 0.7353569830, 1e-9);
  Image decoded = encoded;
  compare::decodeSrgb(decoded);
  for (int k = 0; k < ramp.width(); ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(decoded.at(k, 0, c), ramp.at(k, 0, c), 2e-6) << k;
}

// ---- perturbed correct images ----

// A pixel of the image set to another value; `how` says where it came from, for messages.
struct Perturbation {
  int x, y;
  glm::vec3 value;
};

// Pixels on primitive edges (the primitive id changes to a 4-neighbour, the background
// included) and inside (fully covered, the 3 x 3 neighbourhood one primitive), in a fixed
// scattered order.
void edgeAndInsidePixels(const Scene& scene, render::Method method, std::vector<std::pair<int, int>>* edges,
                         std::vector<std::pair<int, int>>* inside) {
  render::Request r;
  r.method = method;
  r.viewport = {kSize, kSize};
  r.progress = false;
  r.aovs.primid = true;
  const Image ids = render::render(scene, r).aovs;
  auto id = [&](int x, int y) { return ids.at(x, y, 0); };
  for (int y = 1; y + 1 < kSize; ++y)
    for (int x = 1; x + 1 < kSize; ++x) {
      bool sameAround = true, edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (id(x + dx, y + dy) != id(x, y)) sameAround = false;
          if (std::abs(dx) + std::abs(dy) == 1 && id(x + dx, y + dy) != id(x, y)) edge = true;
        }
      if (edge) edges->push_back({x, y});
      if (sameAround && id(x, y) >= 0) inside->push_back({x, y});
    }
  // A fixed shuffle (a multiplicative stride), so that the first k are spread over the image.
  auto spread = [](std::vector<std::pair<int, int>>& v) {
    std::vector<std::pair<int, int>> out;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) out.push_back(v[(i * 7919) % n]);
    v = out;
  };
  spread(*edges);
  spread(*inside);
}

struct PerturbedCase {
  std::string scene;
  render::Method method;
  std::string mistakeId;  // a mistake whose values are copied into some pixels
  std::function<Image()> mistake;
};

TEST(Diagnosis, CorrectImagesWithAFewPerturbedPixelsAreNeverConfidentlyDiagnosed) {
  using render::Method;
  const std::vector<PerturbedCase> cases{
      {"light-point", Method::Flat, "provoking-vertex",
       [] {
         return renderWith(
             load("light-point", [](SceneState& s) { s.provokingVertex = ProvokingVertex::First; }),
             Method::Flat);
       }},
      {"silhouette-sphere-12", Method::Gouraud, "flat-vs-smooth",
       [] { return renderWith(load("silhouette-sphere-12"), Method::Flat); }},
      {"perspective-receding", Method::Gouraud, "screen-space-interpolation",
       [] {
         return renderWith(load("perspective-receding"), Method::Gouraud, [](render::Request& r) {
           r.raster.interpolation = render::Interpolation::Screen;
         });
       }},
      {"data:three-lights", Method::Gouraud, "light-count.first-2",
       [] {
         Scene s = load("data:three-lights");
         s.lights.resize(2);
         return renderWith(s, Method::Gouraud);
       }},
      {"orientation-quad-45", Method::Flat, "", {}},
  };
  long images = 0, worstSupport = 0;
  double worstConsistency = 0.0;
  for (const PerturbedCase& c : cases) {
    const Scene scene = load(c.scene);
    const Image correct = renderWith(scene, c.method);
    std::vector<std::pair<int, int>> edges, inside;
    edgeAndInsidePixels(scene, c.method, &edges, &inside);
    ASSERT_GE(edges.size(), 10u) << c.scene;
    ASSERT_GE(inside.size(), 10u) << c.scene;
    // Where a real mistake differs from the correct image: copying its value there makes a
    // pixel that matches that entry by construction, the way a stray pixel of a sliver matched
    // 'provoking vertex' by chance.
    std::vector<std::pair<int, int>> mistaken;
    Image mistakeImage;
    if (c.mistake) {
      mistakeImage = c.mistake();
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
          for (int ch = 0; ch < 3; ++ch)
            if (std::abs(eightBitCode(mistakeImage.at(x, y, ch)) - eightBitCode(correct.at(x, y, ch))) > 2) {
              mistaken.push_back({x, y});
              break;
            }
      ASSERT_GE(mistaken.size(), 40u) << c.mistakeId << " on " << c.scene;
      std::vector<std::pair<int, int>> spread;
      for (std::size_t i = 0; i < mistaken.size(); ++i)
        spread.push_back(mistaken[(i * 7919) % mistaken.size()]);
      mistaken = spread;
    }
    for (int k : {1, 3, 10})
      for (const std::string where : {"inside", "edges", "mistake", "mixed"}) {
        if (where == "mistake" && !c.mistake) continue;
        Image image = correct;
        for (int i = 0; i < k; ++i) {
          const std::string kind = where == "mixed" ? (i % 2 ? "inside" : "edges") : where;
          if (kind == "inside") {
            // A value far from the correct one (60 steps on every channel, wrapping inside [0, 1]).
            const auto [x, y] = inside[std::size_t(i)];
            for (int ch = 0; ch < 3; ++ch) {
              const float v = image.at(x, y, ch);
              image.at(x, y, ch) = v > 0.5f ? v - 60.0f / 255.0f : v + 60.0f / 255.0f;
            }
          } else if (kind == "edges") {
            // The value of the pixel across the edge (the other owner), then one step further.
            const auto [x, y] = edges[std::size_t(i)];
            const int nx = x + 1 < kSize ? x + 1 : x - 1;
            for (int ch = 0; ch < 3; ++ch) {
              const float v = correct.at(nx, y, ch);
              image.at(x, y, ch) = std::min(1.0f, v + 3.0f / 255.0f);
            }
          } else {
            const auto [x, y] = mistaken[std::size_t(i)];
            for (int ch = 0; ch < 3; ++ch) image.at(x, y, ch) = mistakeImage.at(x, y, ch);
          }
        }
        for (long minSupport : {kDefaultMinSupport, 1L}) {
          VerifyOptions o = optionsFor(c.method);
          o.diagnosis.minSupport = minSupport;
          const VerifyResult r = verifyImage(scene, reloaderFor(c.scene), o, image);
          SCOPED_TRACE(c.scene + " " + render::methodName(c.method) + ": " + std::to_string(k) + " pixels " +
                       where + ", --min-support " + std::to_string(minSupport) + "\n" + describe(r, o));
          EXPECT_LE(r.verdict.violating, k);
          if (!r.diagnosis) continue;  // conformant: the perturbation stayed inside the envelope
          ++images;
          // With the default rule the support alone may refuse it; with a support of one pixel
          // the consistency must.
          EXPECT_NE(r.diagnosis->status, DiagnosisStatus::Diagnosed);
          for (const Explanation& e : r.diagnosis->ranked) {
            EXPECT_FALSE(e.supported) << e.entry.id;
            if (e.explained > 0) {
              worstSupport = std::max(worstSupport, e.explained);
              worstConsistency = std::max(worstConsistency, e.consistency);
            }
          }
        }
      }
  }
  EXPECT_GE(images, 60);
  std::printf(
      "[ diagnosis ] %ld perturbed images refused: the best match explains at most %ld pixels and agrees at "
      "most at %.4f of the pixels it changes\n",
      images, worstSupport, worstConsistency);
}

// ---- what is rendered, and what is said ----

TEST(Diagnosis, EntriesThatCannotDifferAreNotRendered) {
  // light-point: no fog, Gouraud, one point light, default material, camera translated only.
  const Scene scene = load("light-point");
  const VerifyOptions options = optionsFor(render::Method::Gouraud);
  const VerifyResult r = verifyImage(scene, {}, options, renderWith(scene, render::Method::Flat));
  ASSERT_TRUE(r.diagnosis.has_value());
  const std::set<std::string> notApplicable{"fog-factor",
                                            "fog-distance",
                                            "provoking-vertex",
                                            "normalize",  // no reloader was given
                                            "normal-matrix-modelview",
                                            "dropped-term.emission",
                                            "dropped-term.attenuation",
                                            "dropped-term.spot-exponent"};
  std::set<std::string> seen;
  for (const Explanation& e : r.diagnosis->ranked) {
    seen.insert(e.entry.id);
    if (notApplicable.count(e.entry.id) || e.entry.id.rfind("light-count.", 0) == 0) {
      EXPECT_EQ(e.status, EntryStatus::NotApplicable) << e.entry.id;
      EXPECT_FALSE(e.note.empty()) << e.entry.id;
    }
    if (e.entry.id == "light-world-space" || e.entry.id == "normals-inverted" ||
        e.entry.id == "dropped-term.global-ambient" || e.entry.id == "dropped-term.specular") {
      EXPECT_NE(e.status, EntryStatus::NotApplicable) << e.entry.id << ": " << e.note;
    }
  }
  for (const std::string& id : catalogueIds()) EXPECT_TRUE(seen.count(id)) << id;

  // The transforms' rules: a directional light and a translated camera move nothing; a uniform
  // scale with renormalised normals changes no normal, without renormalising it does.
  auto statusOf = [](const std::string& name, const std::string& id) {
    const Scene s = load(name);
    const VerifyOptions o = optionsFor(render::Method::Gouraud);
    Image wrong = renderWith(s, render::Method::Gouraud);
    // A magenta column down the left side: violating pixels in every band of rows, so the
    // entries are drawn and scored over the whole height (catalogue.h, Diagnosis::examinedRows).
    for (int y = 0; y < wrong.height(); ++y)
      for (int x = 0; x < 4; ++x) wrong.at(x, y, 0) = wrong.at(x, y, 2) = 1.0f;
    const VerifyResult v = verifyImage(s, {}, o, wrong);
    EXPECT_TRUE(v.diagnosis.has_value()) << name;
    const Explanation* e = v.diagnosis ? entry(*v.diagnosis, id) : nullptr;
    EXPECT_NE(e, nullptr) << id;
    return e ? e->status : EntryStatus::NotApplicable;
  };
  EXPECT_EQ(statusOf("light-directional", "light-world-space"), EntryStatus::NotApplicable);
  EXPECT_EQ(statusOf("scaled-normalize", "normal-matrix-modelview"), EntryStatus::NotApplicable);
  EXPECT_EQ(statusOf("scaled-no-normalize", "normal-matrix-modelview"), EntryStatus::Ranked);
  EXPECT_EQ(statusOf("data:sphere-stretched", "normal-matrix-modelview"), EntryStatus::Ranked);
  EXPECT_EQ(statusOf("light-spot", "dropped-term.spot-exponent"), EntryStatus::NotApplicable);  // exponent 0
  EXPECT_EQ(statusOf("light-warn-8", "dropped-term.spot-exponent"), EntryStatus::Ranked);
  EXPECT_EQ(statusOf("data:three-lights", "light-count.first-2"), EntryStatus::Ranked);
  EXPECT_EQ(statusOf("data:three-lights", "light-count.first-3"), EntryStatus::NotApplicable);
  EXPECT_EQ(statusOf("unlit-vertex-colours", "normals-inverted"), EntryStatus::NotApplicable);
}

TEST(Diagnosis, TheStatusTheRuleAndTheFiguresAreReported) {
  const Scene scene = load("perspective-receding");
  const VerifyOptions options = optionsFor(render::Method::Gouraud);
  const Image affine = renderWith(scene, render::Method::Gouraud, [](render::Request& r) {
    r.raster.interpolation = render::Interpolation::Screen;
  });
  const VerifyResult r = verifyImage(scene, {}, options, affine);
  ASSERT_TRUE(r.diagnosis.has_value());
  const nlohmann::json j = toJson(r, options, "s.gltf", "i.png");
  const nlohmann::json& d = j["diagnosis"];
  EXPECT_EQ(d["status"], "diagnosed");
  EXPECT_EQ(d["diagnosed"], "screen-space-interpolation");
  EXPECT_EQ(d["rule"]["min_support_pixels"], kDefaultMinSupport);
  EXPECT_EQ(d["rule"]["min_consistency"], kDefaultMinConsistency);
  const nlohmann::json& top = d["entries"][0];
  EXPECT_EQ(top["id"], "screen-space-interpolation");
  EXPECT_EQ(top["supported"], true);
  EXPECT_GT(top["differing_pixels"].get<long>(), 0);
  EXPECT_EQ(top["consistency"].get<double>(),
            top["agreeing_pixels"].get<double>() / top["differing_pixels"].get<double>());
  for (const char* key : {"explained_pixels", "explained_fraction", "note", "description", "status"})
    EXPECT_TRUE(top.contains(key)) << key;
  const std::string text = describe(r, options);
  EXPECT_NE(text.find("of the violating pixels match 'screen space interpolation'"), std::string::npos)
      << text;
  EXPECT_NE(text.find("agreeing at"), std::string::npos) << text;

  // One wrong pixel: not enough evidence, saying how many there are and how many are needed.
  Image one = renderWith(scene, render::Method::Gouraud);
  one.at(64, 100, 1) = one.at(64, 100, 1) > 0.5f ? 0.0f : 1.0f;
  const VerifyResult single = verifyImage(scene, {}, options, one);
  ASSERT_TRUE(single.diagnosis.has_value());
  EXPECT_EQ(single.verdict.violating, 1);
  EXPECT_EQ(single.diagnosis->status, DiagnosisStatus::NotEnoughEvidence);
  EXPECT_EQ(single.diagnosis->renders, 0);  // too little to rest on: the catalogue is not rendered
  EXPECT_TRUE(single.diagnosis->ranked.empty());
  const std::string said = describe(single, options);
  EXPECT_NE(said.find("not enough evidence to diagnose: 1 violating pixel, a diagnosis needs at least 10"),
            std::string::npos)
      << said;
  const nlohmann::json sj = toJson(single, options, "s.gltf", "i.png");
  EXPECT_EQ(sj["diagnosis"]["status"], "not-enough-evidence");
  EXPECT_TRUE(sj["diagnosis"]["diagnosed"].is_null());

  // Many wrong pixels that no entry draws (magenta on a grey floor): unexplained.
  Image noise = renderWith(scene, render::Method::Gouraud);
  for (int y = 20; y < 60; ++y)
    for (int x = 20; x < 60; ++x) {
      noise.at(x, y, 0) = noise.at(x, y, 2) = 1.0f;
      noise.at(x, y, 1) = 0.0f;
    }
  const VerifyResult unexplained = verifyImage(scene, {}, options, noise);
  ASSERT_TRUE(unexplained.diagnosis.has_value());
  EXPECT_GT(unexplained.verdict.violating, 100);
  EXPECT_EQ(unexplained.diagnosis->status, DiagnosisStatus::Unexplained) << describe(unexplained, options);
  EXPECT_NE(describe(unexplained, options).find("unexplained"), std::string::npos);

  // The rule is validated.
  VerifyOptions bad = options;
  bad.diagnosis.minSupport = 0;
  EXPECT_THROW(verifyImage(scene, {}, bad, noise), InputError);
}

}  // namespace
}  // namespace shadelab::verify
