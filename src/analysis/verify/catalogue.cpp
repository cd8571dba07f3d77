#include "src/analysis/verify/catalogue.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "src/analysis/compare/image_inputs.h"
#include "src/core/math/vecmath.h"
#include "src/core/util/check.h"
#include "src/core/shading/features.h"
#include "src/core/shading/shading_context.h"
#include "src/core/util/error.h"

namespace shadelab::verify {

namespace {

// The light-count entries go up to GL 2.1's guaranteed light count.
constexpr int kMaxLightCountEntry = 8;

using RequestSwitch = std::function<void(render::Request&)>;

struct Candidate {
  CatalogueEntry entry;
  std::string notApplicable;     // non-empty: not rendered, and why
  RequestSwitch requestSwitch;   // set: the scene as drawn with this switch (renderRequestSwitches)
  std::function<Image()> image;  // otherwise: the entry's render
};

// Every entry that is the scene as drawn with one render::Request switch changed is rendered
// here, all in one call, so that the renders can share what does not depend on the switch (the
// vertex stage and set-up of the entries that change only the traversal) once that exists.
// Today: one render each.
std::vector<Image> renderRequestSwitches(const Scene& scene, const EnvelopeOptions& o,
                                         const std::vector<RequestSwitch>& switches) {
  std::vector<Image> images;
  images.reserve(switches.size());
  for (const RequestSwitch& change : switches) {
    render::Request r = envelopeRequest(o, {0.0, 0.0});
    change(r);
    images.push_back(render::render(scene, r).color);
  }
  return images;
}

// A changed copy of the scene (or the file reloaded), drawn as the correct image is, with an
// optional switch on top (the other triangulation draws its polygons as triangles).
Image renderScene(const Scene& scene, const EnvelopeOptions& o, const RequestSwitch& change = {}) {
  render::Request r = envelopeRequest(o, {0.0, 0.0});
  if (change) change(r);
  return render::render(scene, r).color;
}

// The 8-bit codes of an image's R, G, B, pixel by pixel, on the rows set in `rows` (the
// others 0).
std::vector<std::uint8_t> codesOf(const Image& img, const std::vector<char>& rows) {
  std::vector<std::uint8_t> codes(std::size_t(img.width()) * std::size_t(img.height()) * 3);
  tbb::parallel_for(0, img.height(), [&](int y) {
    if (!rows[std::size_t(y)]) return;
    for (int x = 0; x < img.width(); ++x) {
      const float* p = img.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        codes[(std::size_t(y) * std::size_t(img.width()) + std::size_t(x)) * 3 + std::size_t(c)] =
            std::uint8_t(eightBitCode(p[c]));
    }
  });
  return codes;
}

bool within1(const std::uint8_t* a, const std::uint8_t* b) {
  return std::abs(int(a[0]) - int(b[0])) <= 1 && std::abs(int(a[1]) - int(b[1])) <= 1 &&
         std::abs(int(a[2]) - int(b[2])) <= 1;
}

struct Counts {
  long explained = 0, differing = 0, agreeing = 0;
};

// One entry's figures against the image, on the examined rows (integer sums: the same on any
// thread count).
Counts score(const std::vector<std::uint8_t>& variant, const std::vector<std::uint8_t>& correct,
             const std::vector<std::uint8_t>& image, const std::vector<float>& excess, int width,
             const std::vector<char>& rows) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, rows.size(), 8), Counts{},
      [&](const tbb::blocked_range<std::size_t>& range, Counts c) {
        for (std::size_t y = range.begin(); y != range.end(); ++y) {
          if (!rows[y]) continue;
          for (std::size_t i = y * std::size_t(width); i < (y + 1) * std::size_t(width); ++i) {
            const std::uint8_t* v = &variant[3 * i];
            const bool agrees = within1(v, &image[3 * i]);
            if (!within1(v, &correct[3 * i])) {
              ++c.differing;
              if (agrees) ++c.agreeing;
            }
            if (excess[i] > 0.0f && agrees) ++c.explained;
          }
        }
        return c;
      },
      [](Counts a, const Counts& b) {
        a.explained += b.explained;
        a.differing += b.differing;
        a.agreeing += b.agreeing;
        return a;
      });
}

Scene withState(const Scene& scene, const std::function<void(SceneState&)>& change) {
  Scene s = scene;
  change(s.state);
  return s;
}

bool anyDoubleSided(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [&](const Mesh& m) { return materialOf(scene, m).doubleSided; });
}

