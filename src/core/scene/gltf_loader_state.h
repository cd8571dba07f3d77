// The loader's state and steps, shared by the files that hold them (internal to
// src/core/scene; the interface is gltf_loader.h). One Loader reads one glTF file; its steps
// live by concept:
//   gltf_container.cpp  the bytes: file, GLB, data URIs, buffers through tinygltf (free functions);
//   gltf_validate.cpp   the JSON alone: structure, types, index ranges, extensions, node tree;
//   gltf_decode.cpp     the accessors of the drawn meshes, decoded and checked, in model space;
//   gltf_assemble.cpp   world transforms, the camera, meshes and lights flattened into eye space;
//   gltf_loader.cpp     the order of the steps (load, readStateFile, placeView) and loadScene;
//   mesh_scene.cpp      the mesh-file path, which uses a Loader for its --scene-state file.
//
// What this does not do: define any step (the files above do), or expose anything outside
// the loader's files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/core/scene/gltf_accessor.h"
#include "src/core/scene/gltf_container.h"
#include "src/core/scene/gltf_fixed_function.h"
#include "src/core/scene/gltf_json.h"
#include "src/core/scene/gltf_loader.h"

namespace shadelab::gltf {

inline std::string inQuotes(const std::string& s) {
  return "'" + s + "'";
}
inline std::string idx(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

// The positions and normals of a mesh in eye space, by its eyeFromModel and normalEyeFromModel
// (set before), normals renormalised when the scene state's `normalize` says so (GL_NORMALIZE).
// Shared by the glTF and the mesh-file paths; a position that overflows is an InputError.
// (Transformed in place: the caller hands its model-space arrays over.)
void placeInEyeSpace(Mesh& mesh, std::vector<glm::dvec3> positions, std::vector<glm::dvec3> normals,
                     bool normalize, const std::string& file, const std::string& where,
                     const std::string& overflow);

// §1: no camera in the file. A 45-degree perspective camera on +Z of the world bounding box
// [lo, hi], looking down -Z at its centre, far enough back that the box's bounding sphere fits
// both the vertical and the horizontal field of view. `message` says so, for a warning.
Camera framingCamera(const glm::dvec3& lo, const glm::dvec3& hi, const Viewport& viewport,
                     std::string& message);

struct NodeInfo {
  std::string name;
  int mesh = -1, camera = -1, light = -1, parent = -1;
  std::vector<std::size_t> children;
  glm::dmat4 parentFromNode{1.0};
  std::optional<Surface> surface;
  std::optional<gltf::AreaLightInfo> areaLight;
};

// ---- decoded primitives, in model space ----

struct LocalPrimitive {
  std::vector<glm::dvec3> positions, normals;
  std::vector<glm::dvec4> colors;
  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> polygonVertices;
  std::vector<Polygon> polygons;
};

struct MeshInstance {
  std::size_t node = 0, mesh = 0;
  glm::dmat4 worldFromNode{1.0};
};

struct NodeAt {
  std::size_t node = 0;
  glm::dmat4 worldFromNode{1.0};
};

class Loader {
 public:
  Loader(std::string file, const LoadOptions& options) : file_(std::move(file)), options_(options) {}

  // The whole scene of a glTF file. With a state file (readStateFile done), the file keeps its
  // geometry and materials and takes the state file's camera, lights and scene state.
  Scene load(Loader* view = nullptr);

  // A scene-state file (--scene-state), first step: its scene state, materials, cameras,
  // lights and node tree, checked as in load(). Its meshes are not read (nor its buffers).
  void readStateFile();

  // Second step: the camera (by --camera name, the first, or the framing default around the
  // geometry it is applied to, given by its world bounds) and the lights in its eye space.
  void placeView(const std::pair<glm::dvec3, glm::dvec3>& bounds);

  const Scene& scene() const { return scene_; }
  glm::dvec4 baseColorFactor(std::size_t material) const { return materials_[material].baseColorFactor; }
  const glm::dmat4& eyeFromWorld() const { return eyeFromWorld_; }

 private:
  JsonNode root() const { return *root_; }
  void warn(const std::string& w) { scene_.warnings.push_back(w); }

  // The file, its JSON parsed (the text itself is dropped); with `withBin`, a GLB's BIN chunk.
  Document readDocument(bool withBin);

  // ---- gltf_validate.cpp: the JSON alone ----
  void checkAsset();
  void checkBufferUris(bool glb);
  void readMaterials();
  void readCameras();
  void readLights();
  void readNodes();
  // With one parent per node, a node unreachable from every parentless node lies on (or
  // below) a cycle of children, which glTF forbids and a traversal would never leave.
  void checkNoCycles();
  // Structure and types of every primitive, before any byte is read.
  void checkMeshes();
  std::string meshLabel(std::size_t m) const;
  std::string meshName(std::size_t m) const;
  std::vector<std::size_t> sceneRoots();

  // ---- gltf_decode.cpp: the accessors of the drawn meshes ----
  void decodeAll();
  // The Khronos glTF validator reports a non-finite float in any accessor. Those of the drawn
  // meshes are refused where they are decoded; those of meshes no drawn node uses change no
  // image, so they are a warning (one per accessor) naming the accessor, not a refusal.
  void warnNonFiniteInUndrawnMeshes();
  std::vector<double> decode(const JsonNode& ref);
  // A VEC3 accessor (POSITION, NORMAL: checkMeshes proved the type), decoded straight into
  // vectors, every number checked finite.
  std::vector<glm::dvec3> decodeVec3(const JsonNode& ref);
  void requireFinite(const double* values, std::size_t n, std::size_t components, const JsonNode& ref);
  void requireFinite(const std::vector<double>& values, std::size_t components, const JsonNode& ref);
  // The element sequence: the indices, each checked below the vertex count, or the vertices
  // in order.
  std::vector<std::uint32_t> elementSequence(const JsonNode& ind, std::size_t vertexCount);
  LocalPrimitive decodePrimitive(std::size_t m, std::size_t p);
  // §2.1. The primitive's elements are either the fan triangles of the polygons (what a plain
  // glTF viewer draws) or, accepted too, each polygon's vertices listed once in order. The
  // two readings coincide only when every polygon is a triangle.
  void decodePolygons(const JsonNode& ref, const std::vector<std::uint32_t>& seq, LocalPrimitive& out);

  // ---- gltf_assemble.cpp: eye space ----
  // Depth-first, pre-order, children in order (the camera rule of §1). Iterative so that a
  // deep chain of nodes cannot exhaust the stack; each node has one parent and roots have
  // none, so every node is met at most once.
  void traverse(const std::vector<std::size_t>& roots);
  std::string nodeLabel(std::size_t i) const;
  void chooseCamera();
  // The camera node's rotation and translation. glTF camera nodes carry no scale; if one does,
  // its scale (and any shear) is dropped with a warning rather than distorting eye space.
  glm::dmat4 rigidFrame(const glm::dmat4& w, std::size_t node);
  // The world bounding box of every drawn vertex.
  std::pair<glm::dvec3, glm::dvec3> worldBounds() const;
  // §1: no camera in the file: framingCamera around the geometry (this file's, or for a state
  // file the geometry it is applied to).
  void defaultCamera();
  void buildMeshes();
  // §2.2: a bilinear surface's mesh is made of quads, each a bilinear patch: the polygons of
  // the polygons extension, or else consecutive triangle pairs (a, b, c), (a, c, d)
  // (quadOfTrianglePair, which the tracer builds its patches with). Checked on the flattened
  // primitive the renderers get; a mirrored node's rewinding keeps which triangles pair. A
  // subdivision cage needs no check here: every primitive has at least one triangle.
  void checkSurfaceCage(const Mesh& mesh, std::size_t node, std::size_t m, std::size_t p) const;
  glm::dvec3 eyeDirection(const glm::dmat4& worldFromNode, const glm::dvec3& local, std::size_t node,
                          const char* what);
  void requireFiniteEye(const glm::dvec3& v, std::size_t node) const;
  void placeLights();

  std::string file_;
  LoadOptions options_;
  Json doc_;
  ExtractedUris extracted_;  // the data URIs cut out of the text before parsing
  std::optional<JsonNode> root_;
  Scene scene_;
  gltf::BufferLayout layout_;
  std::vector<std::vector<unsigned char>> buffers_;  // the buffers' bytes, until every accessor is decoded
  gltf::BufferBytes bufferBytes_;
  std::vector<gltf::MaterialInfo> materials_;
  std::vector<Camera> cameras_;
  std::vector<gltf::PunctualLightInfo> lights_;
  std::vector<NodeInfo> nodes_;
  std::string sceneWhere_ = "scenes";
  std::vector<MeshInstance> instances_;
  std::vector<NodeAt> cameraNodes_, lightNodes_, areaNodes_;
  std::vector<std::vector<LocalPrimitive>> local_;
  glm::dmat4 eyeFromWorld_{1.0};
  bool texturesSeen_ = false;
  std::optional<std::pair<glm::dvec3, glm::dvec3>> externalBounds_;  // a state file's geometry
};

}  // namespace shadelab::gltf
