// Step 3b of the loader (gltf_loader.h): the node tree walked into world transforms, the
// camera chosen (by name, the first depth-first, or a framing default), and the decoded
// meshes and the lights flattened into its eye space; mirrored nodes rewound so front faces
// stay counter-clockwise (glTF), bilinear surface cages checked on the flattened triangles.
//
// What this does not do: read or check JSON beyond the paths its messages name
// (gltf_validate.cpp), or decode accessors (gltf_decode.cpp).
#include "src/core/scene/gltf_loader_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "src/core/util/error.h"

namespace shadelab::gltf {

// The positions and normals of a mesh in eye space, by its eyeFromModel and normalEyeFromModel
// (set before), normals renormalised when the scene state's `normalize` says so (GL_NORMALIZE).
// Shared by the glTF and the mesh-file paths; a position that overflows is an InputError.
// (Transformed in place: the caller hands its model-space arrays over.)
void placeInEyeSpace(Mesh& mesh, std::vector<glm::dvec3> positions, std::vector<glm::dvec3> normals,
                     bool normalize, const std::string& file, const std::string& where,
                     const std::string& overflow) {
  for (glm::dvec3& q : positions) {
    q = transformPoint(mesh.eyeFromModel, q);
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      throw InputError(file, where, overflow);
  }
  mesh.positionsEye = std::move(positions);
  for (glm::dvec3& n : normals) {
    const glm::dvec3 ne = transformNormal(mesh.normalEyeFromModel, n);
    n = normalize ? normalizeOrZero(ne) : ne;
  }
  mesh.normalsEye = std::move(normals);
}

// §1: no camera in the file. A 45-degree perspective camera on +Z of the world bounding box
// [lo, hi], looking down -Z at its centre, far enough back that the box's bounding sphere fits
// both the vertical and the horizontal field of view. `message` says so, for a warning.
Camera framingCamera(const glm::dvec3& lo, const glm::dvec3& hi, const Viewport& viewport,
                     std::string& message) {
  const glm::dvec3 center = 0.5 * (lo + hi);
  double radius = 0.5 * glm::length(hi - lo);
  if (!(radius > 0.0) || !std::isfinite(radius)) radius = 1.0;
  Camera cam;
  cam.name = "default";
  cam.isDefault = true;
  cam.projection = Camera::Projection::Perspective;
  cam.yfovRadians = 45.0 * 3.14159265358979323846 / 180.0;
  cam.aspectRatio = 0.0;
  const double aspect = viewport.aspect();
  const double halfY = cam.yfovRadians / 2;
  const double halfX = std::atan(std::tan(halfY) * aspect);
  const double distance = radius / std::sin(std::min(halfX, halfY));
  cam.znear = std::max(distance - radius, distance * 1e-3) * 0.5;
  cam.zfar = std::numeric_limits<double>::infinity();
  const glm::dvec3 eye = center + glm::dvec3(0.0, 0.0, distance);
  cam.worldFromEye = glm::dmat4(1.0);
  cam.worldFromEye[3] = glm::dvec4(eye, 1.0);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "the file has no camera; using a default perspective camera (yfov 45 degrees) at "
                "(%.6g, %.6g, %.6g) looking down -Z at the bounding box centre (%.6g, %.6g, %.6g)",
                eye.x, eye.y, eye.z, center.x, center.y, center.z);
  message = buf;
  return cam;
}

// Depth-first, pre-order, children in order (the camera rule of §1). Iterative so that a
// deep chain of nodes cannot exhaust the stack; each node has one parent and roots have
// none, so every node is met at most once.
void Loader::traverse(const std::vector<std::size_t>& roots) {
  std::vector<NodeAt> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    const NodeAt at = stack.back();
    stack.pop_back();
    const NodeInfo& n = nodes_[at.node];
    const glm::dmat4 world = at.worldFromNode * n.parentFromNode;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(world[c][r]))
          throw InputError(file_, idx("nodes", at.node),
                           "its world transform overflows to a non-finite number; reduce the "
                           "scales along its node path");
    if (n.mesh >= 0) instances_.push_back({at.node, std::size_t(n.mesh), world});
    if (n.camera >= 0) cameraNodes_.push_back({at.node, world});
    if (n.light >= 0) lightNodes_.push_back({at.node, world});
    if (n.areaLight) areaNodes_.push_back({at.node, world});
    for (auto it = n.children.rbegin(); it != n.children.rend(); ++it) stack.push_back({*it, world});
  }
}

std::string Loader::nodeLabel(std::size_t i) const {
  return nodes_[i].name.empty() ? idx("nodes", i) : inQuotes(nodes_[i].name) + " (" + idx("nodes", i) + ")";
}

