// Step 3a of the loader (gltf_loader.h): the accessors of every mesh a drawn node uses,
// decoded once into model-space arrays and checked (finite numbers, indices in range, element
// counts per mode, polygons planar and convex: gltf_polygon.h), with triangles of modes 4, 5
// and 6 expanded with GL's winding and provoking vertex; and a warning for a non-finite float
// in a mesh no node draws.
//
// What this does not do: transform anything (gltf_assemble.cpp), or read the bytes themselves
// (gltf_container.cpp, gltf_accessor.h).
#include "src/core/scene/gltf_loader_state.h"

#include <algorithm>
#include <cmath>

#include "src/core/scene/gltf_polygon.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::gltf {

namespace {

// The triangles of mode 4, 5 or 6 over the element sequence, wound as GL draws them
// (GL 2.1 §2.6.1: a strip's odd triangles turned round). GL 2.1 table 2.12: the last vertex of
// each triangle (i + 2 of strips and fans), or with provokingVertex "first": the first of an
// independent triangle, vertex i of a strip, vertex i + 1 of a fan. `provoking` is the corner
// of v[] that holds it.
std::vector<Triangle> trianglesOf(int mode, const std::vector<std::uint32_t>& seq, bool first) {
  const std::size_t n = seq.size();
  std::vector<Triangle> out;
  out.reserve(mode == 4 ? n / 3 : n - 2);
  if (mode == 4) {
    for (std::size_t i = 0; i + 2 < n; i += 3)
      out.push_back({{seq[i], seq[i + 1], seq[i + 2]}, first ? 0u : 2u});
  } else if (mode == 5) {
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (i % 2 == 0)
        out.push_back({{seq[i], seq[i + 1], seq[i + 2]}, first ? 0u : 2u});
      else
        out.push_back({{seq[i + 1], seq[i], seq[i + 2]}, first ? 1u : 2u});
    }
  } else {
    for (std::size_t i = 0; i + 2 < n; ++i)
      out.push_back({{seq[0], seq[i + 1], seq[i + 2]}, first ? 1u : 2u});
  }
  return out;
}

}  // namespace

void Loader::decodeAll() {
  const JsonNode meshes = root()["meshes"];
  local_.resize(meshes.arraySizeIfPresent());
  for (const MeshInstance& inst : instances_) {
    auto& prims = local_[inst.mesh];
    if (!prims.empty()) continue;
    const std::size_t np = meshes[inst.mesh]["primitives"].arraySizeIfPresent();
    for (std::size_t p = 0; p < np; ++p) prims.push_back(decodePrimitive(inst.mesh, p));
  }
}

// The Khronos glTF validator reports a non-finite float in any accessor. Those of the drawn
// meshes are refused where they are decoded; those of meshes no drawn node uses change no
// image, so they are a warning (one per accessor) naming the accessor, not a refusal.
void Loader::warnNonFiniteInUndrawnMeshes() {
  const JsonNode meshes = root()["meshes"];
  std::vector<bool> seen(layout_.accessors.size(), false);
  const auto attributesOf = [&](std::size_t m, auto&& visit) {
    for (std::size_t p = 0, np = meshes[m]["primitives"].arraySizeIfPresent(); p < np; ++p) {
      const JsonNode attrs = meshes[m]["primitives"][p]["attributes"];
      for (auto it = attrs.raw()->begin(); it != attrs.raw()->end(); ++it) visit(attrs[it.key()]);
    }
  };
  // A drawn mesh's accessors are proved finite (or were refused) already.
  for (std::size_t m = 0; m < local_.size(); ++m)
    if (!local_[m].empty())
      attributesOf(m, [&](const JsonNode& ref) { seen[ref.index(seen.size(), "accessors")] = true; });
  for (std::size_t m = 0; m < local_.size(); ++m) {
    if (!local_[m].empty()) continue;
    attributesOf(m, [&](const JsonNode& ref) {
      const std::size_t a = ref.index(seen.size(), "accessors");
      if (seen[a] || !layout_.accessors[a].isFloat()) return;
      seen[a] = true;
      const std::string& path = layout_.accessors[a].path;
      const std::string notDrawn = " (" + ref.path() + ", a mesh no node of the scene draws)";
      std::vector<double> values;
      try {
        values = gltf::decodeAccessor(layout_, bufferBytes_, a, file_, ref.path());
      } catch (const InputError& e) {
        warn(file_ + ": " + path + notDrawn + " cannot be decoded: " + e.problem());
        return;
      }
      const std::size_t components = std::size_t(std::max(layout_.accessors[a].components, 1));
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i])) {
          warn(file_ + ": " + path + notDrawn + ": element " + std::to_string(i / components) +
               " is not finite (NaN or infinity); glTF requires finite values and other tools refuse "
               "the file: fix the data or remove the mesh");
          return;
        }
    });
  }
}

