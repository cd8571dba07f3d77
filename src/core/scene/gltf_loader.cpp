#include "src/core/scene/gltf_loader.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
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

std::uint32_t readU32(const unsigned char* b) {
  std::uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

// An open file read in pieces, each straight into the container that keeps it.
class InputFile {
 public:
  explicit InputFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw InputError(path, "", "is a directory; give a .gltf or .glb file");
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(fileno(file_), &st) != 0 || !S_ISREG(st.st_mode)) {
      // Not a plain file (a pipe, a device): its size is only known by reading it.
      std::string all;
      char chunk[1 << 16];
      for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, file_)) > 0;) all.append(chunk, n);
      if (std::ferror(file_)) fail();
      whole_ = std::move(all);
      size_ = whole_->size();
    } else {
      size_ = std::uint64_t(st.st_size);
    }
  }
  ~InputFile() {
    if (file_) std::fclose(file_);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::uint64_t size() const { return size_; }
  // n bytes at `offset` into out (which has room for them).
  void read(std::uint64_t offset, void* out, std::size_t n) {
    if (n == 0) return;
    if (whole_) {
      SHADELAB_CHECK_LE(offset + n, whole_->size());
      std::memcpy(out, whole_->data() + offset, n);
      return;
    }
    if (fseeko(file_, off_t(offset), SEEK_SET) != 0 || std::fread(out, 1, n, file_) != n) fail();
  }
  std::string readString(std::uint64_t offset, std::size_t n) {
    std::string s(n, '\0');
    read(offset, s.data(), n);
    return s;
  }

 private:
  [[noreturn]] void fail() const { throw InputError(path_, "", "cannot read the file"); }
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::optional<std::string> whole_;
};

// The file as the loader needs it: the JSON text, and for a GLB its BIN chunk apart.
struct Document {
  bool glb = false;
  std::string json;  // the whole .gltf, or the GLB's JSON chunk
  // The GLB's BIN chunk payload (read only when the buffers are wanted and tinygltf would
  // accept the container as it is: see binUsable).
  std::vector<unsigned char> bin;
  bool hasBin = false;
  // The container passes tinygltf's own GLB checks (which are partly stricter than ours: a BIN
  // chunk of 4 to 2^32 bytes, a multiple of 4, typed "BIN\0"). When not, the buffers go
  // through tinygltf on the original bytes, so its message is the one reported.
  bool binUsable = true;
};

// The JSON chunk of a GLB container (and, when `withBin`, its BIN chunk), with every length
// checked against the file.
void readGlb(const std::string& file, InputFile& in, bool withBin, Document& doc) {
  const std::uint64_t size = in.size();
  if (size < 20)
    throw InputError(file, "GLB header",
                     "the file is " + std::to_string(size) +
                         " bytes, too short for a GLB header and JSON chunk (truncated?)");
  unsigned char header[20];
  in.read(0, header, 20);
  const std::uint32_t version = readU32(header + 4), length = readU32(header + 8);
  if (version != 2)
    throw InputError(
        file, "GLB header",
        "container version " + std::to_string(version) + "; only glTF 2.0 (version 2) is supported");
  if (length != size)
    throw InputError(file, "GLB header",
                     "declares " + std::to_string(length) + " bytes but the file has " +
                         std::to_string(size) + (length > size ? " (truncated)" : ""));
  const std::uint32_t chunkLength = readU32(header + 12), chunkType = readU32(header + 16);
  if (chunkType != 0x4E4F534Au)
    throw InputError(file, "GLB JSON chunk", "the first chunk must be the JSON chunk");
  if (std::uint64_t(chunkLength) + 20 > size)
    throw InputError(file, "GLB JSON chunk",
                     "declares " + std::to_string(chunkLength) + " bytes, past the end of the file");
  const std::uint64_t end = 20 + std::uint64_t(chunkLength);
  std::uint32_t binLength = 0, binType = 0;
  if (end < size) {
    if (end + 8 > size)
      throw InputError(file, "GLB BIN chunk", "truncated chunk header after the JSON chunk");
    unsigned char chunk[8];
    in.read(end, chunk, 8);
    binLength = readU32(chunk);
    binType = readU32(chunk + 4);
    if (std::uint64_t(binLength) + end + 8 > size)
      throw InputError(file, "GLB BIN chunk",
                       "declares " + std::to_string(binLength) + " bytes, past the end of the file");
    doc.hasBin = true;
    // tinygltf's own conditions on the BIN chunk.
    doc.binUsable = end + 12 <= size && binLength >= 4 && binLength % 4 == 0 && binType == 0x004E4942u;
  }
  doc.binUsable = doc.binUsable && chunkLength >= 1;
  doc.json = in.readString(20, chunkLength);
  if (withBin && doc.hasBin && doc.binUsable) {
    doc.bin.resize(binLength);
    in.read(end + 8, doc.bin.data(), binLength);
  }
}