void Loader::chooseCamera() {
  std::optional<NodeAt> chosen;
  if (!options_.cameraName.empty()) {
    for (const NodeAt& c : cameraNodes_)
      if (nodes_[c.node].name == options_.cameraName) {
        chosen = c;
        break;
      }
    if (!chosen) {
      std::string names;
      for (const NodeAt& c : cameraNodes_)
        names += (names.empty() ? "" : ", ") + inQuotes(nodes_[c.node].name);
      throw InputError(
          file_, "nodes",
          "no camera node is named " + inQuotes(options_.cameraName) +
              (names.empty() ? "; the scene has no camera nodes" : "; the camera nodes are: " + names));
    }
  } else if (!cameraNodes_.empty()) {
    chosen = cameraNodes_.front();
  }
  if (!chosen) {
    defaultCamera();
    return;
  }
  const NodeInfo& node = nodes_[chosen->node];
  Camera cam = cameras_[std::size_t(node.camera)];
  cam.name = node.name.empty() ? idx("nodes", chosen->node) : node.name;
  cam.worldFromEye = rigidFrame(chosen->worldFromNode, chosen->node);
  if (cam.projection == Camera::Projection::Perspective && cam.aspectRatio > 0.0 &&
      std::abs(cam.aspectRatio - options_.viewport.aspect()) > 1e-6 * options_.viewport.aspect()) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "camera aspectRatio %.6g differs from the image's %dx%d (%.6g); "
                  "using the camera's (the image is stretched, as GL would)",
                  cam.aspectRatio, options_.viewport.width, options_.viewport.height,
                  options_.viewport.aspect());
    warn(file_ + ": " + idx("cameras", std::size_t(node.camera)) + ": " + buf);
  }
  scene_.camera = cam;
  scene_.cameraSource = idx("cameras", std::size_t(node.camera));
  eyeFromWorld_ = glm::inverse(cam.worldFromEye);
}

// The camera node's rotation and translation. glTF camera nodes carry no scale; if one does,
// its scale (and any shear) is dropped with a warning rather than distorting eye space.
glm::dmat4 Loader::rigidFrame(const glm::dmat4& w, std::size_t node) {
  glm::dvec3 x(w[0]), y(w[1]), z(w[2]);
  const double lx = glm::length(x), ly = glm::length(y), lz = glm::length(z);
  if (!(lx > 1e-12 && ly > 1e-12 && lz > 1e-12))
    throw InputError(file_, idx("nodes", node),
                     "the camera node's world transform has a zero scale; a camera needs a "
                     "rotation and translation only");
  const glm::dvec3 xn = x / lx;
  const glm::dvec3 yn = glm::normalize(y - glm::dot(y, xn) * xn);
  const glm::dvec3 zn = glm::cross(xn, yn);
  const double tol = 1e-6;
  if (std::abs(lx - 1) > tol || std::abs(ly - 1) > tol || std::abs(lz - 1) > tol ||
      std::abs(glm::dot(x, y)) > tol || glm::dot(zn, z / lz) < 1 - tol)
    warn(file_ + ": camera node " + nodeLabel(node) +
         " has scale, shear or a mirror in its world transform; shadelab uses only its rotation "
         "and translation (glTF camera nodes have no scale)");
  glm::dmat4 r(1.0);
  r[0] = glm::dvec4(xn, 0.0);
  r[1] = glm::dvec4(yn, 0.0);
  r[2] = glm::dvec4(zn, 0.0);
  r[3] = glm::dvec4(glm::dvec3(w[3]), 1.0);
  return r;
}

// The world bounding box of every drawn vertex.
std::pair<glm::dvec3, glm::dvec3> Loader::worldBounds() const {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const MeshInstance& inst : instances_)
    for (const LocalPrimitive& p : local_[inst.mesh])
      for (const glm::dvec3& q : p.positions) {
        const glm::dvec3 w = transformPoint(inst.worldFromNode, q);
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
      }
  return {lo, hi};
}

// §1: no camera in the file: framingCamera around the geometry (this file's, or for a state
// file the geometry it is applied to).
void Loader::defaultCamera() {
  const auto [lo, hi] = externalBounds_ ? *externalBounds_ : worldBounds();
  std::string message;
  scene_.camera = framingCamera(lo, hi, options_.viewport, message);
  eyeFromWorld_ = glm::inverse(scene_.camera.worldFromEye);
  warn(file_ + ": " + message);
}

