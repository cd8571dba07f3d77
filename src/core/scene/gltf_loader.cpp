#include "src/core/scene/gltf_loader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "src/core/scene/gltf_accessor.h"
#include "src/core/scene/gltf_fixed_function.h"
#include "src/core/scene/gltf_json.h"
#include "src/core/scene/gltf_polygon.h"
#include "src/core/scene/mesh_import.h"
#include "src/core/scene/scene_lint.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace {

// The positions and normals of a mesh in eye space, by its eyeFromModel and normalEyeFromModel
// (set before), normals renormalised when the scene state's `normalize` says so (GL_NORMALIZE).
// Shared by the glTF and the mesh-file paths; a position that overflows is an InputError.
void placeInEyeSpace(Mesh& mesh, const std::vector<glm::dvec3>& positions,
                     const std::vector<glm::dvec3>& normals, bool normalize, const std::string& file,
                     const std::string& where, const std::string& overflow) {
  mesh.positionsEye.reserve(positions.size());
  for (const glm::dvec3& q : positions) {
    const glm::dvec3 e = transformPoint(mesh.eyeFromModel, q);
    if (!std::isfinite(e.x) || !std::isfinite(e.y) || !std::isfinite(e.z))
      throw InputError(file, where, overflow);
    mesh.positionsEye.push_back(e);
  }
  mesh.normalsEye.reserve(normals.size());
  for (const glm::dvec3& n : normals) {
    const glm::dvec3 ne = transformNormal(mesh.normalEyeFromModel, n);
    mesh.normalsEye.push_back(normalize ? normalizeOrZero(ne) : ne);
  }
}

using gltf::Json;
using gltf::JsonNode;

constexpr int kMaxJsonDepth = 64;

std::string inQuotes(const std::string& s) {
  return "'" + s + "'";
}
std::string idx(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

// ---- the file: bytes, GLB container, JSON ----

std::vector<unsigned char> readWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory; give a .gltf or .glb file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "", "cannot read the file");
  return bytes;
}