Document readDocumentFile(const std::string& file, bool withBin) {
  InputFile in(file);
  Document doc;
  if (in.size() > 0xFFFFFFF0u)
    throw InputError(file, "", "the file is larger than 4 GiB, which tinygltf cannot load");
  char magic[4] = {0, 0, 0, 0};
  if (in.size() >= 4) in.read(0, magic, 4);
  doc.glb = in.size() >= 4 && std::memcmp(magic, "glTF", 4) == 0;
  if (doc.glb)
    readGlb(file, in, withBin, doc);
  else
    doc.json = in.readString(0, std::size_t(in.size()));
  return doc;
}

// The whole file as tinygltf reads it, for the path where tinygltf sees the original bytes.
std::vector<unsigned char> readWholeFile(const std::string& path) {
  InputFile in(path);
  std::vector<unsigned char> bytes(std::size_t(in.size()));
  in.read(0, bytes.data(), bytes.size());
  return bytes;
}

// A data URI as tinygltf decodes it (its media types, base64), when the loader's strict
// decoding gives the same bytes: the whole payload base64 with at most its final padding.
// False for anything else, which tinygltf then judges on the original file.
bool decodeDataUri(const char* uri, std::size_t size, std::vector<unsigned char>& out) {
  static const char* const kHeaders[] = {"data:application/octet-stream;base64,",
                                         "data:image/jpeg;base64,",
                                         "data:image/png;base64,",
                                         "data:image/bmp;base64,",
                                         "data:image/gif;base64,",
                                         "data:text/plain;base64,",
                                         "data:application/gltf-buffer;base64,"};
  std::size_t start = 0;
  for (const char* h : kHeaders)
    if (size >= std::strlen(h) && std::memcmp(uri, h, std::strlen(h)) == 0) {
      start = std::strlen(h);
      break;
    }
  if (start == 0) return false;
  static const auto kValues = [] {
    std::array<signed char, 256> v{};
    v.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int k = 0; k < 64; ++k) v[static_cast<unsigned char>(alphabet[k])] = static_cast<signed char>(k);
    return v;
  }();
  std::size_t end = size;
  if (end > start && uri[end - 1] == '=') --end;
  if (end > start && uri[end - 1] == '=') --end;
  const std::size_t n = end - start;
  if (n % 4 == 1) return false;
  if (size != end && (size - start) % 4 != 0) return false;  // padding only completes a group
  out.resize(n / 4 * 3 + (n % 4 == 0 ? 0 : n % 4 - 1));
  const unsigned char* in = reinterpret_cast<const unsigned char*>(uri) + start;
  unsigned char* o = out.data();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4, o += 3) {
    const int a = kValues[in[i]], b = kValues[in[i + 1]], c = kValues[in[i + 2]], d = kValues[in[i + 3]];
    if ((a | b | c | d) < 0) return false;
    const std::uint32_t v =
        std::uint32_t(a) << 18 | std::uint32_t(b) << 12 | std::uint32_t(c) << 6 | std::uint32_t(d);
    o[0] = static_cast<unsigned char>(v >> 16);
    o[1] = static_cast<unsigned char>(v >> 8);
    o[2] = static_cast<unsigned char>(v);
  }
  if (i < n) {  // 2 or 3 characters: 1 or 2 bytes
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const int x = i + k < n ? kValues[in[i + k]] : 0;
      if (x < 0) return false;
      v = v << 6 | std::uint32_t(x);
    }
    o[0] = static_cast<unsigned char>(v >> 16);
    if (n - i == 3) o[1] = static_cast<unsigned char>(v >> 8);
  }
  return !out.empty();
}