bool nonZeroRgb(const glm::dvec4& c) {
  return c.x != 0.0 || c.y != 0.0 || c.z != 0.0;
}

// Whether a face of a drawn mesh has the term, from its material or from colour material.
bool anyMaterialHas(const Scene& scene, const std::function<bool(const MaterialFace&)>& term,
                    std::initializer_list<ColorMaterialMode> trackingModes) {
  for (const Mesh& m : scene.meshes) {
    const Material& mat = materialOf(scene, m);
    if (term(mat.front) || term(mat.back)) return true;
    for (Face f : {Face::Front, Face::Back}) {
      ColorMaterialMode mode{};
      if (colorMaterialApplies(scene.state, m, f, &mode) &&
          std::find(trackingModes.begin(), trackingModes.end(), mode) != trackingModes.end())
        return true;
    }
  }
  return false;
}

// The scene's lights as GL counts them: the punctual lights, then each area light's m x n
// emulation. anyLight tests them, withLights changes every one (an area light's emulation
// lights share its point light's parameters).
int glLightCount(const Scene& scene) {
  int n = int(scene.lights.size());
  for (const AreaLight& a : scene.areaLights) n += a.emulationM * a.emulationN;
  return n;
}
bool anyLight(const Scene& scene, const std::function<bool(const Light&)>& test) {
  if (std::any_of(scene.lights.begin(), scene.lights.end(), test)) return true;
  for (const AreaLight& a : scene.areaLights)
    if (test(a.pointLight)) return true;
  return false;
}
Scene withLights(const Scene& scene, const std::function<void(Light&)>& change) {
  Scene s = scene;
  for (Light& l : s.lights) change(l);
  for (AreaLight& a : s.areaLights) change(a.pointLight);
  return s;
}

// World coordinates taken as eye coordinates: lights specified while the modelview held the
// identity instead of the view matrix.
void moveLightsToWorld(const glm::dmat4& worldFromEye, std::vector<Light>& lights,
                       std::vector<AreaLight>& areaLights) {
  for (Light& l : lights) {
    l.positionEye = worldFromEye * l.positionEye;
    l.spotDirectionEye = normalizeOrZero(transformVector(worldFromEye, l.spotDirectionEye));
  }
  for (AreaLight& a : areaLights) {
    a.centerEye = transformPoint(worldFromEye, a.centerEye);
    a.uEye = transformVector(worldFromEye, a.uEye);
    a.vEye = transformVector(worldFromEye, a.vEye);
    a.normalEye = normalizeOrZero(transformVector(worldFromEye, a.normalEye));
  }
}

bool nearlyEqual(const glm::dvec4& a, const glm::dvec4& b) {
  const glm::dvec4 d = glm::abs(a - b);
  const double scale = 1.0 + std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z), std::abs(a.w)});
  return std::max({d.x, d.y, d.z, d.w}) <= 1e-9 * scale;
}

// Whether the camera's frame moves any light (a camera at the world origin, or one only
// translated with directional lights, moves none).
bool worldSpaceMovesLights(const Scene& scene) {
  std::vector<Light> lights = scene.lights;
  std::vector<AreaLight> areaLights = scene.areaLights;
  moveLightsToWorld(scene.camera.worldFromEye, lights, areaLights);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light &a = scene.lights[i], &b = lights[i];
    if (!nearlyEqual(a.positionEye, b.positionEye)) return true;
    if (a.hasSpot() && !nearlyEqual(glm::dvec4(a.spotDirectionEye, 0.0), glm::dvec4(b.spotDirectionEye, 0.0)))
      return true;
  }
  for (std::size_t i = 0; i < areaLights.size(); ++i) {
    const AreaLight &a = scene.areaLights[i], &b = areaLights[i];
    if (!nearlyEqual(glm::dvec4(a.centerEye, 1.0), glm::dvec4(b.centerEye, 1.0)) ||
        !nearlyEqual(glm::dvec4(a.uEye, 0.0), glm::dvec4(b.uEye, 0.0)) ||
        !nearlyEqual(glm::dvec4(a.vEye, 0.0), glm::dvec4(b.vEye, 0.0)))
      return true;
  }
  return false;
}

