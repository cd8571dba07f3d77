#include "src/analysis/verify/catalogue.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <tbb/parallel_for.h>

#include "src/analysis/compare/image_inputs.h"
#include "src/core/math/vecmath.h"

namespace shadelab::verify {

namespace {

struct Candidate {
  CatalogueEntry entry;
  std::string notApplicable;     // non-empty: not rendered, and why
  std::function<Image()> image;  // the entry's render
};

// The 8-bit codes of an image's R, G, B, pixel by pixel.
std::vector<std::uint8_t> codesOf(const Image& img) {
  std::vector<std::uint8_t> codes(std::size_t(img.width()) * std::size_t(img.height()) * 3);
  tbb::parallel_for(0, img.height(), [&](int y) {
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

Scene withState(const Scene& scene, const std::function<void(SceneState&)>& change) {
  Scene s = scene;
  change(s.state);
  return s;
}

bool anyDoubleSided(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [&](const Mesh& m) { return materialOf(scene, m).doubleSided; });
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
  auto renderScene = [o](const Scene& s, const std::function<void(render::Request&)>& change) {
    render::Request r = envelopeRequest(o, {0.0, 0.0});
    change(r);
    return render::render(s, r).color;
  };
  auto same = [](render::Request&) {};
  std::vector<Candidate> list;
  auto add = [&list](std::string id, std::string description, std::string notApplicable,
                     std::function<Image()> image) {
    list.push_back({{std::move(id), std::move(description)}, std::move(notApplicable), std::move(image)});
  };

  add("screen-space-interpolation",
      "affine (window-space) interpolation instead of perspective-correct (GL 2.1 eq. 3.8)", "",
      [=, &scene, &reload, &correct] {
        return renderScene(
            scene, [](render::Request& r) { r.raster.interpolation = render::Interpolation::Screen; });
      });
  {
    auto other = std::make_shared<Scene>(scene);
    const std::size_t changed = retriangulate(*other, !flat);
    add("other-triangulation", "the other diagonal of each quad (the fan from vertex 1 of each polygon)",
        changed == 0 ? "the scene has no quads or polygons" : "", [=] {
          return renderScene(
              *other, [](render::Request& r) { r.raster.polygons = render::PolygonMode::Triangulate; });
        });
  }
  add("flat-vs-smooth", flat ? "smooth (Gouraud) shading instead of flat" : "flat shading instead of smooth",
      "", [=, &scene, &reload, &correct] {
        return renderScene(scene, [flat](render::Request& r) {
          r.method = flat ? render::Method::Gouraud : render::Method::Flat;
        });
      });
  const bool first = st.provokingVertex == ProvokingVertex::First;
  add("provoking-vertex",
      first ? "the last vertex as provoking vertex instead of the first"
            : "the first vertex as provoking vertex instead of the last",
      !flat     ? "only flat shading takes the provoking vertex's colour"
      : !reload ? "needs the scene file (reloaded with the other provoking vertex)"
                : "",
      [=, &scene, &reload] {
        const Scene s = reload([first](SceneState& state) {
          state.provokingVertex = first ? ProvokingVertex::Last : ProvokingVertex::First;
        });
        return renderScene(s, same);
      });
  add("normalize",
      st.normalize ? "normals not renormalised (GL_NORMALIZE off)" : "normals renormalised (GL_NORMALIZE on)",
      !st.lighting ? "lighting is off"
      : !reload    ? "needs the scene file (reloaded with normalize toggled)"
                   : "",
      [=, &scene, &reload, &correct] {
        const bool normalize = st.normalize;
        const Scene s = reload([normalize](SceneState& state) { state.normalize = !normalize; });
        return renderScene(s, same);
      });
  add("viewer",
      st.localViewer ? "an infinite viewer instead of the local one"
                     : "a local viewer instead of the infinite one",
      lit ? "" : "no light, or lighting off", [=, &scene, &reload, &correct] {
        return renderScene(withState(scene, [](SceneState& s) { s.localViewer = !s.localViewer; }), same);
      });
  add("two-sided",
      st.twoSide ? "one-sided lighting instead of two-sided" : "two-sided lighting instead of one-sided",
      !lit                     ? "no light, or lighting off"
      : !anyDoubleSided(scene) ? "no double-sided material shows a back face"
                               : "",
      [=, &scene, &reload, &correct] {
        return renderScene(withState(scene, [](SceneState& s) { s.twoSide = !s.twoSide; }), same);
      });
  add("specular-model",
      st.specular == SpecularModel::Blinn ? "Phong's reflection vector instead of Blinn's half vector"
                                          : "Blinn's half vector instead of Phong's reflection vector",
      lit ? "" : "no light, or lighting off", [=, &scene, &reload, &correct] {
        return renderScene(withState(scene,
                                     [](SceneState& s) {
                                       s.specular = s.specular == SpecularModel::Blinn ? SpecularModel::Phong
                                                                                       : SpecularModel::Blinn;
                                     }),
                           same);
      });
  add("per-fragment-lighting",
      phong ? "per-vertex (Gouraud) lighting instead of per-fragment"
            : "per-fragment (Phong) lighting instead of per-vertex",
      flat           ? "flat shading lights once per primitive"
      : !st.lighting ? "lighting is off"
                     : "",
      [=, &scene, &reload, &correct] {
        return renderScene(scene, [phong](render::Request& r) {
          r.method = phong ? render::Method::Gouraud : render::Method::Phong;
        });
      });
  add("fog-factor", "the fog factor interpolated instead of the fog coordinate (GL 2.1 §3.10)",
      !fog    ? "the scene has no fog"
      : phong ? "Phong fogs each fragment at its own distance"
              : "",
      [=, &scene, &reload, &correct] {
        return renderScene(
            scene, [](render::Request& r) { r.raster.fogInterpolation = render::FogInterpolation::Factor; });
      });
  add("fog-distance",
      st.fog.distance == FogDistance::EyePlane ? "radial fog distance instead of eye-plane |z|"
                                               : "eye-plane |z| fog distance instead of radial",
      fog ? "" : "the scene has no fog", [=, &scene, &reload, &correct] {
        return renderScene(withState(scene,
                                     [](SceneState& s) {
                                       s.fog.distance = s.fog.distance == FogDistance::EyePlane
                                                            ? FogDistance::Radial
                                                            : FogDistance::EyePlane;
                                     }),
                           same);
      });
  add("flipped-rows", "the image upside down (glReadPixels' bottom-first rows written top-first)", "",
      [=, &scene, &reload, &correct] {
        Image img = correct;
        compare::flipRows(img);
        return img;
      });
  add("srgb-encoded", "the output sRGB-encoded (GL_FRAMEBUFFER_SRGB or a display transform)", "",
      [=, &scene, &reload, &correct] {
        Image img = correct;
        compare::encodeSrgb(img);
        return img;
      });
  add("edge-ownership", "the other owner of samples on shared edges (right and top edges)", "",
      [=, &scene, &reload, &correct] {
        return renderScene(scene,
                           [](render::Request& r) { r.raster.ownership = render::EdgeOwnership::RightTop; });
      });
  return list;
}

}  // namespace

std::vector<std::string> catalogueIds() {
  return {"screen-space-interpolation",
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
          "edge-ownership"};
}

Diagnosis diagnose(const Scene& scene, const SceneReloader& reload, const EnvelopeOptions& options,
                   const Image& image, const Verdict& verdict, const Image& correct) {
  const auto start = std::chrono::steady_clock::now();
  Diagnosis d;
  d.violating = verdict.violating;
  const int w = image.width(), h = image.height();
  EnvelopeOptions quiet = options;
  quiet.progress = false;
  const std::vector<std::uint8_t> correctCodes = codesOf(correct), imageCodes = codesOf(image);
  std::vector<Explanation> ranked, others;
  for (Candidate& c : candidates(scene, reload, quiet, correct)) {
    Explanation e;
    e.entry = c.entry;
    if (!c.notApplicable.empty()) {
      e.status = EntryStatus::NotApplicable;
      e.note = c.notApplicable;
      others.push_back(e);
      continue;
    }
    const std::vector<std::uint8_t> variant = codesOf(c.image());
    ++d.renders;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::uint8_t* v = &variant[3 * i];
      if (!within1(v, &correctCodes[3 * i])) ++e.differing;
      if (verdict.excess[i] > 0.0f && within1(v, &imageCodes[3 * i])) ++e.explained;
    }
    if (e.differing == 0) {
      e.status = EntryStatus::Indistinguishable;
      e.note = "changes no pixel of this scene";
      others.push_back(e);
      continue;
    }
    e.fraction = d.violating ? double(e.explained) / double(d.violating) : 0.0;
    ranked.push_back(e);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Explanation& a, const Explanation& b) { return a.fraction > b.fraction; });
  d.ranked = ranked;
  d.ranked.insert(d.ranked.end(), others.begin(), others.end());
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

std::string describe(const Diagnosis& d, int top) {
  std::string s;
  int shown = 0;
  char line[512];
  for (const Explanation& e : d.ranked) {
    if (e.status != EntryStatus::Ranked || shown >= top || e.explained == 0) break;
    std::string name = e.entry.id;
    std::replace(name.begin(), name.end(), '-', ' ');
    std::snprintf(line, sizeof line, "  %5.1f%% of the violating pixels match '%s' (%s)\n",
                  100.0 * e.fraction, name.c_str(), e.entry.description.c_str());
    s += line;
    ++shown;
  }
  if (shown == 0) s += "  no catalogue entry explains the violating pixels (see --json for every entry)\n";
  return s;
}

}  // namespace shadelab::verify
