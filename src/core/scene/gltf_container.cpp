// The bytes of a glTF file (see gltf_container.h): the .gltf text or the GLB container, the
// base64 data URIs cut out of the JSON before it is parsed, and the buffers read through
// tinygltf with those bytes handed to it in memory.
//
// What this does not do: judge what the JSON says (gltf_validate.cpp), decode accessors
// (gltf_decode.cpp), or keep tinygltf's model past loadBuffers.
#include "src/core/scene/gltf_container.h"

#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include <tiny_gltf.h>

#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::gltf {

namespace {

constexpr int kMaxJsonDepth = 64;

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

std::size_t countPlaceholders(const Json& j) {
  if (j.is_string()) return j.get_ref<const std::string&>().find(kPlaceholderMark) != std::string::npos;
  std::size_t n = 0;
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      n += (it.key().find(kPlaceholderMark) != std::string::npos) + countPlaceholders(*it);
  else if (j.is_array())
    for (const Json& e : j) n += countPlaceholders(e);
  return n;
}

// Every placeholder of `extracted` is the uri of one buffer, and no other string holds one.
bool placeholdersAreBufferUris(const Json& doc, const ExtractedUris& extracted) {
  std::size_t found = 0;
  const auto buffers = doc.is_object() ? doc.find("buffers") : doc.end();
  if (buffers != doc.end() && buffers->is_array())
    for (const Json& b : *buffers) {
      const auto uri = b.is_object() ? b.find("uri") : b.end();
      if (uri != b.end() && uri->is_string() && extracted.find(uri->get_ref<const std::string&>()) >= 0)
        ++found;
    }
  return found == extracted.bytes.size() && countPlaceholders(doc) == found;
}

std::string tinygltfBaseDir(const std::string& file) {
  return std::filesystem::path(file).parent_path().string();
}

// What tinygltf would do with the original file (and did, before the loader decoded buffers).
bool loadOriginalThroughTinygltf(const std::string& file, bool glb, tinygltf::Model& model,
                                 std::string& err) {
  const std::vector<unsigned char> bytes = readWholeFile(file);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  std::string twarn;
  const std::string baseDir = tinygltfBaseDir(file);
  try {
    return glb ? loader.LoadBinaryFromMemory(&model, &err, &twarn, bytes.data(), unsigned(bytes.size()),
                                             baseDir)
               : loader.LoadASCIIFromString(&model, &err, &twarn, reinterpret_cast<const char*>(bytes.data()),
                                            unsigned(bytes.size()), baseDir);
  } catch (const std::exception& e) {
    err += e.what();
    return false;
  }
}

[[noreturn]] void throwTinygltfError(const std::string& file, std::string err) {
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
  throw InputError(file, where, "tinygltf cannot load the file: " + err);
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
bool memoryFileExists(const std::string& path, void* user) {
  return static_cast<MemoryFiles*>(user)->find(path) || tinygltf::FileExists(path, nullptr);
}
std::string memoryExpandFilePath(const std::string& path, void*) {
  return tinygltf::ExpandFilePath(path, nullptr);
}
bool memoryReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                         void* user) {
  if (std::vector<unsigned char>* bytes = static_cast<MemoryFiles*>(user)->find(path)) {
    out->swap(*bytes);  // handed over, not copied
    return true;
  }
  return tinygltf::ReadWholeFile(out, err, path, nullptr);
}
bool memoryWriteWholeFile(std::string* err, const std::string& path,
                          const std::vector<unsigned char>& contents, void*) {
  return tinygltf::WriteWholeFile(err, path, contents, nullptr);
}

// The loader's own decoding of the BIN chunk and the data URIs, then tinygltf on the rest.
// False (with tinygltf's message in err when it refused) to fall back to the original file.
bool loadBuffersInMemory(const std::string& file, Document& document, Json& json, ExtractedUris& extracted,
                         const BufferLayout& layout, tinygltf::Model& model, std::string& err) {
  if (document.glb && !document.binUsable) return false;
  const std::string baseDir = tinygltfBaseDir(file);
  MemoryFiles memory;
  for (std::size_t i = 0; i < layout.buffers.size(); ++i) {
    Json& buffer = json.at("buffers").at(i);
    const std::uint64_t byteLength = layout.buffers[i].byteLength;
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
      const long k = extracted.find(text);
      if (k >= 0)
        bytes = std::move(extracted.bytes[std::size_t(k)]);
      else if (!decodeDataUri(text.data(), text.size(), bytes))
        return false;
      if (bytes.size() != byteLength) return false;
    }
    // A name no real file has, unchanged by tinygltf's URI decoding; the uri's own text (a
    // data URI can be most of the file) is dropped here.
    const std::string name = "shadelab-decoded-buffer-" + std::to_string(i);
    buffer["uri"] = name;
    memory.files.emplace_back(
        baseDir.empty() ? name : (baseDir.back() == '/' ? baseDir : baseDir + "/") + name, std::move(bytes));
  }
  document.bin = {};

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skipImage, nullptr);
  loader.SetFsCallbacks(
      {&memoryFileExists, &memoryExpandFilePath, &memoryReadWholeFile, &memoryWriteWholeFile, &memory});
  std::string text = json.dump();
  std::string twarn;
  bool ok = false;
  try {
    if (document.glb) {
      // The same container, its JSON chunk the edited document and no BIN chunk.
      while (text.size() % 4 != 0) text += ' ';
      std::vector<unsigned char> glb(20 + text.size());
      const std::uint32_t header[5] = {0x46546C67u, 2u, std::uint32_t(glb.size()), std::uint32_t(text.size()),
                                       0x4E4F534Au};
      std::memcpy(glb.data(), header, 20);
      std::memcpy(glb.data() + 20, text.data(), text.size());
      ok = loader.LoadBinaryFromMemory(&model, &err, &twarn, glb.data(), unsigned(glb.size()), baseDir);
    } else {
      ok = loader.LoadASCIIFromString(&model, &err, &twarn, text.data(), unsigned(text.size()), baseDir);
    }
  } catch (const std::exception&) {
    ok = false;
  }
  return ok;
}

}  // namespace