// Whether carrying a mesh's normals by the modelview's upper 3x3 M instead of its inverse
// transpose N changes them. M (M^T) carries N n to M n; it is c I exactly when M is a rotation
// times a uniform scale, and then only the normals' length changes (by c), which renormalising
// undoes. Facet normals (meshes without vertex normals) are computed from the eye-space
// positions: no matrix touches them.
bool modelviewChangesNormals(const Mesh& m, bool normalize) {
  if (!m.hasVertexNormals()) return false;
  const glm::dmat3 eyeFromModel3(m.eyeFromModel);
  const glm::dmat3 w = eyeFromModel3 * glm::transpose(eyeFromModel3);
  const double c = (w[0][0] + w[1][1] + w[2][2]) / 3.0;
  double offIdentity = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) offIdentity = std::max(offIdentity, std::abs(w[i][j] - (i == j ? c : 0.0)));
  return offIdentity > 1e-9 * c || (!normalize && std::abs(c - 1.0) > 1e-9);
}

// The model-space normal is recovered through the inverse of the matrix that carried it
// (normalEyeFromModel), then multiplied by M, and renormalised when the scene renormalises.
Scene normalsByModelview(const Scene& scene) {
  Scene s = scene;
  for (Mesh& m : s.meshes) {
    if (!modelviewChangesNormals(m, s.state.normalize)) continue;
    const glm::dmat3 eyeFromModel3(m.eyeFromModel);
    const glm::dmat3 modelFromNormalEye = glm::inverse(m.normalEyeFromModel);
    for (glm::dvec3& n : m.normalsEye) {
      const glm::dvec3 nEye = eyeFromModel3 * (modelFromNormalEye * n);
      n = s.state.normalize ? normalizeOrZero(nEye) : nEye;
    }
  }
  return s;
}

// Only the first n GL lights: punctual lights first, then area lights' emulations, as drawn.
Scene firstLights(const Scene& scene, int n) {
  Scene s = scene;
  const std::size_t keep = std::size_t(n);
  if (keep <= s.lights.size()) {
    s.lights.resize(keep);
  } else {
    for (const AreaLight& a : scene.areaLights)
      for (const Light& l : a.emulation())
        if (s.lights.size() < keep) s.lights.push_back(l);
  }
  s.areaLights.clear();
  return s;
}

// The other diagonal of every quad given as a triangle pair, and (raster methods other than
// flat) the fan from vertex 1 of every polygon, drawn as triangles. Returns the number changed.
std::size_t retriangulate(Scene& scene, bool polygonsToo) {
  std::size_t changed = 0;
  const std::uint32_t last = scene.state.provokingVertex == ProvokingVertex::First ? 0 : 2;
  for (Mesh& m : scene.meshes) {
    auto facet = [&m](const Triangle& t) {
      return normalizeOrZero(glm::cross(m.positionsEye[t.v[1]] - m.positionsEye[t.v[0]],
                                        m.positionsEye[t.v[2]] - m.positionsEye[t.v[0]]));
    };
    if (!m.polygons.empty()) {
      if (!polygonsToo) continue;
      for (const Polygon& p : m.polygons) {
        if (p.count < 4) continue;
        auto vertex = [&](std::uint32_t i) { return m.polygonVertices[p.first + (i % p.count)]; };
        for (std::uint32_t i = 0; i + 2 < p.count; ++i) {
          Triangle& t = m.triangles[p.firstTriangle + i];
          t.v[0] = vertex(1);
          t.v[1] = vertex(i + 2);
          t.v[2] = vertex(i + 3);
          t.provoking = last;
          m.facetNormalsEye[p.firstTriangle + i] = facet(t);
        }
        ++changed;
      }
      continue;
    }
    for (std::size_t k = 0; k + 1 < m.triangles.size(); k += 2) {
      const auto quad = quadOfTrianglePair(m.triangles[k], m.triangles[k + 1]);
      if (!quad) continue;
      const auto& q = *quad;  // (a, b, c, d): triangles (a, b, c), (a, c, d)
      m.triangles[k] = Triangle{{q[1], q[2], q[3]}, last};
      m.triangles[k + 1] = Triangle{{q[1], q[3], q[0]}, last};
      m.facetNormalsEye[k] = facet(m.triangles[k]);
      m.facetNormalsEye[k + 1] = facet(m.triangles[k + 1]);
      ++changed;
    }
  }
  return changed;
}