std::vector<double> Loader::decode(const JsonNode& ref) {
  const std::size_t a = ref.index(layout_.accessors.size(), "accessors");
  return gltf::decodeAccessor(layout_, bufferBytes_, a, file_, ref.path());
}

// A VEC3 accessor (POSITION, NORMAL: checkMeshes proved the type), decoded straight into
// vectors, every number checked finite.
std::vector<glm::dvec3> Loader::decodeVec3(const JsonNode& ref) {
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "glm::dvec3 is three packed doubles");
  const std::size_t a = ref.index(layout_.accessors.size(), "accessors");
  SHADELAB_CHECK_EQ(layout_.accessors[a].components, 3);
  std::vector<glm::dvec3> out(std::size_t(layout_.accessors[a].count));
  double* values = &out.data()->x;
  gltf::decodeAccessorInto(layout_, bufferBytes_, a, values, file_, ref.path());
  requireFinite(values, 3 * out.size(), 3, ref);
  return out;
}

void Loader::requireFinite(const double* values, std::size_t n, std::size_t components, const JsonNode& ref) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))
      ref.fail("element " + std::to_string(i / components) + " of " +
               layout_.accessors[ref.index(layout_.accessors.size(), "accessors")].path +
               " is not finite (NaN or infinity); every number must be finite");
}

void Loader::requireFinite(const std::vector<double>& values, std::size_t components, const JsonNode& ref) {
  requireFinite(values.data(), values.size(), components, ref);
}

// The element sequence of a primitive: its indices, each checked below the vertex count, or
// without indices the vertices in order.
std::vector<std::uint32_t> Loader::elementSequence(const JsonNode& ind, std::size_t vertexCount) {
  std::vector<std::uint32_t> seq;
  if (ind.present()) {
    seq = gltf::decodeUnsigned(layout_, bufferBytes_, ind.index(layout_.accessors.size(), "accessors"), file_,
                               ind.path());
    for (std::size_t i = 0; i < seq.size(); ++i)
      if (!(seq[i] < vertexCount))
        ind.fail("index " + std::to_string(i) + " is " + std::to_string(seq[i]) + ", past the " +
                 std::to_string(vertexCount) + " vertices of POSITION");
  } else {
    seq.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) seq[i] = std::uint32_t(i);
  }
  return seq;
}

