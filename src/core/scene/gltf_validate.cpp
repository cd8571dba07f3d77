// Step 1 of the loader (gltf_loader.h): everything the JSON alone can prove, each failure an
// InputError with its JSON path: the asset and required extensions, buffer uris, materials,
// cameras, lights and the node tree (indices, one parent per node, no cycles), every
// primitive's mode, attribute and index types, and which nodes the scene lists.
//
// What this does not do: read a buffer's bytes (gltf_container.cpp), decode accessors
// (gltf_decode.cpp), or place anything in eye space (gltf_assemble.cpp).
#include "src/core/scene/gltf_loader_state.h"

#include <filesystem>

#include <glm/gtc/quaternion.hpp>

#include "src/core/util/error.h"

namespace shadelab::gltf {

namespace {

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

}  // namespace

void Loader::checkAsset() {
  if (!doc_.is_object())
    throw InputError(file_, "(JSON)", "the document is " + gltf::jsonTypeName(doc_) + ", not a glTF object");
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
        e != gltf::kEmissiveStrengthExtension)
      required[i].fail("\"" + e + "\" is required by the file but shadelab does not support it");
  }
  if (root()["textures"].arraySizeIfPresent() > 0 || root()["images"].arraySizeIfPresent() > 0)
    texturesSeen_ = true;
  if (root()["animations"].arraySizeIfPresent() > 0)
    warn(file_ + ": animations are ignored; the scene is drawn as its nodes stand");
  if (root()["skins"].arraySizeIfPresent() > 0)
    warn(file_ + ": skins are ignored; skinned meshes are drawn in their bind pose");
}

void Loader::checkBufferUris(bool glb) {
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

void Loader::readMaterials() {
  const JsonNode mats = root()["materials"];
  for (std::size_t i = 0, n = mats.arraySizeIfPresent(); i < n; ++i) {
    gltf::MaterialInfo m = gltf::readMaterial(mats[i], scene_.warnings);
    if (m.material.name.empty()) m.material.name = idx("materials", i);
    texturesSeen_ = texturesSeen_ || m.usesTextures;
    materials_.push_back(m);
    scene_.materials.push_back(m.material);
  }
}

void Loader::readCameras() {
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

void Loader::readLights() {
  const JsonNode lights = root()["extensions"][gltf::kLightsExtension]["lights"];
  for (std::size_t i = 0, n = lights.arraySizeIfPresent(); i < n; ++i)
    lights_.push_back(gltf::readPunctualLight(lights[i], scene_.warnings));
}

void Loader::readNodes() {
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
void Loader::checkNoCycles() {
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
void Loader::checkMeshes() {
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
        if (a.bufferView < 0) ind.fail(a.path + " has no bufferView; index data must live in a buffer view");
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
                       "; polygons must be a SCALAR accessor of unsigned byte, unsigned short or "
                       "unsigned int (not normalized) holding the vertex counts");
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

std::string Loader::meshLabel(std::size_t m) const {
  const std::string name = meshName(m);
  return name.empty() ? "meshes[" + std::to_string(m) + "]" : inQuotes(name);
}

std::string Loader::meshName(std::size_t m) const {
  const JsonNode n = root()["meshes"][m]["name"];
  return n.present() && n.raw()->is_string() ? n.raw()->get<std::string>() : "";
}

std::vector<std::size_t> Loader::sceneRoots() {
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

}  // namespace shadelab::gltf