std::vector<Candidate> candidates(const Scene& scene, const SceneReloader& reload, const EnvelopeOptions& o,
                                  const Image& correct) {
  const render::Method method = o.method;
  const bool flat = method == render::Method::Flat, phong = method == render::Method::Phong;
  const SceneState& st = scene.state;
  const bool lit = st.lighting && (!scene.lights.empty() || !scene.areaLights.empty());
  const bool fog = st.fog.mode != FogMode::None;
  std::vector<Candidate> list;
  auto add = [&list](std::string id, std::string description, std::string notApplicable,
                     std::function<Image()> image) {
    list.push_back({{std::move(id), std::move(description)}, std::move(notApplicable), {}, std::move(image)});
  };
  auto addSwitch = [&list](std::string id, std::string description, std::string notApplicable,
                           RequestSwitch change) {
    list.push_back(
        {{std::move(id), std::move(description)}, std::move(notApplicable), std::move(change), {}});
  };
  // A changed copy of the scene, made when the entry is rendered.
  auto addScene = [&](std::string id, std::string description, std::string notApplicable,
                      std::function<Scene()> changed) {
    add(std::move(id), std::move(description), std::move(notApplicable),
        [o, changed = std::move(changed)] { return renderScene(changed(), o); });
  };

  addSwitch("screen-space-interpolation",
            "affine (window-space) interpolation instead of perspective-correct (GL 2.1 eq. 3.8)", "",
            [](render::Request& r) { r.raster.interpolation = render::Interpolation::Screen; });
  {
    auto other = std::make_shared<Scene>(scene);
    const std::size_t changed = retriangulate(*other, !flat);
    add("other-triangulation", "the other diagonal of each quad (the fan from vertex 1 of each polygon)",
        changed == 0 ? "the scene has no quads or polygons" : "", [o, other] {
          return renderScene(
              *other, o, [](render::Request& r) { r.raster.polygons = render::PolygonMode::Triangulate; });
        });
  }
  addSwitch("flat-vs-smooth",
            flat ? "smooth (Gouraud) shading instead of flat" : "flat shading instead of smooth", "",
            [flat](render::Request& r) { r.method = flat ? render::Method::Gouraud : render::Method::Flat; });
  const bool first = st.provokingVertex == ProvokingVertex::First;
  addScene("provoking-vertex",
           first ? "the last vertex as provoking vertex instead of the first"
                 : "the first vertex as provoking vertex instead of the last",
           !flat     ? "only flat shading takes the provoking vertex's colour"
           : !reload ? "needs the scene file (reloaded with the other provoking vertex)"
                     : "",
           [first, &reload] {
             return reload([first](SceneState& state) {
               state.provokingVertex = first ? ProvokingVertex::Last : ProvokingVertex::First;
             });
           });
  addScene(
      "normalize",
      st.normalize ? "normals not renormalised (GL_NORMALIZE off)" : "normals renormalised (GL_NORMALIZE on)",
      !st.lighting ? "lighting is off"
      : !reload    ? "needs the scene file (reloaded with normalize toggled)"
                   : "",
      [normalize = st.normalize, &reload] {
        return reload([normalize](SceneState& state) { state.normalize = !normalize; });
      });
  addScene("viewer",
           st.localViewer ? "an infinite viewer instead of the local one"
                          : "a local viewer instead of the infinite one",
           lit ? "" : "no light, or lighting off",
           [&scene] { return withState(scene, [](SceneState& s) { s.localViewer = !s.localViewer; }); });
  addScene("two-sided",
           st.twoSide ? "one-sided lighting instead of two-sided" : "two-sided lighting instead of one-sided",
           !lit                     ? "no light, or lighting off"
           : !anyDoubleSided(scene) ? "no double-sided material shows a back face"
                                    : "",
           [&scene] { return withState(scene, [](SceneState& s) { s.twoSide = !s.twoSide; }); });
  addScene("specular-model",
           st.specular == SpecularModel::Blinn ? "Phong's reflection vector instead of Blinn's half vector"
                                               : "Blinn's half vector instead of Phong's reflection vector",
           lit ? "" : "no light, or lighting off", [&scene] {
             return withState(scene, [](SceneState& s) {
               s.specular = s.specular == SpecularModel::Blinn ? SpecularModel::Phong : SpecularModel::Blinn;
             });
           });
  addSwitch(
      "per-fragment-lighting",
      phong ? "per-vertex (Gouraud) lighting instead of per-fragment"
            : "per-fragment (Phong) lighting instead of per-vertex",
      flat           ? "flat shading lights once per primitive"
      : !st.lighting ? "lighting is off"
                     : "",
      [phong](render::Request& r) { r.method = phong ? render::Method::Gouraud : render::Method::Phong; });
  addSwitch("fog-factor", "the fog factor interpolated instead of the fog coordinate (GL 2.1 §3.10)",
            !fog    ? "the scene has no fog"
            : phong ? "Phong fogs each fragment at its own distance"
                    : "",
            [](render::Request& r) { r.raster.fogInterpolation = render::FogInterpolation::Factor; });
  addScene("fog-distance",
           st.fog.distance == FogDistance::EyePlane ? "radial fog distance instead of eye-plane |z|"
                                                    : "eye-plane |z| fog distance instead of radial",
           fog ? "" : "the scene has no fog", [&scene] {
             return withState(scene, [](SceneState& s) {
               s.fog.distance =
                   s.fog.distance == FogDistance::EyePlane ? FogDistance::Radial : FogDistance::EyePlane;
             });
           });
  add("flipped-rows", "the image upside down (glReadPixels' bottom-first rows written top-first)", "",
      [&correct] {
        Image img = correct;
        compare::flipRows(img);
        return img;
      });
  add("srgb-encoded", "the output sRGB-encoded (GL_FRAMEBUFFER_SRGB or a display transform)", "", [&correct] {
    Image img = correct;
    compare::encodeSrgb(img);
    return img;
  });
  addSwitch("edge-ownership", "the other owner of samples on shared edges (right and top edges)", "",
            [](render::Request& r) { r.raster.ownership = render::EdgeOwnership::RightTop; });

  // The transforms an application gets wrong.
  addScene(
      "light-world-space",
      "light positions and spot directions in world coordinates taken as eye coordinates (glLightfv "
      "before the view matrix was loaded)",
      !lit ? "no light, or lighting off"
      : !worldSpaceMovesLights(scene)
          ? "world and eye coordinates give every light the same position and direction here (the camera's "
            "frame is the identity, or only translates directional lights)"
          : "",
      [&scene] {
        Scene s = scene;
        moveLightsToWorld(scene.camera.worldFromEye, s.lights, s.areaLights);
        return s;
      });
  addScene("normals-inverted", "every normal negated (vertex and facet normals)",
           lit ? "" : "no light, or lighting off", [&scene] {
             Scene s = scene;
             for (Mesh& m : s.meshes) {
               for (glm::dvec3& n : m.normalsEye) n = -n;
               for (glm::dvec3& n : m.facetNormalsEye) n = -n;
             }
             return s;
           });
  addScene("normal-matrix-modelview",
           "normals carried by the modelview's upper 3x3 instead of its inverse transpose",
           !lit ? "no light, or lighting off"
           : std::none_of(scene.meshes.begin(), scene.meshes.end(),
                          [&](const Mesh& m) { return modelviewChangesNormals(m, st.normalize); })
               ? "no mesh's normals change: every modelview is a rotation and a uniform scale (of 1 unless "
                 "normals are renormalised), or the mesh has facet normals only"
               : "",
           [&scene] { return normalsByModelview(scene); });

  // A term of the lighting model left out (GL 2.1 §2.14.1), each only where the scene has it.
  const std::string lightingOff = "lighting is off";
  addScene("dropped-term.global-ambient", "the light model's ambient (GL_LIGHT_MODEL_AMBIENT) left out",
           !st.lighting                        ? lightingOff
           : !nonZeroRgb(st.lightModelAmbient) ? "the scene's global ambient is 0"
           : !anyMaterialHas(scene, [](const MaterialFace& f) { return nonZeroRgb(f.ambient); },
                             {ColorMaterialMode::Ambient, ColorMaterialMode::AmbientAndDiffuse})
               ? "no material reflects ambient light"
               : "",
           [&scene] {
             return withState(scene, [](SceneState& s) { s.lightModelAmbient = {0.0, 0.0, 0.0, 1.0}; });
           });
  addScene("dropped-term.emission", "the material's emission left out",
           !st.lighting ? lightingOff
           : !anyMaterialHas(scene, [](const MaterialFace& f) { return nonZeroRgb(f.emission); },
                             {ColorMaterialMode::Emission})
               ? "no material emits"
               : "",
           [&scene] {
             Scene s = scene;
             for (Material& m : s.materials)
               for (MaterialFace* f : {&m.front, &m.back}) f->emission = {0.0, 0.0, 0.0, f->emission.w};
             // Colour material that tracks emission writes only the emission: without it, the
             // material's emission (now 0) is used.
             if (s.state.colorMaterial.mode == ColorMaterialMode::Emission)
               s.state.colorMaterial.enabled = false;
             return s;
           });
  // An area light's emulation lights are positional, with its point light's parameters.
  const bool anyAttenuated =
      std::any_of(
          scene.lights.begin(), scene.lights.end(),
          [](const Light& l) { return l.isPositional() && l.attenuation != glm::dvec3(1.0, 0.0, 0.0); }) ||
      std::any_of(scene.areaLights.begin(), scene.areaLights.end(),
                  [](const AreaLight& a) { return a.pointLight.attenuation != glm::dvec3(1.0, 0.0, 0.0); });
  addScene("dropped-term.attenuation",
           "distance attenuation left out (constant 1, no linear or quadratic term)",
           !lit             ? "no light, or lighting off"
           : !anyAttenuated ? "no point or spot light is attenuated (every one has 1, 0, 0)"
                            : "",
           [&scene] { return withLights(scene, [](Light& l) {
                        l.attenuation = {1.0, 0.0, 0.0};
                      }); });
  addScene("dropped-term.spot-exponent", "the spot exponent left out (0: light even across the cone)",
           !lit ? "no light, or lighting off"
           : !anyLight(scene, [](const Light& l) { return l.hasSpot() && l.spotExponent != 0.0; })
               ? "no spot light has an exponent"
               : "",
           [&scene] { return withLights(scene, [](Light& l) { l.spotExponent = 0.0; }); });
  addScene("dropped-term.specular", "the specular term left out",
           !lit                                       ? "no light, or lighting off"
           : !featuresOf(scene).has(kFeatureSpecular) ? "no light and material both have a specular colour"
                                                      : "",
           [&scene] {
             return withLights(scene, [](Light& l) { l.specular = {0.0, 0.0, 0.0, l.specular.w}; });
           });

  const int lights = glLightCount(scene);
  for (int n = 1; n <= kMaxLightCountEntry; ++n) {
    const std::string count = std::to_string(lights) + (lights == 1 ? " light" : " lights");
    addScene(
        "light-count.first-" + std::to_string(n),
        "only the first " + std::to_string(n) + (n == 1 ? " light" : " lights") + " of " + count + " drawn",
        !st.lighting  ? lightingOff
        : n >= lights ? "the scene has " + count
                      : "",
        [&scene, n] { return firstLights(scene, n); });
  }
  return list;
}

}  // namespace