// ---- data URIs, cut out of the JSON text before it is parsed ----
//
// A base64 buffer can be nearly all of a .gltf file, and a general JSON parser reads a string
// one character at a time (nlohmann's takes about a second for 32 MB). So before parsing, each
// `"uri": "data:..."` string value that decodeDataUri accepts is decoded once, here, and its
// text in the document is replaced by a short placeholder. The placeholder keeps the URI's header ("data:...;
// base64,") so the checks on a buffer's uri read it as they read the original; the loader
// then takes the decoded bytes for that buffer.
//
// This changes nothing the loader reports: the caller parses the original text again when the
// edited one fails to parse (for the parser's own message, with its offsets) or when a
// placeholder is anywhere but a buffer's uri (an image's data URI, a "uri" key in extras).

constexpr const char* kPlaceholderMark = "#shadelab-extracted-";

struct ExtractedUris {
  std::vector<std::vector<unsigned char>> bytes;  // by placeholder number
  // The placeholder's number, or -1 when `uri` is not one.
  long find(const std::string& uri) const {
    const std::size_t at = uri.find(kPlaceholderMark);
    if (at == std::string::npos) return -1;
    const std::string number = uri.substr(at + std::strlen(kPlaceholderMark));
    if (number.empty() || number.size() > 9 || number.find_first_not_of("0123456789") != std::string::npos)
      return -1;
    const long k = std::stol(number);
    return k < long(bytes.size()) ? k : -1;
  }
};

// The end (closing quote) of the JSON string opening at text[open], or npos.
std::size_t jsonStringEnd(const std::string& text, std::size_t open) {
  for (std::size_t at = open + 1;;) {
    const std::size_t q = text.find('"', at);
    if (q == std::string::npos) return q;
    std::size_t backslashes = 0;
    while (q - backslashes > open + 1 && text[q - 1 - backslashes] == '\\') ++backslashes;
    if (backslashes % 2 == 0) return q;
    at = q + 1;
  }
}