std::uint32_t readU32(const std::vector<unsigned char>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

bool looksLikeGlb(const std::vector<unsigned char>& b) {
  return b.size() >= 4 && std::memcmp(b.data(), "glTF", 4) == 0;
}

// The JSON chunk of a GLB container, with every length checked against the file.
std::string glbJsonChunk(const std::string& file, const std::vector<unsigned char>& b) {
  if (b.size() < 20)
    throw InputError(file, "GLB header",
                     "the file is " + std::to_string(b.size()) +
                         " bytes, too short for a GLB header and JSON chunk (truncated?)");
  const std::uint32_t version = readU32(b, 4), length = readU32(b, 8);
  if (version != 2)
    throw InputError(
        file, "GLB header",
        "container version " + std::to_string(version) + "; only glTF 2.0 (version 2) is supported");
  if (length != b.size())
    throw InputError(file, "GLB header",
                     "declares " + std::to_string(length) + " bytes but the file has " +
                         std::to_string(b.size()) + (length > b.size() ? " (truncated)" : ""));
  const std::uint32_t chunkLength = readU32(b, 12), chunkType = readU32(b, 16);
  if (chunkType != 0x4E4F534Au)
    throw InputError(file, "GLB JSON chunk", "the first chunk must be the JSON chunk");
  if (std::uint64_t(chunkLength) + 20 > b.size())
    throw InputError(file, "GLB JSON chunk",
                     "declares " + std::to_string(chunkLength) + " bytes, past the end of the file");
  const std::size_t end = 20 + std::size_t(chunkLength);
  if (end < b.size()) {
    if (end + 8 > b.size())
      throw InputError(file, "GLB BIN chunk", "truncated chunk header after the JSON chunk");
    const std::uint32_t binLength = readU32(b, end);
    if (std::uint64_t(binLength) + end + 8 > b.size())
      throw InputError(file, "GLB BIN chunk",
                       "declares " + std::to_string(binLength) + " bytes, past the end of the file");
  }
  return std::string(reinterpret_cast<const char*>(b.data()) + 20, chunkLength);
}

Json parseJson(const std::string& file, const std::string& text) {
  // Bounding the depth keeps every later walk over the document (ours and tinygltf's) shallow.
  const Json::parser_callback_t limitDepth = [&](int depth, Json::parse_event_t, Json&) {
    if (depth > kMaxJsonDepth)
      throw InputError(
          file, "(JSON)",
          "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels; this is not a glTF scene");
    return true;
  };
  try {
    return Json::parse(text, limitDepth);
  } catch (const Json::exception& e) {
    std::string what = e.what();
    const auto bracket = what.find("] ");
    if (what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    throw InputError(file, "(JSON)", "not valid JSON: " + what);
  }
}

// tinygltf's image callback: textures are ignored (with one warning), so nothing is decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
  return true;
}

// ---- the node tree ----

struct NodeInfo {
  std::string name;
  int mesh = -1, camera = -1, light = -1, parent = -1;
  std::vector<std::size_t> children;
  glm::dmat4 parentFromNode{1.0};
  std::optional<Surface> surface;
  std::optional<gltf::AreaLightInfo> areaLight;
};

glm::dmat4 readNodeTransform(const JsonNode& n) {
  const bool hasTrs = n.has("translation") || n.has("rotation") || n.has("scale");
  if (n.has("matrix")) {
    if (hasTrs) n["matrix"].fail("a node has either a matrix or translation/rotation/scale, not both");
    const std::vector<double> m = n["matrix"].numbers(16);
    glm::dmat4 out;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) out[c][r] = m[std::size_t(c * 4 + r)];  // column-major
    return out;
  }
  const glm::dvec3 t = n["translation"].vec3Or(glm::dvec3(0.0));
  const glm::dvec4 q = n["rotation"].vec4Or(glm::dvec4(0.0, 0.0, 0.0, 1.0));  // x, y, z, w
  const glm::dvec3 s = n["scale"].vec3Or(glm::dvec3(1.0));
  const double qlen = glm::length(q);
  if (!(qlen > 1e-12)) n["rotation"].fail("is the zero quaternion; a rotation must be a unit quaternion");
  const glm::dquat rot(q.w / qlen, q.x / qlen, q.y / qlen, q.z / qlen);
  glm::dmat4 m = glm::mat4_cast(rot);
  m[0] *= s.x;
  m[1] *= s.y;
  m[2] *= s.z;
  m[3] = glm::dvec4(t, 1.0);
  return m;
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
  Scene load(Loader* view = nullptr) {
    const std::vector<unsigned char> bytes = readDocument();
    const bool glb = looksLikeGlb(bytes);

    // 1. Everything the JSON alone can prove, each failure with its path: structure, types,
    //    index ranges, every byte range against the declared buffer lengths, all extensions.
    layout_ = gltf::parseBufferLayout(*root_);
    checkBufferUris(glb);
    scene_.state = gltf::readSceneState((*root_)["extensions"][gltf::kExtension], scene_.warnings);
    if (view) scene_.state = view->scene_.state;
    if (options_.adjustState) options_.adjustState(scene_.state);
    readMaterials();
    readCameras();
    readLights();
    readNodes();
    checkNoCycles();
    checkMeshes();
    const std::vector<std::size_t> roots = sceneRoots();

    // 2. tinygltf resolves the buffers (data URIs, files, the GLB BIN chunk).
    loadBuffers(glb, bytes);

    // 3. The data: decode and check it, then flatten into eye space.
    traverse(roots);
    if (instances_.empty())
      throw InputError(file_, sceneWhere_,
                       "the scene has no node with a mesh, so there is nothing to render; add a "
                       "mesh node to the scene's node tree");
    decodeAll();
    if (view) {
      view->placeView(worldBounds());
      scene_.camera = view->scene_.camera;
      eyeFromWorld_ = view->eyeFromWorld_;
    } else {
      chooseCamera();
    }
    buildMeshes();
    if (view) {
      scene_.lights = view->scene_.lights;
      scene_.areaLights = view->scene_.areaLights;
      scene_.warnings.insert(scene_.warnings.end(), view->scene_.warnings.begin(),
                             view->scene_.warnings.end());
    } else {
      placeLights();
    }
    return std::move(scene_);
  }

  // A scene-state file (--scene-state), first step: its scene state, materials, cameras,
  // lights and node tree, checked as in load(). Its meshes are not read (nor its buffers).
  void readStateFile() {
    readDocument();
    scene_.state = gltf::readSceneState((*root_)["extensions"][gltf::kExtension], scene_.warnings);
    readMaterials();
    readCameras();
    readLights();
    readNodes();
    checkNoCycles();
    traverse(sceneRoots());
  }

  // Second step: the camera (by --camera name, the first, or the framing default around the
  // geometry it is applied to, given by its world bounds) and the lights in its eye space.
  void placeView(const std::pair<glm::dvec3, glm::dvec3>& bounds) {
    externalBounds_ = bounds;
    chooseCamera();
    placeLights();
  }

  const Scene& scene() const { return scene_; }
  glm::dvec4 baseColorFactor(std::size_t material) const { return materials_[material].baseColorFactor; }
  const glm::dmat4& eyeFromWorld() const { return eyeFromWorld_; }

 private:
  JsonNode root() const { return *root_; }

  std::vector<unsigned char> readDocument() {
    std::vector<unsigned char> bytes = readWholeFile(file_);
    const bool glb = looksLikeGlb(bytes);
    if (bytes.size() > 0xFFFFFFF0u)
      throw InputError(file_, "", "the file is larger than 4 GiB, which tinygltf cannot load");
    const std::string text = glb ? glbJsonChunk(file_, bytes) : std::string(bytes.begin(), bytes.end());
    doc_ = parseJson(file_, text);
    root_.emplace(&doc_, "", &file_);
    scene_.sourceFile = file_;
    checkAsset();
    return bytes;
  }
  void warn(const std::string& w) { scene_.warnings.push_back(w); }

  void checkAsset() {
    if (!doc_.is_object())
      throw InputError(file_, "(JSON)",
                       "the document is " + gltf::jsonTypeName(doc_) + ", not a glTF object");
    const JsonNode asset = root()["asset"];
    if (!asset.present()) asset.fail("missing; this is not a glTF 2.0 file");
    asset.expectObject();
    const std::string version = asset["version"].string();
    if (version.rfind("2.", 0) != 0)
      asset["version"].fail("is \"" + version + "\"; only glTF 2.0 is supported");
    const JsonNode required = root()["extensionsRequired"];
    for (std::size_t i = 0, n = required.arraySizeIfPresent(); i < n; ++i) {
      const std::string e = required[i].string();
      if (e != gltf::kLightsExtension && e != gltf::kExtension && e != "KHR_texture_transform" &&
          e != "KHR_materials_emissive_strength")
        required[i].fail("\"" + e + "\" is required by the file but shadelab does not support it");
    }
    if (root()["textures"].arraySizeIfPresent() > 0 || root()["images"].arraySizeIfPresent() > 0)
      texturesSeen_ = true;
    if (root()["animations"].arraySizeIfPresent() > 0)
      warn(file_ + ": animations are ignored; the scene is drawn as its nodes stand");
    if (root()["skins"].arraySizeIfPresent() > 0)
      warn(file_ + ": skins are ignored; skinned meshes are drawn in their bind pose");
  }

  void checkBufferUris(bool glb) {
    const JsonNode buffers = root()["buffers"];
    const std::filesystem::path dir = std::filesystem::path(file_).parent_path();
    for (std::size_t i = 0; i < layout_.buffers.size(); ++i) {
      const JsonNode uri = buffers[i]["uri"];
      if (!uri.present()) {
        if (!glb || i != 0)
          uri.fail(glb ? "missing; only buffers[0] of a .glb can use the BIN chunk"
                       : "missing; a .gltf buffer needs a uri (a file name or a data: URI)");
        continue;
      }
      const std::string u = uri.string();
      if (u.rfind("data:", 0) == 0) {
        if (u.find(";base64,") == std::string::npos)
          uri.fail("is a data URI without ';base64,'; only base64 data URIs are supported");
        continue;
      }
      if (u.find("%") != std::string::npos) continue;  // percent-encoded: tinygltf decodes it
      std::error_code ec;
      const std::filesystem::path p = dir / u;
      if (!std::filesystem::is_regular_file(p, ec))
        uri.fail("the buffer file '" + p.string() + "' does not exist");
      const std::uintmax_t size = std::filesystem::file_size(p, ec);
      if (!ec && size < layout_.buffers[i].byteLength)
        uri.fail("the buffer file '" + p.string() + "' has " + std::to_string(size) +
                 " bytes, but byteLength is " + std::to_string(layout_.buffers[i].byteLength));
    }
  }

  void loadBuffers(bool glb, const std::vector<unsigned char>& bytes) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    std::string err, twarn;
    const std::string baseDir = std::filesystem::path(file_).parent_path().string();
    bool ok = false;
    try {
      ok =
          glb ? loader.LoadBinaryFromMemory(&model_, &err, &twarn, bytes.data(), unsigned(bytes.size()),
                                            baseDir)
              : loader.LoadASCIIFromString(&model_, &err, &twarn, reinterpret_cast<const char*>(bytes.data()),
                                           unsigned(bytes.size()), baseDir);
    } catch (const std::exception& e) {
      ok = false;
      err += e.what();
    }
    if (!ok) {
      while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
      // tinygltf quotes whole data URIs; keep the message readable.
      for (std::size_t at = err.find("data:"); at != std::string::npos; at = err.find("data:", at + 1)) {
        std::size_t end = err.find_first_of(" \n", at);
        end = end == std::string::npos ? err.size() : end;
        const std::size_t comma = err.find(',', at);
        if (comma != std::string::npos && comma < end && end - comma > 16)
          err.replace(comma + 1, end - comma - 1, "...");
      }
      for (char& c : err)
        if (c == '\n') c = ';';
      const std::string where = err.find("uffer") != std::string::npos ? "buffers" : "(glTF)";
      throw InputError(file_, where, "tinygltf cannot load the file: " + err);
    }
    if (model_.buffers.size() != layout_.buffers.size())
      throw InputError(file_, "buffers",
                       "tinygltf loaded " + std::to_string(model_.buffers.size()) +
                           " buffers, the file lists " + std::to_string(layout_.buffers.size()));
    for (std::size_t i = 0; i < layout_.buffers.size(); ++i) {
      if (model_.buffers[i].data.size() < layout_.buffers[i].byteLength)
        throw InputError(file_, idx("buffers", i),
                         "holds " + std::to_string(model_.buffers[i].data.size()) +
                             " bytes but byteLength is " + std::to_string(layout_.buffers[i].byteLength) +
                             "; fix byteLength or the data");
      bufferBytes_.push_back(&model_.buffers[i].data);
    }
  }

  void readMaterials() {
    const JsonNode mats = root()["materials"];
    for (std::size_t i = 0, n = mats.arraySizeIfPresent(); i < n; ++i) {
      gltf::MaterialInfo m = gltf::readMaterial(mats[i], scene_.warnings);
      if (m.material.name.empty()) m.material.name = idx("materials", i);
      texturesSeen_ = texturesSeen_ || m.usesTextures;
      materials_.push_back(m);
      scene_.materials.push_back(m.material);
    }
  }

  void readCameras() {
    const JsonNode cams = root()["cameras"];
    for (std::size_t i = 0, n = cams.arraySizeIfPresent(); i < n; ++i) {
      const JsonNode c = cams[i];
      c.expectObject();
      Camera cam;
      const int type = c["type"].enumeration({"perspective", "orthographic"});
      if (type == 0) {
        const JsonNode p = c["perspective"];
        p.expectObject();
        cam.projection = Camera::Projection::Perspective;
        cam.yfovRadians =
            p["yfov"].numberIn(1e-9, 3.14159265358979323846 - 1e-9, "an angle in radians in (0, pi)");
        cam.znear = p["znear"].positive();
        cam.aspectRatio = p["aspectRatio"].present() ? p["aspectRatio"].positive() : 0.0;
        if (p["zfar"].present()) {
          cam.zfar = p["zfar"].positive();
          if (!(cam.zfar > cam.znear)) p["zfar"].fail("must be greater than znear");
        }
      } else {
        const JsonNode o = c["orthographic"];
        o.expectObject();
        cam.projection = Camera::Projection::Orthographic;
        cam.xmag = o["xmag"].positive();
        cam.ymag = o["ymag"].positive();
        cam.znear = o["znear"].numberIn(0.0, 1e300, ">= 0");
        cam.zfar = o["zfar"].number();
        if (!(cam.zfar > cam.znear)) o["zfar"].fail("must be greater than znear");
      }
      cam.name = c["name"].stringOr("");
      cameras_.push_back(cam);
    }
  }

  void readLights() {
    const JsonNode lights = root()["extensions"][gltf::kLightsExtension]["lights"];
    for (std::size_t i = 0, n = lights.arraySizeIfPresent(); i < n; ++i)
      lights_.push_back(gltf::readPunctualLight(lights[i], scene_.warnings));
  }

  void readNodes() {
    const JsonNode nodes = root()["nodes"];
    const std::size_t count = nodes.arraySizeIfPresent();
    nodes_.resize(count);
    const std::size_t meshCount = root()["meshes"].arraySizeIfPresent();
    for (std::size_t i = 0; i < count; ++i) {
      const JsonNode n = nodes[i];
      n.expectObject();
      NodeInfo& info = nodes_[i];
      info.name = n["name"].stringOr("");
      if (n["mesh"].present()) info.mesh = int(n["mesh"].index(meshCount, "meshes"));
      if (n["camera"].present()) info.camera = int(n["camera"].index(cameras_.size(), "cameras"));
      info.parentFromNode = readNodeTransform(n);
      const JsonNode children = n["children"];
      for (std::size_t k = 0, nk = children.arraySizeIfPresent(); k < nk; ++k) {
        const std::size_t c = children[k].index(count, "nodes");
        if (c == i) children[k].fail("a node cannot be its own child");
        if (nodes_[c].parent >= 0)
          children[k].fail("nodes[" + std::to_string(c) + "] is already a child of nodes[" +
                           std::to_string(nodes_[c].parent) +
                           "]; glTF nodes form a tree, each with one parent");
        nodes_[c].parent = int(i);
        info.children.push_back(c);
      }
      const JsonNode ext = n["extensions"];
      ext.expectObjectIfPresent();
      const JsonNode lightRef = ext[gltf::kLightsExtension];
      if (lightRef.present()) {
        lightRef.expectObject();
        info.light = int(lightRef["light"].index(lights_.size(), "extensions.KHR_lights_punctual.lights"));
      }
      const JsonNode ff = ext[gltf::kExtension];
      if (ff.present()) {
        ff.expectObject();
        ff.warnUnknownKeys({"surface", "areaLight"}, scene_.warnings);
        if (ff["surface"].present()) {
          if (info.mesh < 0)
            ff["surface"].fail("the node has no mesh; an exact surface describes the node's mesh");
          info.surface = gltf::readSurface(ff["surface"], scene_.warnings);
        }
        if (ff["areaLight"].present()) info.areaLight = gltf::readAreaLight(ff["areaLight"], scene_.warnings);
      }
    }
  }

  // With one parent per node, a node unreachable from every parentless node lies on (or
  // below) a cycle of children, which glTF forbids and a traversal would never leave.
  void checkNoCycles() {
    std::vector<bool> reached(nodes_.size(), false);
    std::vector<std::size_t> stack;
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].parent < 0) stack.push_back(i);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      reached[i] = true;
      for (std::size_t c : nodes_[i].children) stack.push_back(c);
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (!reached[i])
        throw InputError(file_, idx("nodes", i),
                         "is part of a cycle of children (it is its own ancestor); glTF nodes "
                         "form trees");
  }

  // Structure and types of every primitive, before any byte is read.
  void checkMeshes() {
    bool morphTargetsSeen = false;
    const JsonNode meshes = root()["meshes"];
    const std::size_t accessorCount = layout_.accessors.size();
    for (std::size_t m = 0, nm = meshes.arraySizeIfPresent(); m < nm; ++m) {
      const JsonNode mesh = meshes[m];
      mesh.expectObject();
      const JsonNode prims = mesh["primitives"];
      if (!prims.present()) prims.fail("missing; a mesh needs at least one primitive");
      const std::size_t np = prims.arraySizeIfPresent();
      if (np == 0) prims.fail("is empty; a mesh needs at least one primitive");
      for (std::size_t p = 0; p < np; ++p) {
        const JsonNode prim = prims[p];
        prim.expectObject();
        const std::string what = "mesh " + meshLabel(m) + " primitive " + std::to_string(p);
        const JsonNode mode = prim["mode"];
        if (mode.present()) {
          const std::uint64_t md = mode.unsignedInteger(1000);
          if (md < 4 || md > 6) {
            static const char* kNames[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
            mode.fail(what + " has mode " + std::to_string(md) +
                      (md < 4 ? std::string(" (") + kNames[md] + ")" : std::string()) +
                      "; shadelab draws only 4 (TRIANGLES), 5 (TRIANGLE_STRIP) and 6 "
                      "(TRIANGLE_FAN)");
          }
        }
        if (prim["material"].present()) prim["material"].index(materials_.size(), "materials");
        const JsonNode attrs = prim["attributes"];
        attrs.expectObject();
        for (auto it = attrs.raw()->begin(); it != attrs.raw()->end(); ++it)
          attrs[it.key()].index(accessorCount, "accessors");
        const JsonNode pos = attrs["POSITION"];
        if (!pos.present()) pos.fail("missing; every primitive needs POSITION");
        const gltf::AccessorInfo& pa = layout_.accessors[pos.index(accessorCount, "accessors")];
        if (pa.components != 3 || pa.typeName != "VEC3" || !pa.isFloat())
          pos.fail(pa.path + " is " + pa.describe() + "; POSITION must be VEC3 of float");
        const JsonNode nrm = attrs["NORMAL"];
        if (nrm.present()) {
          const gltf::AccessorInfo& a = layout_.accessors[nrm.index(accessorCount, "accessors")];
          if (a.typeName != "VEC3" || !a.isFloat())
            nrm.fail(a.path + " is " + a.describe() + "; NORMAL must be VEC3 of float");
          if (a.count != pa.count)
            nrm.fail(a.path + " has " + std::to_string(a.count) + " normals but POSITION has " +
                     std::to_string(pa.count) + " vertices");
        }
        const JsonNode col = attrs["COLOR_0"];
        if (col.present()) {
          const gltf::AccessorInfo& a = layout_.accessors[col.index(accessorCount, "accessors")];
          const bool typeOk = a.typeName == "VEC3" || a.typeName == "VEC4";
          const bool compOk =
              a.isFloat() || ((a.componentType == 5121 || a.componentType == 5123) && a.normalized);
          if (!typeOk || !compOk)
            col.fail(a.path + " is " + a.describe() +
                     "; COLOR_0 must be VEC3 or VEC4 of float, normalized unsigned byte or "
                     "normalized unsigned short");
          if (a.count != pa.count)
            col.fail(a.path + " has " + std::to_string(a.count) + " colours but POSITION has " +
                     std::to_string(pa.count) + " vertices");
        }
        const JsonNode ind = prim["indices"];
        if (ind.present()) {
          const gltf::AccessorInfo& a = layout_.accessors[ind.index(accessorCount, "accessors")];
          if (a.typeName != "SCALAR" || !a.isUnsignedInteger() || a.normalized)
            ind.fail(a.path + " is " + a.describe() +
                     "; indices must be SCALAR of unsigned byte, unsigned short or unsigned int");
          if (a.bufferView < 0)
            ind.fail(a.path + " has no bufferView; index data must live in a buffer view");
        }
        if (prim.has("targets")) morphTargetsSeen = true;
        const JsonNode pext = prim["extensions"];
        pext.expectObjectIfPresent();
        const JsonNode ff = pext[gltf::kExtension];
        if (ff.present()) {
          ff.expectObject();
          ff.warnUnknownKeys({"polygons"}, scene_.warnings);
          const JsonNode polys = ff["polygons"];
          if (polys.present()) {
            const gltf::AccessorInfo& a = layout_.accessors[polys.index(accessorCount, "accessors")];
            if (a.typeName != "SCALAR" || !a.isUnsignedInteger() || a.normalized)
              polys.fail(a.path + " is " + a.describe() +
                         "; polygons must be a SCALAR unsigned-int accessor of vertex counts");
            if (mode.present() && mode.unsignedInteger(1000) != 4)
              polys.fail(
                  "the polygons extension needs mode 4 (TRIANGLES): the primitive's "
                  "triangles are the polygons' fans");
          }
        }
      }
    }
    if (morphTargetsSeen)
      warn(file_ + ": morph targets are ignored; meshes are drawn with their base geometry");
  }

  std::string meshLabel(std::size_t m) const {
    const std::string name = meshName(m);
    return name.empty() ? "meshes[" + std::to_string(m) + "]" : inQuotes(name);
  }
  std::string meshName(std::size_t m) const {
    const JsonNode n = root()["meshes"][m]["name"];
    return n.present() && n.raw()->is_string() ? n.raw()->get<std::string>() : "";
  }

  std::vector<std::size_t> sceneRoots() {
    const JsonNode scenes = root()["scenes"];
    const std::size_t ns = scenes.arraySizeIfPresent();
    std::vector<std::size_t> roots;
    if (ns == 0) {
      const JsonNode sceneIndex = root()["scene"];
      if (sceneIndex.present()) sceneIndex.index(0, "scenes");
      sceneWhere_ = "nodes";
      for (std::size_t i = 0; i < nodes_.size(); ++i)
        if (nodes_[i].parent < 0) roots.push_back(i);
      warn(file_ + ": the file has no scenes; drawing every root node");
      return roots;
    }
    std::size_t s = 0;
    if (root()["scene"].present()) s = root()["scene"].index(ns, "scenes");
    const JsonNode scene = scenes[s];
    scene.expectObject();
    sceneWhere_ = scene.path();
    const JsonNode list = scene["nodes"];
    std::vector<bool> seen(nodes_.size(), false);
    for (std::size_t k = 0, n = list.arraySizeIfPresent(); k < n; ++k) {
      const std::size_t i = list[k].index(nodes_.size(), "nodes");
      if (nodes_[i].parent >= 0)
        list[k].fail("nodes[" + std::to_string(i) + "] is a child of nodes[" +
                     std::to_string(nodes_[i].parent) + "]; a scene lists root nodes only");
      if (seen[i]) list[k].fail("nodes[" + std::to_string(i) + "] is listed twice");
      seen[i] = true;
      roots.push_back(i);
    }
    return roots;
  }

  // Depth-first, pre-order, children in order (the camera rule of §1). Iterative so that a
  // deep chain of nodes cannot exhaust the stack; each node has one parent and roots have
  // none, so every node is met at most once.
  void traverse(const std::vector<std::size_t>& roots) {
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

  std::string nodeLabel(std::size_t i) const {
    return nodes_[i].name.empty() ? idx("nodes", i) : inQuotes(nodes_[i].name) + " (" + idx("nodes", i) + ")";
  }

  // ---- decoding ----

  void decodeAll() {
    const JsonNode meshes = root()["meshes"];
    local_.resize(meshes.arraySizeIfPresent());
    for (const MeshInstance& inst : instances_) {
      auto& prims = local_[inst.mesh];
      if (!prims.empty()) continue;
      const std::size_t np = meshes[inst.mesh]["primitives"].arraySizeIfPresent();
      for (std::size_t p = 0; p < np; ++p) prims.push_back(decodePrimitive(inst.mesh, p));
    }
  }

  std::vector<double> decode(const JsonNode& ref) {
    const std::size_t a = ref.index(layout_.accessors.size(), "accessors");
    return gltf::decodeAccessor(layout_, bufferBytes_, a, file_, ref.path());
  }

  void requireFinite(const std::vector<double>& values, std::size_t components, const JsonNode& ref) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        ref.fail("element " + std::to_string(i / components) + " of " +
                 layout_.accessors[ref.index(layout_.accessors.size(), "accessors")].path +
                 " is not finite (NaN or infinity); every number must be finite");
  }

  LocalPrimitive decodePrimitive(std::size_t m, std::size_t p) {
    const JsonNode prim = root()["meshes"][m]["primitives"][p];
    const JsonNode attrs = prim["attributes"];
    LocalPrimitive out;

    const std::vector<double> pos = decode(attrs["POSITION"]);
    requireFinite(pos, 3, attrs["POSITION"]);
    const std::size_t vertexCount = pos.size() / 3;
    out.positions.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i)
      out.positions[i] = {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};

    if (attrs["NORMAL"].present()) {
      const std::vector<double> nrm = decode(attrs["NORMAL"]);
      requireFinite(nrm, 3, attrs["NORMAL"]);
      out.normals.resize(vertexCount);
      for (std::size_t i = 0; i < vertexCount; ++i)
        out.normals[i] = {nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]};
    }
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

    // The element sequence: indices, or the vertices in order.
    std::vector<std::uint32_t> seq;
    const JsonNode ind = prim["indices"];
    const JsonNode countRef = ind.present() ? ind : attrs["POSITION"];
    if (ind.present()) {
      const std::vector<double> raw = decode(ind);
      seq.resize(raw.size());
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (!(raw[i] < double(vertexCount)))
          ind.fail("index " + std::to_string(i) + " is " + std::to_string(std::uint64_t(raw[i])) +
                   ", past the " + std::to_string(vertexCount) + " vertices of POSITION");
        seq[i] = std::uint32_t(raw[i]);
      }
    } else {
      seq.resize(vertexCount);
      for (std::size_t i = 0; i < vertexCount; ++i) seq[i] = std::uint32_t(i);
    }

    const int mode = prim["mode"].present() ? int(prim["mode"].unsignedInteger(1000)) : 4;
    const bool first = scene_.state.provokingVertex == ProvokingVertex::First;
    const std::size_t n = seq.size();
    const char* modeName = mode == 4 ? "TRIANGLES" : (mode == 5 ? "TRIANGLE_STRIP" : "TRIANGLE_FAN");
    if (n < 3) countRef.fail("has " + std::to_string(n) + " elements; " + modeName + " needs at least 3");
    if (mode == 4 && n % 3 != 0)
      countRef.fail("has " + std::to_string(n) + " elements; TRIANGLES needs a multiple of 3");

    const JsonNode polys = prim["extensions"][gltf::kExtension]["polygons"];
    if (polys.present()) {
      decodePolygons(polys, seq, out);
      gltf::validatePolygons(out.positions, out.polygonVertices, out.polygons, polys);
      return out;
    }

    // GL 2.1 table 2.12: the last vertex of each triangle (i + 2 of strips and fans), or with
    // provokingVertex "first": the first of an independent triangle, vertex i of a strip,
    // vertex i + 1 of a fan. `provoking` is the corner of v[] that holds it.
    if (mode == 4) {
      for (std::size_t i = 0; i + 2 < n; i += 3)
        out.triangles.push_back({{seq[i], seq[i + 1], seq[i + 2]}, first ? 0u : 2u});
    } else if (mode == 5) {
      for (std::size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          out.triangles.push_back({{seq[i], seq[i + 1], seq[i + 2]}, first ? 0u : 2u});
        else
          out.triangles.push_back({{seq[i + 1], seq[i], seq[i + 2]}, first ? 1u : 2u});
      }
    } else {
      for (std::size_t i = 0; i + 2 < n; ++i)
        out.triangles.push_back({{seq[0], seq[i + 1], seq[i + 2]}, first ? 1u : 2u});
    }
    return out;
  }

  // §2.1. The primitive's elements are either the fan triangles of the polygons (what a plain
  // glTF viewer draws) or, accepted too, each polygon's vertices listed once in order. The
  // two readings coincide only when every polygon is a triangle.
  void decodePolygons(const JsonNode& ref, const std::vector<std::uint32_t>& seq, LocalPrimitive& out) {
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

  // ---- camera ----

  void chooseCamera() {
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
  glm::dmat4 rigidFrame(const glm::dmat4& w, std::size_t node) {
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
  std::pair<glm::dvec3, glm::dvec3> worldBounds() const {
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
  void defaultCamera() {
    const auto [lo, hi] = externalBounds_ ? *externalBounds_ : worldBounds();
    std::string message;
    scene_.camera = framingCamera(lo, hi, options_.viewport, message);
    eyeFromWorld_ = glm::inverse(scene_.camera.worldFromEye);
    warn(file_ + ": " + message);
  }

  // ---- flattening into eye space ----

  void buildMeshes() {
    const JsonNode meshes = root()["meshes"];
    for (const MeshInstance& inst : instances_) {
      const NodeInfo& node = nodes_[inst.node];
      const glm::dmat4 eyeFromModel = eyeFromWorld_ * inst.worldFromNode;
      const glm::dmat3 normalEyeFromModel = normalMatrix(eyeFromModel);
      // glTF: a node whose world transform mirrors (negative determinant) keeps its front
      // faces, so its triangles are rewound to stay counter-clockwise in front.
      const bool mirrored = glm::determinant(glm::dmat3(inst.worldFromNode)) < 0.0;
      const auto& prims = local_[inst.mesh];
      for (std::size_t p = 0; p < prims.size(); ++p) {
        const LocalPrimitive& lp = prims[p];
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
        placeInEyeSpace(mesh, lp.positions, lp.normals, scene_.state.normalize, file_,
                        idx("nodes", inst.node),
                        "transforming its mesh's positions into eye space overflows to a non-finite number; "
                        "reduce the positions or the scales");
        mesh.colors = lp.colors;
        if (!lp.polygons.empty()) {
          mesh.polygons = lp.polygons;
          mesh.polygonVertices = lp.polygonVertices;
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
          mesh.triangles = lp.triangles;
          if (mirrored)
            for (Triangle& t : mesh.triangles) {
              std::swap(t.v[1], t.v[2]);
              t.provoking = t.provoking == 1 ? 2 : (t.provoking == 2 ? 1 : 0);
            }
        }
        mesh.facetNormalsEye.reserve(mesh.triangles.size());
        for (const Triangle& t : mesh.triangles) {
          const glm::dvec3& a = mesh.positionsEye[t.v[0]];
          const glm::dvec3& b = mesh.positionsEye[t.v[1]];
          const glm::dvec3& c = mesh.positionsEye[t.v[2]];
          mesh.facetNormalsEye.push_back(normalizeOrZero(glm::cross(b - a, c - a)));
        }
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
  void checkSurfaceCage(const Mesh& mesh, std::size_t node, std::size_t m, std::size_t p) const {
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

  // ---- lights in eye space ----

  glm::dvec3 eyeDirection(const glm::dmat4& worldFromNode, const glm::dvec3& local, std::size_t node,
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

  void requireFiniteEye(const glm::dvec3& v, std::size_t node) const {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw InputError(file_, idx("nodes", node),
                       "the light's position overflows to a non-finite number in eye space; "
                       "reduce its translation or scales");
  }

  void placeLights() {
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

  std::string file_;
  LoadOptions options_;
  Json doc_;
  std::optional<JsonNode> root_;
  Scene scene_;
  gltf::BufferLayout layout_;
  tinygltf::Model model_;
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

// ---- user meshes (docs/MESH_INPUT.md) ----

std::pair<glm::dvec3, glm::dvec3> boundsOf(const std::vector<ImportedMesh>& meshes) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const ImportedMesh& m : meshes)
    for (const glm::dvec3& p : m.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return {lo, hi};
}

// The light of a mesh without a scene state: the one `shadelab scene` gives its scenes by
// default (src/analysis/generate/scenes.cpp, defaultDirectionalLight): directional, shining
// along world (-1, -1, -1), ambient black, diffuse and specular white, GL's attenuation.
Light defaultMeshLight(const glm::dmat4& eyeFromWorld) {
  Light l;
  l.name = "default";
  l.type = LightType::Directional;
  const glm::dvec3 towardEye = normalizeOrZero(transformVector(eyeFromWorld, glm::dvec3(1.0, 1.0, 1.0)));
  l.positionEye = glm::dvec4(towardEye, 0.0);
  l.spotDirectionEye = -towardEye;
  l.ambient = {0.0, 0.0, 0.0, 1.0};
  l.diffuse = {1.0, 1.0, 1.0, 1.0};
  l.specular = {1.0, 1.0, 1.0, 1.0};
  l.attenuation = {1.0, 0.0, 0.0};
  return l;
}

Scene loadMeshScene(const std::string& path, const LoadOptions& options) {
  ImportedFile imported = importMeshFileWithWarnings(path);
  Scene scene;
  scene.sourceFile = path;
  scene.warnings = std::move(imported.warnings);
  const auto bounds = boundsOf(imported.meshes);
  std::optional<Material> stateMaterial;
  glm::dvec4 baseColor(1.0);
  if (!options.sceneStatePath.empty()) {
    Loader view(options.sceneStatePath, options);
    view.readStateFile();
    scene.state = view.scene().state;
    if (options.adjustState) options.adjustState(scene.state);
    view.placeView(bounds);
    scene.camera = view.scene().camera;
    scene.lights = view.scene().lights;
    scene.areaLights = view.scene().areaLights;
    if (!view.scene().materials.empty()) {
      stateMaterial = view.scene().materials.front();
      baseColor = view.baseColorFactor(0);
    }
    scene.warnings.insert(scene.warnings.end(), view.scene().warnings.begin(), view.scene().warnings.end());
  } else {
    if (!options.cameraName.empty())
      throw InputError(path, "--camera",
                       "'" + options.cameraName +
                           "': a mesh file has no cameras; give the camera in a --scene-state file "
                           "(docs/MESH_INPUT.md)");
    if (options.adjustState) options.adjustState(scene.state);
    std::string message;
    scene.camera = framingCamera(bounds.first, bounds.second, options.viewport, message);
    scene.lights.push_back(defaultMeshLight(glm::inverse(scene.camera.worldFromEye)));
    scene.warnings.push_back(path +
                             ": no --scene-state given, so the defaults of docs/MESH_INPUT.md apply: a "
                             "framing camera, one directional light along (-1, -1, -1), the GL default "
                             "material and the default scene state");
    scene.warnings.push_back(path + ": " + message);
  }
  if (stateMaterial) scene.materials.push_back(*stateMaterial);

  const glm::dmat4 eyeFromWorld = glm::inverse(scene.camera.worldFromEye);
  const glm::dmat3 normalEyeFromWorld = normalMatrix(eyeFromWorld);
  const bool first = scene.state.provokingVertex == ProvokingVertex::First;
  bool colorsHidden = false;
  for (std::size_t k = 0; k < imported.meshes.size(); ++k) {
    ImportedMesh& in = imported.meshes[k];
    Mesh mesh;
    mesh.name = in.name + " of " + path;
    mesh.meshIndex = int(k);
    mesh.eyeFromModel = eyeFromWorld;  // the import applied the file's node transforms
    mesh.normalEyeFromModel = normalEyeFromWorld;
    placeInEyeSpace(mesh, in.positions, in.normals, scene.state.normalize, path, in.name,
                    "transforming its positions into eye space overflows to a non-finite number; reduce the "
                    "positions");
    // As COLOR_0 of glTF: baseColorFactor * colour (a factor of 1 without a state material).
    mesh.colors.reserve(in.colors.size());
    for (const glm::dvec4& c : in.colors) mesh.colors.push_back(baseColor * c);
    mesh.triangles.reserve(in.indices.size() / 3);
    for (std::size_t i = 0; i + 2 < in.indices.size(); i += 3)
      mesh.triangles.push_back({{in.indices[i], in.indices[i + 1], in.indices[i + 2]}, first ? 0u : 2u});
    mesh.facetNormalsEye.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) {
      const glm::dvec3& a = mesh.positionsEye[t.v[0]];
      const glm::dvec3& b = mesh.positionsEye[t.v[1]];
      const glm::dvec3& c = mesh.positionsEye[t.v[2]];
      mesh.facetNormalsEye.push_back(normalizeOrZero(glm::cross(b - a, c - a)));
    }
    mesh.material = stateMaterial ? 0 : -1;
    // The plain-glTF rule of docs/SCENE_FORMAT.md §3, as for a primitive with COLOR_0.
    mesh.vertexColorDrivesMaterial = stateMaterial && !stateMaterial->hasExtension &&
                                     mesh.hasVertexColors() && !scene.state.colorMaterial.enabled;
    if (mesh.hasVertexColors() && scene.state.lighting && !scene.state.colorMaterial.enabled &&
        !mesh.vertexColorDrivesMaterial)
      colorsHidden = true;
    scene.meshes.push_back(std::move(mesh));
  }
  if (colorsHidden)
    scene.warnings.push_back(path +
                             ": the mesh has vertex colours, but with lighting on and colorMaterial off "
                             "they do not show (docs/SCENE_FORMAT.md §3); give a --scene-state with "
                             "colorMaterial enabled, or lighting off");
  return scene;
}

}  // namespace

// A state file without lights leaves a lit scene only the light-model ambient: say so.
void warnIfUnlit(Scene& scene, const std::string& statePath) {
  if (scene.state.lighting && scene.lights.empty() && scene.areaLights.empty())
    scene.warnings.push_back(statePath +
                             ": the scene-state file has no lights and lighting is on, so only the "
                             "light-model ambient lights the scene; add lights to it, or turn lighting off");
}

namespace {

// Every path of loadScene: the scene as read, then the GL-limit warnings (scene_lint.h).
Scene readScene(const std::string& path, const LoadOptions& options) {
  if (isMeshFilePath(path)) {
    Scene scene = loadMeshScene(path, options);
    if (!options.sceneStatePath.empty()) warnIfUnlit(scene, options.sceneStatePath);
    return scene;
  }
  if (options.sceneStatePath.empty()) {
    Loader loader(path, options);
    return loader.load();
  }
  Loader view(options.sceneStatePath, options);
  view.readStateFile();
  Loader loader(path, options);
  Scene scene = loader.load(&view);
  warnIfUnlit(scene, options.sceneStatePath);
  return scene;
}

}  // namespace

Scene loadScene(const std::string& path, const LoadOptions& options) {
  Scene scene = readScene(path, options);
  for (std::string& w : lintScene(scene, path)) scene.warnings.push_back(std::move(w));
  return scene;
}

}  // namespace shadelab