const char* diagnosisStatusName(DiagnosisStatus s) {
  switch (s) {
    case DiagnosisStatus::Diagnosed: return "diagnosed";
    case DiagnosisStatus::NotEnoughEvidence: return "not-enough-evidence";
    case DiagnosisStatus::Unexplained: return "unexplained";
  }
  return "?";
}

std::vector<std::string> catalogueIds() {
  std::vector<std::string> ids{"screen-space-interpolation",
                               "other-triangulation",
                               "flat-vs-smooth",
                               "provoking-vertex",
                               "normalize",
                               "viewer",
                               "two-sided",
                               "specular-model",
                               "per-fragment-lighting",
                               "fog-factor",
                               "fog-distance",
                               "flipped-rows",
                               "srgb-encoded",
                               "edge-ownership",
                               "light-world-space",
                               "normals-inverted",
                               "normal-matrix-modelview",
                               "dropped-term.global-ambient",
                               "dropped-term.emission",
                               "dropped-term.attenuation",
                               "dropped-term.spot-exponent",
                               "dropped-term.specular"};
  for (int n = 1; n <= kMaxLightCountEntry; ++n) ids.push_back("light-count.first-" + std::to_string(n));
  return ids;
}

void validateDiagnosisRule(const DiagnosisRule& rule) {
  if (rule.minSupport < 1)
    throw InputError("", "--min-support",
                     "must be at least 1 pixel (a diagnosis rests on pixels it explains)");
  if (!(rule.minConsistency >= 0.0 && rule.minConsistency <= 1.0))
    throw InputError("", "minimum consistency", "must be a fraction from 0 to 1");
}

