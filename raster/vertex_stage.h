// The vertex stage: eye space to clip space, and per-vertex lighting with the shared model.
//
// For flat and Gouraud shading every vertex is lit in eye space by shadeSurfacePoint
// (src/core/shading/surface_shading.h: the one sequence lighting off -> face -> normal ->
// material -> shade -> clamp that the tracer and Phong fragments use too), with the area
// lights emulated by their point lights and no fog (GL fogs fragments). With two-sided lighting
// both colours are computed, as a front-facing and as a back-facing point (the back one with
// -n and the back material); the primitive's window-space facing picks one later (setup.h).
//
// Fog, flat and Gouraud: the fog coordinate c (fogDistance: |z_eye| or the radial distance) is
// computed per vertex and interpolated like any attribute; each fragment then computes its
// factor f = fogFactor(c) and mixes its colour (for flat shading the provoking vertex's colour)
// with the fog colour. This is GL 2.1 §3.10's scheme (the factor is a function of the
// fragment's c) and what Mesa does; interpolating f itself would differ wherever f is not
// linear in c (exp, exp2) or clamps between two vertices (linear past `end`). Phong computes c
// per fragment from the interpolated eye position instead (shading.h).
//
// Phong carries the eye-space position, the normal and the vertex colour (for colour material;
// the unlit colour when lighting is off) to the fragments instead of a lit colour.
//
// What this does not do: texture coordinates, user clip planes, vertex programs.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "raster/rasterizer.h"
#include "raster/scanline.h"
#include "src/core/shading/surface_shading.h"

namespace shadelab::raster {

inline constexpr int kMaxAttributes = 16;

// Where each per-vertex quantity sits in a vertex's attribute array; -1 when not carried.
// One layout for the whole render, chosen from the shading mode and the requested AOVs.
struct AttributeLayout {
  int count = 0;
  int colorFront = -1, colorBack = -1;  // lit (or unlit) colours, 3 each; Gouraud
  int fog = -1;                         // fog coordinate c, 1; flat and Gouraud with fog
  int pEye = -1;                        // eye position, 3; Phong or the depth AOV
  int nEye = -1;                        // eye normal, 3; Phong or the normal AOV
  int vertexColor = -1;                 // vertex colour (or unlit colour), 3; Phong
};

// A vertex in clip space with its attributes: what the clipper interpolates.
struct ClipVertex {
  glm::dvec4 clip{0.0};
  double attr[kMaxAttributes] = {};
};

// The two colours of one vertex (back == front unless two-sided lighting is on).
struct VertexColors {
  glm::dvec3 front{0.0}, back{0.0};
};

class VertexStage {
 public:
  VertexStage(const Scene& scene, const RasterOptions& options);

  const Scene& scene() const { return scene_; }
  const AttributeLayout& layout() const { return layout_; }
  // The scene's lights (area lights emulated), model, materials and fog, for the vertices
  // here and for Phong fragments (shading.h).
  const SurfaceShader<double>& shader() const { return shader_; }
  const gl::FogParams<double>& fog() const { return shader_.fog(); }
  bool fogEnabled() const { return shader_.fogEnabled(); }
  bool lightingEnabled() const { return shader_.lightingEnabled(); }
  Shading shading() const { return options_.shading; }
  // The fog attribute holds the factor f, not the coordinate c (FogInterpolation::Factor).
  bool fogAttributeIsFactor() const { return options_.fogInterpolation == FogInterpolation::Factor; }
  // glTF: a mesh's back faces are culled unless its material is double-sided.
  bool doubleSided(std::size_t mesh) const { return doubleSided_[mesh]; }

  // The lit (or unlit) colours of a vertex at pEye with normal nEye (as given: GL does not
  // renormalise unless the scene asks, which the loader has already applied).
  VertexColors colors(std::size_t mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                      const glm::dvec4& vertexColor) const;

  // The clip-space position of an eye-space point (what vertex() computes first).
  glm::dvec4 clip(const glm::dvec3& pEye) const { return clipFromEye_ * glm::dvec4(pEye, 1.0); }
  // The clip-space vertex with every attribute of the layout.
  ClipVertex vertex(std::size_t mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                    const glm::dvec4& vertexColor) const;

 private:
  const Scene& scene_;
  RasterOptions options_;
  glm::dmat4 clipFromEye_;
  SurfaceShader<double> shader_;
  AttributeLayout layout_;
  std::vector<bool> doubleSided_;
};

// A vertex in window space, as set-up maps it (PrimitiveSetup): snapped position, window depth
// and 1 / w_clip. `inside`: the clip coordinates are finite and inside every clip plane, so a
// primitive made only of such vertices needs no clipping and can use these values as they are.
struct WindowVertex {
  FixedPoint fixed{0, 0};
  double x = 0, y = 0, z = 0, invW = 1;
  bool inside = false;
};

// The vertex stage's results for every vertex of one mesh whose normals are per vertex: then
// every corner of a vertex transforms and shades identically, so each vertex is lit once
// instead of once per triangle corner (about six times fewer lightings on a closed mesh). The
// values are exactly those VertexStage::vertex and ::colors return.
class VertexCache {
 public:
  // Fills the cache for mesh `mesh` (in parallel), or leaves it empty when its normals are per
  // facet (the corners of a vertex then differ).
  void build(const VertexStage& stage, std::size_t mesh);
  // The same in two steps, for a traversal that needs the attributes of only some vertices
  // (the ones drawn into the bands it scans): every vertex's clip position, then, once the
  // caller has chosen (after PrimitiveSetup::mapToWindow), the attributes of the vertices with
  // needed[v] != 0 (all when null). The others' attributes are left unset and must not be read.
  void buildPositions(const VertexStage& stage, std::size_t mesh);
  void shade(const VertexStage& stage, std::size_t mesh, const std::vector<unsigned char>* needed);
  bool empty() const { return stride_ == 0; }
  ClipVertex vertex(std::uint32_t v) const {
    ClipVertex out;
    const double* d = &data_[std::size_t(v) * stride_];
    out.clip = {d[0], d[1], d[2], d[3]};
    for (std::size_t i = 4; i < stride_; ++i) out.attr[i - 4] = d[i];
    return out;
  }
  // The cached row of vertex v: clip x, y, z, w, then the layout's attributes (as a
  // ClipVertex stores them), without the copy vertex() makes.
  const double* row(std::uint32_t v) const { return &data_[std::size_t(v) * stride_]; }
  // Flat shading only (empty otherwise).
  const VertexColors& colors(std::uint32_t v) const { return colors_[v]; }
  std::size_t size() const { return stride_ ? size_ : 0; }

  // Each vertex mapped to window space once (PrimitiveSetup::mapToWindow fills it), instead of
  // once per triangle corner; empty until then.
  bool hasWindow() const { return !window_.empty(); }
  const WindowVertex& window(std::uint32_t v) const { return window_[v]; }
  std::vector<WindowVertex>& windowVertices() { return window_; }

 private:
  std::size_t stride_ = 0, size_ = 0;
  std::unique_ptr<double[]> data_;  // size_ rows of stride_ (not value-initialised: build writes all)
  std::size_t capacity_ = 0;
  std::vector<VertexColors> colors_;
  std::vector<WindowVertex> window_;
};

// The vertex colour of vertex v of a mesh (opaque white when it has none).
inline glm::dvec4 vertexColorOf(const Mesh& mesh, std::uint32_t v) {
  return mesh.hasVertexColors() ? mesh.colors[v] : glm::dvec4(1.0);
}

}  // namespace shadelab::raster