LocalPrimitive Loader::decodePrimitive(std::size_t m, std::size_t p) {
  const JsonNode prim = root()["meshes"][m]["primitives"][p];
  const JsonNode attrs = prim["attributes"];
  LocalPrimitive out;

  out.positions = decodeVec3(attrs["POSITION"]);
  const std::size_t vertexCount = out.positions.size();
  if (attrs["NORMAL"].present()) out.normals = decodeVec3(attrs["NORMAL"]);
  if (attrs["COLOR_0"].present()) {
    const JsonNode ref = attrs["COLOR_0"];
    const std::vector<double> col = decode(ref);
    const std::size_t nc = col.size() / vertexCount;
    requireFinite(col, nc, ref);
    glm::dvec4 base(1.0);
    if (prim["material"].present())
      base = materials_[prim["material"].index(materials_.size(), "materials")].baseColorFactor;
    out.colors.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
      const glm::dvec4 c(col[nc * i], col[nc * i + 1], col[nc * i + 2], nc == 4 ? col[nc * i + 3] : 1.0);
      out.colors[i] = base * c;
    }
  }

  const JsonNode ind = prim["indices"];
  const JsonNode countRef = ind.present() ? ind : attrs["POSITION"];
  const int mode = prim["mode"].present() ? int(prim["mode"].unsignedInteger(1000)) : 4;
  const bool first = scene_.state.provokingVertex == ProvokingVertex::First;
  const JsonNode polys = prim["extensions"][gltf::kExtension]["polygons"];
  if (ind.present() && mode == 4 && !polys.present()) {
    // Independent triangles: the indices go straight into them (no sequence in between),
    // checked in the same order, and the counts below fail as they would.
    const std::size_t a = ind.index(layout_.accessors.size(), "accessors");
    const std::size_t n = std::size_t(layout_.accessors[a].count);
    if (n >= 3 && n % 3 == 0) {
      static_assert(sizeof(Triangle) == 4 * sizeof(std::uint32_t), "a Triangle is four 32-bit numbers");
      out.triangles.resize(n / 3);
      gltf::decodeUnsignedInto(layout_, bufferBytes_, a, &out.triangles.data()->v[0], 3, 4, file_,
                               ind.path());
      for (std::size_t t = 0; t < out.triangles.size(); ++t) {
        Triangle& tri = out.triangles[t];
        for (std::size_t c = 0; c < 3; ++c)
          if (!(tri.v[c] < vertexCount))
            ind.fail("index " + std::to_string(3 * t + c) + " is " + std::to_string(tri.v[c]) +
                     ", past the " + std::to_string(vertexCount) + " vertices of POSITION");
        tri.provoking = first ? 0u : 2u;
      }
      return out;
    }
  }
  const std::vector<std::uint32_t> seq = elementSequence(ind, vertexCount);

  const std::size_t n = seq.size();
  const char* modeName = mode == 4 ? "TRIANGLES" : (mode == 5 ? "TRIANGLE_STRIP" : "TRIANGLE_FAN");
  if (n < 3) countRef.fail("has " + std::to_string(n) + " elements; " + modeName + " needs at least 3");
  if (mode == 4 && n % 3 != 0)
    countRef.fail("has " + std::to_string(n) + " elements; TRIANGLES needs a multiple of 3");

  if (polys.present()) {
    decodePolygons(polys, seq, out);
    gltf::validatePolygons(out.positions, out.polygonVertices, out.polygons, polys);
    return out;
  }

  out.triangles = trianglesOf(mode, seq, first);
  return out;
}

// §2.1. The primitive's elements are either the fan triangles of the polygons (what a plain
// glTF viewer draws) or, accepted too, each polygon's vertices listed once in order. The
// two readings coincide only when every polygon is a triangle.
void Loader::decodePolygons(const JsonNode& ref, const std::vector<std::uint32_t>& seq, LocalPrimitive& out) {
  const std::vector<double> counts = decode(ref);
  std::uint64_t sumVertices = 0, sumFan = 0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] < 3)
      ref.fail("polygon " + std::to_string(k) + " has " + std::to_string(std::uint64_t(counts[k])) +
               " vertices; a polygon needs at least 3");
    sumVertices += std::uint64_t(counts[k]);
    sumFan += 3 * (std::uint64_t(counts[k]) - 2);
  }
  const std::uint64_t n = seq.size();
  if (sumFan == n) {
    std::size_t e = 0;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const std::size_t nv = std::size_t(counts[k]);
      Polygon poly;
      poly.first = std::uint32_t(out.polygonVertices.size());
      poly.count = std::uint32_t(nv);
      out.polygonVertices.push_back(seq[e]);
      out.polygonVertices.push_back(seq[e + 1]);
      for (std::size_t t = 0; t + 2 < nv; ++t) {
        const std::size_t at = e + 3 * t;
        if (seq[at] != seq[e] || (t > 0 && seq[at + 1] != seq[at - 1]))
          ref.fail("polygon " + std::to_string(k) + ": triangle " + std::to_string(t) +
                   " of its run is not the next fan triangle (v0, vi, vi+1); write each "
                   "polygon's triangles as its fan");
        out.polygonVertices.push_back(seq[at + 2]);
      }
      out.polygons.push_back(poly);
      e += 3 * (nv - 2);
    }
  } else if (sumVertices == n) {
    std::size_t e = 0;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      Polygon poly;
      poly.first = std::uint32_t(e);
      poly.count = std::uint32_t(counts[k]);
      out.polygons.push_back(poly);
      e += poly.count;
    }
    out.polygonVertices = seq;
  } else {
    ref.fail("the polygon vertex counts sum to " + std::to_string(sumVertices) +
             " (fan triangles: " + std::to_string(sumFan) + " elements), but the primitive has " +
             std::to_string(n) + " elements; the counts must describe its triangles exactly");
  }
}

}  // namespace shadelab::gltf