Diagnosis diagnose(const Scene& scene, const SceneReloader& reload, const EnvelopeOptions& options,
                   const Image& image, const Verdict& verdict, const Image& correct,
                   const DiagnosisRule& rule) {
  validateDiagnosisRule(rule);
  const auto start = std::chrono::steady_clock::now();
  Diagnosis d;
  d.violating = verdict.violating;
  d.rule = rule;
  // Too few violating pixels for any entry to rest on: nothing is rendered.
  if (d.violating < rule.minSupport) {
    d.status = DiagnosisStatus::NotEnoughEvidence;
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return d;
  }
  SHADELAB_CHECK_EQ(correct.width(), image.width());
  SHADELAB_CHECK_EQ(correct.height(), image.height());
  EnvelopeOptions quiet = options;
  quiet.progress = false;
  // The rows to draw and score the entries on: the bands (8 rows, the rasterizer's) holding
  // violating pixels; past a quarter of the image's bands (at least 8), an evenly spaced choice
  // of them, so an entry costs its vertex stage and set-up but only part of its scan
  // conversion when the whole image is wrong.
  const int width = image.width(), height = image.height();
  constexpr int kBandRows = 8;
  const int bands = (height + kBandRows - 1) / kBandRows;
  std::vector<long> violatingInBand(std::size_t(bands), 0);
  for (std::size_t i = 0; i < verdict.excess.size(); ++i)
    if (verdict.excess[i] > 0.0f) {
      const int glRow = height - 1 - int(i / std::size_t(width));
      ++violatingInBand[std::size_t(glRow / kBandRows)];
    }
  std::vector<int> withViolations, without;
  for (int b = 0; b < bands; ++b)
    (violatingInBand[std::size_t(b)] > 0 ? withViolations : without).push_back(b);
  // Evenly spaced picks of at most n of `from`.
  auto spread = [](const std::vector<int>& from, std::size_t n, std::vector<int>& to) {
    if (from.size() <= n) {
      to.insert(to.end(), from.begin(), from.end());
      return;
    }
    for (std::size_t k = 0; k < n; ++k) to.push_back(from[k * from.size() / n]);
  };
  // The violating bands, at most a quarter of the image's (at least 8); and, for each entry's
  // consistency (an entry that changes the image elsewhere and agrees with it only where it is
  // wrong is a chance match), half as many of the other bands.
  const std::size_t maxBands = std::size_t(std::max(8, (bands + 3) / 4));
  std::vector<int> chosen;
  spread(withViolations, maxBands, chosen);
  spread(without, std::max<std::size_t>(2, maxBands / 2), chosen);
  std::vector<char> rows(std::size_t(height), 0);
  for (int b : chosen) {
    d.examinedViolating += violatingInBand[std::size_t(b)];
    for (int glRow = b * kBandRows; glRow < std::min(height, (b + 1) * kBandRows); ++glRow)
      rows[std::size_t(height - 1 - glRow)] = 1;
  }
  d.rows = height;
  d.examinedRows = int(std::count(rows.begin(), rows.end(), char(1)));
  if (d.examinedRows < height) quiet.onlyRows = rows;
  const std::vector<std::uint8_t> correctCodes = codesOf(correct, rows), imageCodes = codesOf(image, rows);
  std::vector<Candidate> list = candidates(scene, reload, quiet, correct);

  // The request switches first, in one call; then every other entry as it comes.
  std::vector<RequestSwitch> switches;
  for (const Candidate& c : list)
    if (c.notApplicable.empty() && c.requestSwitch) switches.push_back(c.requestSwitch);
  std::vector<Image> switched = renderRequestSwitches(scene, quiet, switches);
  std::size_t nextSwitched = 0;

  std::vector<Explanation> ranked, others;
  for (Candidate& c : list) {
    Explanation e;
    e.entry = c.entry;
    if (!c.notApplicable.empty()) {
      e.status = EntryStatus::NotApplicable;
      e.note = c.notApplicable;
      others.push_back(e);
      continue;
    }
    std::vector<std::uint8_t> variant;
    if (c.requestSwitch) {
      variant = codesOf(switched[nextSwitched], rows);
      switched[nextSwitched++] = Image();
    } else {
      variant = codesOf(c.image(), rows);
    }
    ++d.renders;
    const Counts counts = score(variant, correctCodes, imageCodes, verdict.excess, width, rows);
    e.explained = counts.explained;
    e.differing = counts.differing;
    e.agreeing = counts.agreeing;
    if (e.differing == 0) {
      e.status = EntryStatus::Indistinguishable;
      e.note = d.examinedRows < d.rows ? "changes no pixel of the rows examined"
                                       : "changes no pixel of this scene";
      others.push_back(e);
      continue;
    }
    e.fraction = d.examinedViolating ? double(e.explained) / double(d.examinedViolating) : 0.0;
    e.consistency = double(e.agreeing) / double(e.differing);
    e.supported = e.explained >= rule.minSupport && e.consistency >= rule.minConsistency;
    ranked.push_back(e);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Explanation& a, const Explanation& b) {
    if (a.supported != b.supported) return a.supported;
    return a.fraction > b.fraction;
  });
  long mostExplained = 0;
  for (const Explanation& e : ranked) mostExplained = std::max(mostExplained, e.explained);
  if (!ranked.empty() && ranked.front().supported)
    d.status = DiagnosisStatus::Diagnosed;
  else if (mostExplained > 0 && mostExplained < rule.minSupport)
    d.status = DiagnosisStatus::NotEnoughEvidence;
  else
    d.status = DiagnosisStatus::Unexplained;
  d.ranked = ranked;
  d.ranked.insert(d.ranked.end(), others.begin(), others.end());
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