ExtractedUris extractDataUris(std::string& text) {
  ExtractedUris out;
  if (text.find(kPlaceholderMark) != std::string::npos) return out;  // never mistake the file's own text
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::string edited;      // built only once a URI is cut out
  std::size_t copied = 0;  // text[0, copied) is in `edited`
  for (std::size_t at = 0;;) {
    const std::size_t open = text.find('"', at);
    if (open == std::string::npos) break;
    const std::size_t close = jsonStringEnd(text, open);
    if (close == std::string::npos) break;
    at = close + 1;
    if (close - open != 4 || text.compare(open + 1, 3, "uri") != 0) continue;
    std::size_t v = close + 1;
    while (v < text.size() && isSpace(text[v])) ++v;
    if (v >= text.size() || text[v] != ':') continue;  // a "uri" value, not a key
    ++v;
    while (v < text.size() && isSpace(text[v])) ++v;
    if (v >= text.size() || text[v] != '"') continue;
    const std::size_t valueEnd = jsonStringEnd(text, v);
    if (valueEnd == std::string::npos) break;
    at = valueEnd + 1;
    const char* value = text.data() + v + 1;
    const std::size_t size = valueEnd - v - 1;
    if (size < 5 || std::memcmp(value, "data:", 5) != 0) continue;
    std::vector<unsigned char> bytes;
    if (!decodeDataUri(value, size, bytes)) continue;  // (a backslash, for one, is not base64)
    const std::size_t header = std::string_view(value, size).find(";base64,") + 8;
    if (edited.empty()) edited.reserve(text.size() / 16);
    edited.append(text, copied, v + 1 + header - copied);
    edited += kPlaceholderMark + std::to_string(out.bytes.size());
    copied = valueEnd;  // from the closing quote on
    out.bytes.push_back(std::move(bytes));
  }
  if (!out.bytes.empty()) {
    edited.append(text, copied, std::string::npos);
    text.swap(edited);
  }
  return out;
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
    Document document = readDocument(true);
    const bool glb = document.glb;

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

    // 2. The buffers' bytes (the GLB BIN chunk, data URIs, files), each decoded once.
    loadBuffers(document);

    // 3. The data: decode and check it, then flatten into eye space.
    traverse(roots);
    if (instances_.empty())
      throw InputError(file_, sceneWhere_,
                       "the scene has no node with a mesh, so there is nothing to render; add a "
                       "mesh node to the scene's node tree");
    decodeAll();
    warnNonFiniteInUndrawnMeshes();
    // Every accessor is decoded: the buffers' bytes are no longer needed.
    bufferBytes_.clear();
    model_ = tinygltf::Model();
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
    readDocument(false);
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

  // The file, its JSON parsed (the text itself is dropped); with `withBin`, a GLB's BIN chunk.
  Document readDocument(bool withBin) {
    Document doc = readDocumentFile(file_, withBin);
    extracted_ = extractDataUris(doc.json);
    if (extracted_.bytes.empty()) {
      doc_ = parseJson(file_, doc.json);
    } else {
      std::optional<Json> edited;
      try {
        edited = parseJson(file_, doc.json);
      } catch (const InputError&) {
      }
      if (edited && placeholdersAreBufferUris(*edited)) {
        doc_ = std::move(*edited);
      } else {  // the original text, for the parser's own verdict and message
        extracted_ = {};
        doc_ = parseJson(file_, readDocumentFile(file_, false).json);
      }
    }
    std::string().swap(doc.json);
    root_.emplace(&doc_, "", &file_);
    scene_.sourceFile = file_;
    checkAsset();
    return doc;
  }
  void warn(const std::string& w) { scene_.warnings.push_back(w); }

  // Every placeholder of extracted_ is the uri of one buffer, and no other string holds one.
  bool placeholdersAreBufferUris(const Json& doc) const {
    std::size_t found = 0;
    const auto buffers = doc.is_object() ? doc.find("buffers") : doc.end();
    if (buffers != doc.end() && buffers->is_array())
      for (const Json& b : *buffers) {
        const auto uri = b.is_object() ? b.find("uri") : b.end();
        if (uri != b.end() && uri->is_string() && extracted_.find(uri->get_ref<const std::string&>()) >= 0)
          ++found;
      }
    return found == extracted_.bytes.size() && countPlaceholders(doc) == found;
  }
  static std::size_t countPlaceholders(const Json& j) {
    if (j.is_string()) return j.get_ref<const std::string&>().find(kPlaceholderMark) != std::string::npos;
    std::size_t n = 0;
    if (j.is_object())
      for (auto it = j.begin(); it != j.end(); ++it)
        n += (it.key().find(kPlaceholderMark) != std::string::npos) + countPlaceholders(*it);
    else if (j.is_array())
      for (const Json& e : j) n += countPlaceholders(e);
    return n;
  }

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

  // The buffers' bytes, decoded once. The loader reads the GLB BIN chunk and decodes base64
  // data URIs itself; tinygltf then reads the document with those buffers' uris replaced by
  // names its file callbacks serve from memory (so it copies and decodes nothing, and reads
  // only external .bin files, as before), and it still judges everything else in the file as
  // it always did. Whenever the loader's own decoding would not give exactly what tinygltf
  // would (a BIN chunk or data URI tinygltf refuses, a size that differs from byteLength), or
  // tinygltf refuses the document, tinygltf loads the original file instead, so its verdict
  // and its message stay those of the file itself.
  void loadBuffers(Document& document) {
    std::string err;
    if (!loadBuffersInMemory(document, err)) {
      document.bin = {};
      model_ = tinygltf::Model();
      err.clear();
      if (!loadOriginalThroughTinygltf(document.glb, err)) throwTinygltfError(err);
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
      bufferBytes_.push_back(model_.buffers[i].data.data());
    }
  }

  std::string tinygltfBaseDir() const { return std::filesystem::path(file_).parent_path().string(); }

  // What tinygltf would do with the original file (and did, before the loader decoded buffers).
  bool loadOriginalThroughTinygltf(bool glb, std::string& err) {
    const std::vector<unsigned char> bytes = readWholeFile(file_);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    std::string twarn;
    const std::string baseDir = tinygltfBaseDir();
    try {
      return glb ? loader.LoadBinaryFromMemory(&model_, &err, &twarn, bytes.data(), unsigned(bytes.size()),
                                               baseDir)
                 : loader.LoadASCIIFromString(&model_, &err, &twarn,
                                              reinterpret_cast<const char*>(bytes.data()),
                                              unsigned(bytes.size()), baseDir);
    } catch (const std::exception& e) {
      err += e.what();
      return false;
    }
  }

  [[noreturn]] void throwTinygltfError(std::string err) const {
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

  // The buffers tinygltf's file callbacks serve from memory, by the path it asks for.
  struct MemoryFiles {
    std::vector<std::pair<std::string, std::vector<unsigned char>>> files;
    std::vector<unsigned char>* find(const std::string& path) {
      for (auto& [name, bytes] : files)
        if (name == path) return &bytes;
      return nullptr;
    }
  };
  static bool memoryFileExists(const std::string& path, void* user) {
    return static_cast<MemoryFiles*>(user)->find(path) || tinygltf::FileExists(path, nullptr);
  }
  static std::string memoryExpandFilePath(const std::string& path, void*) {
    return tinygltf::ExpandFilePath(path, nullptr);
  }
  static bool memoryReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                                  void* user) {
    if (std::vector<unsigned char>* bytes = static_cast<MemoryFiles*>(user)->find(path)) {
      out->swap(*bytes);  // handed over, not copied
      return true;
    }
    return tinygltf::ReadWholeFile(out, err, path, nullptr);
  }
  static bool memoryWriteWholeFile(std::string* err, const std::string& path,
                                   const std::vector<unsigned char>& contents, void*) {
    return tinygltf::WriteWholeFile(err, path, contents, nullptr);
  }

  // The loader's own decoding of the BIN chunk and the data URIs, then tinygltf on the rest.
  // False (with tinygltf's message in err when it refused) to fall back to the original file.
  bool loadBuffersInMemory(Document& document, std::string& err) {
    if (document.glb && !document.binUsable) return false;
    const std::string baseDir = tinygltfBaseDir();
    MemoryFiles memory;
    for (std::size_t i = 0; i < layout_.buffers.size(); ++i) {
      Json& buffer = doc_.at("buffers").at(i);
      const std::uint64_t byteLength = layout_.buffers[i].byteLength;
      std::vector<unsigned char> bytes;
      auto uri = buffer.find("uri");
      if (uri == buffer.end()) {
        // checkBufferUris: only a GLB's buffers[0]. tinygltf copies byteLength bytes of a
        // non-empty BIN chunk at least that long.
        if (!document.hasBin || document.bin.size() < byteLength) return false;
        bytes = std::move(document.bin);
        bytes.resize(std::size_t(byteLength));
      } else {
        const std::string& text = uri->get_ref<const std::string&>();
        if (text.rfind("data:", 0) != 0) continue;  // a file: tinygltf reads it
        const long k = extracted_.find(text);
        if (k >= 0)
          bytes = std::move(extracted_.bytes[std::size_t(k)]);
        else if (!decodeDataUri(text.data(), text.size(), bytes))
          return false;
        if (bytes.size() != byteLength) return false;
      }
      // A name no real file has, unchanged by tinygltf's URI decoding; the uri's own text (a
      // data URI can be most of the file) is dropped here.
      const std::string name = "shadelab-decoded-buffer-" + std::to_string(i);
      buffer["uri"] = name;
      memory.files.emplace_back(
          baseDir.empty() ? name : (baseDir.back() == '/' ? baseDir : baseDir + "/") + name,
          std::move(bytes));
    }
    document.bin = {};

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    loader.SetFsCallbacks(
        {&memoryFileExists, &memoryExpandFilePath, &memoryReadWholeFile, &memoryWriteWholeFile, &memory});
    std::string text = doc_.dump();
    std::string twarn;
    bool ok = false;
    try {
      if (document.glb) {
        // The same container, its JSON chunk the edited document and no BIN chunk.
        while (text.size() % 4 != 0) text += ' ';
        std::vector<unsigned char> glb(20 + text.size());
        const std::uint32_t header[5] = {0x46546C67u, 2u, std::uint32_t(glb.size()),
                                         std::uint32_t(text.size()), 0x4E4F534Au};
        std::memcpy(glb.data(), header, 20);
        std::memcpy(glb.data() + 20, text.data(), text.size());
        ok = loader.LoadBinaryFromMemory(&model_, &err, &twarn, glb.data(), unsigned(glb.size()), baseDir);
      } else {
        ok = loader.LoadASCIIFromString(&model_, &err, &twarn, text.data(), unsigned(text.size()), baseDir);
      }
    } catch (const std::exception&) {
      ok = false;
    }
    return ok;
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

  // The Khronos glTF validator reports a non-finite float in any accessor. Those of the drawn
  // meshes are refused where they are decoded; those of meshes no drawn node uses change no
  // image, so they are a warning (one per accessor) naming the accessor, not a refusal.
  void warnNonFiniteInUndrawnMeshes() {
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

  std::vector<double> decode(const JsonNode& ref) {
    const std::size_t a = ref.index(layout_.accessors.size(), "accessors");
    return gltf::decodeAccessor(layout_, bufferBytes_, a, file_, ref.path());
  }

  // A VEC3 accessor (POSITION, NORMAL: checkMeshes proved the type), decoded straight into
  // vectors, every number checked finite.
  std::vector<glm::dvec3> decodeVec3(const JsonNode& ref) {
    static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "glm::dvec3 is three packed doubles");
    const std::size_t a = ref.index(layout_.accessors.size(), "accessors");
    SHADELAB_CHECK_EQ(layout_.accessors[a].components, 3);
    std::vector<glm::dvec3> out(std::size_t(layout_.accessors[a].count));
    double* values = &out.data()->x;
    gltf::decodeAccessorInto(layout_, bufferBytes_, a, values, file_, ref.path());
    requireFinite(values, 3 * out.size(), 3, ref);
    return out;
  }

  void requireFinite(const double* values, std::size_t n, std::size_t components, const JsonNode& ref) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(values[i]))
        ref.fail("element " + std::to_string(i / components) + " of " +
                 layout_.accessors[ref.index(layout_.accessors.size(), "accessors")].path +
                 " is not finite (NaN or infinity); every number must be finite");
  }
  void requireFinite(const std::vector<double>& values, std::size_t components, const JsonNode& ref) {
    requireFinite(values.data(), values.size(), components, ref);
  }

  LocalPrimitive decodePrimitive(std::size_t m, std::size_t p) {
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

    // The element sequence: indices, or the vertices in order.
    std::vector<std::uint32_t> seq;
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
    if (ind.present()) {
      seq = gltf::decodeUnsigned(layout_, bufferBytes_, ind.index(layout_.accessors.size(), "accessors"),
                                 file_, ind.path());
      for (std::size_t i = 0; i < seq.size(); ++i)
        if (!(seq[i] < vertexCount))
          ind.fail("index " + std::to_string(i) + " is " + std::to_string(seq[i]) + ", past the " +
                   std::to_string(vertexCount) + " vertices of POSITION");
    } else {
      seq.resize(vertexCount);
      for (std::size_t i = 0; i < vertexCount; ++i) seq[i] = std::uint32_t(i);
    }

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

    // GL 2.1 table 2.12: the last vertex of each triangle (i + 2 of strips and fans), or with
    // provokingVertex "first": the first of an independent triangle, vertex i of a strip,
    // vertex i + 1 of a fan. `provoking` is the corner of v[] that holds it.
    out.triangles.reserve(mode == 4 ? n / 3 : n - 2);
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
  ExtractedUris extracted_;  // the data URIs cut out of the text before parsing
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
    placeInEyeSpace(mesh, std::move(in.positions), std::move(in.normals), scene.state.normalize, path,
                    in.name,
                    "transforming its positions into eye space overflows to a non-finite number; reduce the "
                    "positions");
    // As COLOR_0 of glTF: baseColorFactor * colour (a factor of 1 without a state material).
    mesh.colors.reserve(in.colors.size());
    for (const glm::dvec4& c : in.colors) mesh.colors.push_back(baseColor * c);
    mesh.triangles.reserve(in.indices.size() / 3);
    for (std::size_t i = 0; i + 2 < in.indices.size(); i += 3) {
      // An independent triangle's last or first corner, or a strip triangle's (mesh_import.h).
      const std::uint32_t provoking =
          in.provokingCorners.empty() ? (first ? 0u : 2u) : in.provokingCorners[i / 3][first ? 1 : 0];
      mesh.triangles.push_back({{in.indices[i], in.indices[i + 1], in.indices[i + 2]}, provoking});
    }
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
  for (std::string& w : lintScene(scene, path, options.viewport)) scene.warnings.push_back(std::move(w));
  return scene;
}

}  // namespace shadelab