void Loader::buildMeshes() {
  const JsonNode meshes = root()["meshes"];
  // The last instance of a mesh takes its decoded arrays over instead of copying them.
  std::vector<std::size_t> instancesLeft(local_.size(), 0);
  for (const MeshInstance& inst : instances_) ++instancesLeft[inst.mesh];
  for (const MeshInstance& inst : instances_) {
    const bool last = --instancesLeft[inst.mesh] == 0;
    const NodeInfo& node = nodes_[inst.node];
    const glm::dmat4 eyeFromModel = eyeFromWorld_ * inst.worldFromNode;
    const glm::dmat3 normalEyeFromModel = normalMatrix(eyeFromModel);
    // glTF: a node whose world transform mirrors (negative determinant) keeps its front
    // faces, so its triangles are rewound to stay counter-clockwise in front.
    const bool mirrored = glm::determinant(glm::dmat3(inst.worldFromNode)) < 0.0;
    auto& prims = local_[inst.mesh];
    for (std::size_t p = 0; p < prims.size(); ++p) {
      LocalPrimitive& lp = prims[p];
      const auto take = [last](auto& v) {
        using V = std::decay_t<decltype(v)>;
        if (last) return V(std::move(v));
        return V(v);
      };
      const JsonNode prim = meshes[inst.mesh]["primitives"][p];
      Mesh mesh;
      const std::string mname = meshName(inst.mesh);
      mesh.name = "mesh " + (mname.empty() ? std::string() : inQuotes(mname) + " ") + "(" +
                  idx("meshes", inst.mesh) + ".primitives[" + std::to_string(p) + "]) on node " +
                  (node.name.empty() ? std::string() : inQuotes(node.name) + " ") + "(" +
                  idx("nodes", inst.node) + ")";
      mesh.nodeIndex = int(inst.node);
      mesh.meshIndex = int(inst.mesh);
      mesh.primitiveIndex = int(p);
      mesh.eyeFromModel = eyeFromModel;
      mesh.normalEyeFromModel = normalEyeFromModel;
      placeInEyeSpace(mesh, take(lp.positions), take(lp.normals), scene_.state.normalize, file_,
                      idx("nodes", inst.node),
                      "transforming its mesh's positions into eye space overflows to a non-finite number; "
                      "reduce the positions or the scales");
      mesh.colors = take(lp.colors);
      if (!lp.polygons.empty()) {
        mesh.polygons = take(lp.polygons);
        mesh.polygonVertices = take(lp.polygonVertices);
        if (mirrored)
          for (Polygon& poly : mesh.polygons)
            std::reverse(mesh.polygonVertices.begin() + poly.first + 1,
                         mesh.polygonVertices.begin() + poly.first + poly.count);
        for (Polygon& poly : mesh.polygons) {
          poly.firstTriangle = std::uint32_t(mesh.triangles.size());
          const std::uint32_t* v = mesh.polygonVertices.data() + poly.first;
          for (std::uint32_t i = 1; i + 1 < poly.count; ++i)
            mesh.triangles.push_back({{v[0], v[i], v[i + 1]}, 0u});  // a polygon's first vertex
        }
      } else {
        mesh.triangles = take(lp.triangles);
        if (mirrored)
          for (Triangle& t : mesh.triangles) {
            std::swap(t.v[1], t.v[2]);
            t.provoking = t.provoking == 1 ? 2 : (t.provoking == 2 ? 1 : 0);
          }
      }
      mesh.computeFacetNormals();
      if (prim["material"].present())
        mesh.material = int(prim["material"].index(materials_.size(), "materials"));
      mesh.vertexColorDrivesMaterial = mesh.material >= 0 &&
                                       !materials_[std::size_t(mesh.material)].material.hasExtension &&
                                       mesh.hasVertexColors() && !scene_.state.colorMaterial.enabled;
      mesh.surface = node.surface;
      if (mesh.surface) checkSurfaceCage(mesh, inst.node, inst.mesh, p);
      scene_.meshes.push_back(std::move(mesh));
    }
  }
  if (texturesSeen_)
    warn(file_ +
         ": textures are ignored (shadelab renders the fixed-function lighting model "
         "without texturing)");
}