// The buffers' bytes, decoded once. The loader reads the GLB BIN chunk and decodes base64
// data URIs itself; tinygltf then reads the document with those buffers' uris replaced by
// names its file callbacks serve from memory (so it copies and decodes nothing, and reads
// only external .bin files, as before), and it still judges everything else in the file as
// it always did. Whenever the loader's own decoding would not give exactly what tinygltf
// would (a BIN chunk or data URI tinygltf refuses, a size that differs from byteLength), or
// tinygltf refuses the document, tinygltf loads the original file instead, so its verdict
// and its message stay those of the file itself.
std::vector<std::vector<unsigned char>> loadBuffers(const std::string& file, Document& document, Json& json,
                                                    ExtractedUris& extracted, const BufferLayout& layout) {
  tinygltf::Model model;
  std::string err;
  if (!loadBuffersInMemory(file, document, json, extracted, layout, model, err)) {
    document.bin = {};
    model = tinygltf::Model();
    err.clear();
    if (!loadOriginalThroughTinygltf(file, document.glb, model, err)) throwTinygltfError(file, err);
  }
  if (model.buffers.size() != layout.buffers.size())
    throw InputError(file, "buffers",
                     "tinygltf loaded " + std::to_string(model.buffers.size()) + " buffers, the file lists " +
                         std::to_string(layout.buffers.size()));
  for (std::size_t i = 0; i < layout.buffers.size(); ++i) {
    if (model.buffers[i].data.size() < layout.buffers[i].byteLength)
      throw InputError(file, "buffers[" + std::to_string(i) + "]",
                       "holds " + std::to_string(model.buffers[i].data.size()) + " bytes but byteLength is " +
                           std::to_string(layout.buffers[i].byteLength) + "; fix byteLength or the data");
  }
  std::vector<std::vector<unsigned char>> bytes;
  for (tinygltf::Buffer& buffer : model.buffers) bytes.push_back(std::move(buffer.data));
  return bytes;
}

// The file, its JSON parsed (the text itself is dropped) with the data URIs cut out of it, and
// with `withBin` a GLB's BIN chunk.
ParsedDocument readDocument(const std::string& file, bool withBin) {
  ParsedDocument parsed;
  Document& doc = parsed.container;
  doc = readDocumentFile(file, withBin);
  parsed.extracted = extractDataUris(doc.json);
  if (parsed.extracted.bytes.empty()) {
    parsed.json = parseJson(file, doc.json);
  } else {
    std::optional<Json> edited;
    try {
      edited = parseJson(file, doc.json);
    } catch (const InputError&) {
    }
    if (edited && placeholdersAreBufferUris(*edited, parsed.extracted)) {
      parsed.json = std::move(*edited);
    } else {  // the original text, for the parser's own verdict and message
      parsed.extracted = {};
      parsed.json = parseJson(file, readDocumentFile(file, false).json);
    }
  }
  std::string().swap(doc.json);
  return parsed;
}

}  // namespace shadelab::gltf