namespace {

std::string plural(long n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "'screen space interpolation'", "'dropped term: emission'".
std::string displayName(const std::string& id) {
  std::string name;
  for (char c : id) {
    if (c == '-')
      name += ' ';
    else if (c == '.')
      name += ": ";
    else
      name += c;
  }
  return "'" + name + "'";
}

std::string entryLine(const Explanation& e) {
  char line[768];
  std::snprintf(
      line, sizeof line,
      "%5.1f%% of the violating pixels match %s (%s): %s, agreeing at %.1f%% of the %s it changes\n",
      100.0 * e.fraction, displayName(e.entry.id).c_str(), e.entry.description.c_str(),
      plural(e.explained, "pixel", "pixels").c_str(), 100.0 * e.consistency,
      plural(e.differing, "pixel", "pixels").c_str());
  return line;
}

}  // namespace

std::string describe(const Diagnosis& d, int top) {
  char line[512];
  const DiagnosisRule& rule = d.rule;
  std::snprintf(line, sizeof line,
                "at least %s explained and agreement at %.0f%% of the pixels the entry changes",
                plural(rule.minSupport, "pixel", "pixels").c_str(), 100.0 * rule.minConsistency);
  const std::string ruleText = line;
  std::string s;
  switch (d.status) {
    case DiagnosisStatus::Diagnosed: s += "  diagnosed (" + ruleText + "):\n"; break;
    case DiagnosisStatus::NotEnoughEvidence: {
      long most = 0;
      for (const Explanation& e : d.ranked)
        if (e.status == EntryStatus::Ranked) most = std::max(most, e.explained);
      if (d.violating < rule.minSupport)
        std::snprintf(
            line, sizeof line,
            "  not enough evidence to diagnose: %s, a diagnosis needs at least %ld (--min-support); the "
            "catalogue was not rendered\n",
            plural(d.violating, "violating pixel", "violating pixels").c_str(), rule.minSupport);
      else
        std::snprintf(
            line, sizeof line,
            "  not enough evidence to diagnose: no entry explains more than %s of the %ld violating "
            "pixels, a diagnosis needs at least %ld (--min-support)\n",
            plural(most, "pixel", "pixels").c_str(), d.violating, rule.minSupport);
      s += line;
      break;
    }
    case DiagnosisStatus::Unexplained:
      s += "  unexplained: no catalogue entry explains the " +
           plural(d.violating, "violating pixel", "violating pixels") + " with " + ruleText + "\n";
      break;
  }
  if (d.examinedRows > 0 && d.examinedRows < d.rows) {
    std::snprintf(line, sizeof line,
                  "  (the catalogue drawn and scored on %d of the %d rows, bands of 8 spread over the image "
                  "holding %ld of the %ld violating pixels)\n",
                  d.examinedRows, d.rows, d.examinedViolating, d.violating);
    s += line;
  }
  int shown = 0;
  bool belowShown = false;
  for (const Explanation& e : d.ranked) {
    if (e.status != EntryStatus::Ranked || shown >= top) break;
    if (e.explained == 0) continue;
    if (!e.supported && !belowShown) {
      s += d.status == DiagnosisStatus::Diagnosed ? "  other matches, below the rule:\n"
                                                  : "  the closest entries, not a diagnosis:\n";
      belowShown = true;
    }
    s += "    " + entryLine(e);
    ++shown;
  }
  if (shown == 0 && !d.ranked.empty())
    s += "    no catalogue entry matches a violating pixel (see --json for every entry)\n";
  return s;
}

}  // namespace shadelab::verify