// §2.2: a bilinear surface's mesh is made of quads, each a bilinear patch: the polygons of
// the polygons extension, or else consecutive triangle pairs (a, b, c), (a, c, d)
// (quadOfTrianglePair, which the tracer builds its patches with). Checked on the flattened
// primitive the renderers get; a mirrored node's rewinding keeps which triangles pair. A
// subdivision cage needs no check here: every primitive has at least one triangle.
void Loader::checkSurfaceCage(const Mesh& mesh, std::size_t node, std::size_t m, std::size_t p) const {
  if (mesh.surface->type != Surface::Type::Bilinear) return;
  const JsonNode surface = root()["nodes"][node]["extensions"][gltf::kExtension]["surface"];
  const std::string prim = "mesh " + meshLabel(m) + " primitive " + std::to_string(p);
  const std::string howToPair =
      "; write each quad as two consecutive triangles (a, b, c), (a, c, d), or give the quads "
      "as 4-vertex polygons (the primitive's SHADELAB_fixed_function polygons)";
  if (!mesh.polygons.empty()) {
    for (std::size_t k = 0; k < mesh.polygons.size(); ++k)
      if (mesh.polygons[k].count != 4)
        surface.fail("is bilinear, but polygon " + std::to_string(k) + " of " + prim + " has " +
                     std::to_string(mesh.polygons[k].count) +
                     " vertices; a bilinear surface is made of quads: give every polygon 4 "
                     "vertices, or remove the surface");
    return;
  }
  if (mesh.triangles.size() % 2 != 0)
    surface.fail("is bilinear, but " + prim + " has an odd number of triangles (" +
                 std::to_string(mesh.triangles.size()) + "), so they cannot pair into quads" + howToPair);
  for (std::size_t t = 0; t + 1 < mesh.triangles.size(); t += 2)
    if (!quadOfTrianglePair(mesh.triangles[t], mesh.triangles[t + 1]))
      surface.fail("is bilinear, but triangles " + std::to_string(t) + " and " + std::to_string(t + 1) +
                   " of " + prim +
                   " are not the two halves of a quad (they share no edge in opposite "
                   "directions)" +
                   howToPair);
}

glm::dvec3 Loader::eyeDirection(const glm::dmat4& worldFromNode, const glm::dvec3& local, std::size_t node,
                                const char* what) {
  const glm::dvec3 d = transformVector(eyeFromWorld_ * worldFromNode, local);
  const glm::dvec3 n = normalizeOrZero(d);
  if (n == glm::dvec3(0.0))
    throw InputError(file_, idx("nodes", node),
                     std::string("the ") + what +
                         " node's transform collapses its -Z axis (zero "
                         "scale); give it a non-degenerate transform");
  return n;
}

void Loader::requireFiniteEye(const glm::dvec3& v, std::size_t node) const {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw InputError(file_, idx("nodes", node),
                     "the light's position overflows to a non-finite number in eye space; "
                     "reduce its translation or scales");
}

void Loader::placeLights() {
  bool rangeWarned = false;
  for (const NodeAt& at : lightNodes_) {
    const NodeInfo& node = nodes_[at.node];
    const gltf::PunctualLightInfo& info = lights_[std::size_t(node.light)];
    Light l = info.light;
    if (l.name.empty()) l.name = node.name.empty() ? idx("nodes", at.node) : node.name;
    l.source = idx("nodes", at.node);
    const glm::dvec3 dirEye = eyeDirection(at.worldFromNode, glm::dvec3(0, 0, -1), at.node, "light");
    l.spotDirectionEye = dirEye;
    if (l.type == LightType::Directional)
      l.positionEye = glm::dvec4(-dirEye, 0.0);  // toward the light: the node's +Z
    else
      l.positionEye = glm::dvec4(transformPoint(eyeFromWorld_, glm::dvec3(at.worldFromNode[3])), 1.0);
    requireFiniteEye(glm::dvec3(l.positionEye), at.node);
    if (info.hasRange && !rangeWarned) {
      warn(file_ +
           ": KHR_lights_punctual 'range' is ignored (the GL lighting model has no "
           "cut-off distance; attenuation applies)");
      rangeWarned = true;
    }
    scene_.lights.push_back(l);
  }
  for (const NodeAt& at : areaNodes_) {
    const NodeInfo& node = nodes_[at.node];
    const gltf::AreaLightInfo& info = *node.areaLight;
    AreaLight a = info.areaLight;
    a.name = node.name.empty() ? idx("nodes", at.node) : node.name;
    a.source = idx("nodes", at.node);
    const glm::dmat4 eyeFromModel = eyeFromWorld_ * at.worldFromNode;
    a.centerEye = transformPoint(eyeFromModel, glm::dvec3(0.0));
    a.uEye = transformVector(eyeFromModel, glm::dvec3(info.size.x, 0.0, 0.0));
    a.vEye = transformVector(eyeFromModel, glm::dvec3(0.0, info.size.y, 0.0));
    a.normalEye = eyeDirection(at.worldFromNode, glm::dvec3(0, 0, -1), at.node, "area light");
    if (!(glm::length(glm::cross(a.uEye, a.vEye)) > 0.0))
      throw InputError(file_, idx("nodes", at.node) + ".extensions.SHADELAB_fixed_function.areaLight",
                       "the node's transform collapses the rectangle to zero area");
    requireFiniteEye(a.centerEye + a.uEye + a.vEye, at.node);
    a.pointLight.name = a.name;
    a.pointLight.positionEye = glm::dvec4(a.centerEye, 1.0);
    a.pointLight.spotDirectionEye = a.normalEye;
    scene_.areaLights.push_back(a);
  }
}

}  // namespace shadelab::gltf
