#include "src/core/scene/mesh_import.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "src/core/util/error.h"

namespace shadelab {

namespace {

enum class Format { Obj, Ply, Stl, Off };

std::optional<Format> formatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return Format::Obj;
  if (ext == ".ply") return Format::Ply;
  if (ext == ".stl") return Format::Stl;
  if (ext == ".off") return Format::Off;
  return std::nullopt;
}

const char* hintOf(Format f) {
  switch (f) {
    case Format::Obj: return "obj";
    case Format::Ply: return "ply";
    case Format::Stl: return "stl";
    case Format::Off: return "off";
  }
  return "";
}

const char* nameOf(Format f) {
  switch (f) {
    case Format::Obj: return "OBJ";
    case Format::Ply: return "PLY";
    case Format::Stl: return "STL";
    case Format::Off: return "OFF";
  }
  return "";
}

std::string readWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "",
                     std::string("is a directory; give a mesh file (") + meshFileExtensions() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "", "cannot read the file");
  return bytes;
}

std::string lineLabel(std::size_t line) {
  return "line " + std::to_string(line);
}

bool parseDouble(const std::string& token, double& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

bool parseInteger(const std::string& token, long long& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end == token.c_str() + token.size();
}

std::vector<std::string> splitWhitespace(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// What the structural walk of a file learned, for checking what assimp gives back.
struct FileFacts {
  // The faces of three or more vertices the file declares (OBJ `f` lines, PLY `face`
  // elements, STL facets, OFF faces). assimp must return at least as many: some files (a PLY
  // with two face elements, for one) come back with faces missing and no error.
  std::uint64_t polygons = 0;
  // PLY only: the file has an `element tristrips` with a vertex_indices list, which assimp
  // does not read (it returns one wrong triangle); `strips` holds those lists one after the
  // other, each restart and the end of each list written as -1.
  bool hasStrips = false;
  std::vector<std::int64_t> strips;
  std::uint64_t plyVertices = 0;  // the vertex element's count
};

// ---- OBJ: every index in range and every number finite, by line, before assimp reads it ----

FileFacts checkObj(const std::string& file, const std::string& text) {
  FileFacts facts;
  std::size_t counts[3] = {0, 0, 0};  // v, vt, vn defined so far
  static const char* kKinds[3] = {"vertex", "texture coordinate", "normal"};
  static const char* kLines[3] = {"v", "vt", "vn"};
  std::size_t lineNo = 0, pos = 0;
  while (pos < text.size()) {
    // One logical line: a trailing backslash continues it (as assimp reads it).
    std::string line;
    const std::size_t first = lineNo + 1;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::string part = text.substr(pos, end - pos);
      pos = end + 1;
      ++lineNo;
      if (!part.empty() && part.back() == '\r') part.pop_back();
      const bool continued = !part.empty() && part.back() == '\\';
      if (continued) part.pop_back();
      line += part + " ";
      if (!continued) break;
    }
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> tok = splitWhitespace(line);
    if (tok.empty()) continue;
    const std::string& key = tok[0];
    const std::string where = lineLabel(first);
    if (key == "v" || key == "vn") {
      const int kind = key == "v" ? 0 : 2;
      if (tok.size() < 4)
        throw InputError(file, where,
                         std::string("a '") + key + "' line needs 3 numbers, this one has " +
                             std::to_string(tok.size() - 1) + "; write '" + key + " X Y Z'");
      for (std::size_t k = 1; k < tok.size(); ++k) {
        double v = 0;
        if (!parseDouble(tok[k], v))
          throw InputError(file, where, "'" + tok[k] + "' is not a number; write '" + key + " X Y Z'");
        if (!std::isfinite(v))
          throw InputError(file, where,
                           std::string("the ") + kKinds[kind] + " has the non-finite value '" + tok[k] +
                               "'; every number must be finite");
      }
      ++counts[kind];
    } else if (key == "vt") {
      ++counts[1];
    } else if (key == "f" || key == "l" || key == "p") {
      if (key == "f" && tok.size() >= 4) ++facts.polygons;
      for (std::size_t k = 1; k < tok.size(); ++k) {
        // v, v/vt, v//vn or v/vt/vn
        std::vector<std::string> parts{""};
        for (char c : tok[k]) {
          if (c == '/')
            parts.emplace_back();
          else
            parts.back() += c;
        }
        if (parts.size() > 3)
          throw InputError(file, where,
                           "'" + tok[k] + "' has more than three indices; write v, v/vt, v//vn or v/vt/vn");
        for (std::size_t slot = 0; slot < parts.size(); ++slot) {
          const std::string& num = parts[slot];
          if (num.empty()) {
            if (slot == 0)
              throw InputError(file, where, "'" + tok[k] + "' has no vertex index; write 'f 1 2 3'");
            continue;
          }
          long long index = 0;
          if (!parseInteger(num, index))
            throw InputError(file, where,
                             "'" + tok[k] + "': '" + num + "' is not an index; write 'f 1 2 3' (or v/vt/vn)");
          const long long n = (long long)counts[slot];
          if (index == 0)
            throw InputError(file, where,
                             std::string(kKinds[slot]) + " index 0 in '" + tok[k] +
                                 "'; OBJ indices start at 1 (negative ones count back from the last)");
          if (index > n || index < -n)
            throw InputError(file, where,
                             std::string(kKinds[slot]) + " index " + num + " in '" + key + " ...' but only " +
                                 std::to_string(n) + " '" + kLines[slot] +
                                 "' lines come before this line; indices must refer to lines above (1 to " +
                                 std::to_string(n) + ", or -1 to -" + std::to_string(n) + ")");
        }
      }
    }
  }
  return facts;
}

// ---- PLY: the header, and the body walked against it (ascii or binary) ----

struct PlyProperty {
  std::string name;
  int size = 0;       // bytes of a scalar (or of a list's items)
  int countSize = 0;  // a list: bytes of its count; 0 for a scalar
  bool isFloat = false, isSigned = false, countSigned = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

bool plyType(const std::string& t, int& size, bool& isFloat, bool& isSigned) {
  static const struct {
    const char* name;
    int size;
    bool isFloat, isSigned;
  } kTypes[] = {{"char", 1, false, true},    {"int8", 1, false, true},    {"uchar", 1, false, false},
                {"uint8", 1, false, false},  {"short", 2, false, true},   {"int16", 2, false, true},
                {"ushort", 2, false, false}, {"uint16", 2, false, false}, {"int", 4, false, true},
                {"int32", 4, false, true},   {"uint", 4, false, false},   {"uint32", 4, false, false},
                {"float", 4, true, true},    {"float32", 4, true, true},  {"double", 8, true, true},
                {"float64", 8, true, true}};
  for (const auto& k : kTypes)
    if (t == k.name) {
      size = k.size;
      isFloat = k.isFloat;
      isSigned = k.isSigned;
      return true;
    }
  return false;
}

// A binary value as a double (for counts and vertex indices).
double plyValue(const unsigned char* p, int size, bool isFloat, bool isSigned, bool bigEndian) {
  unsigned char b[8];
  for (int i = 0; i < size; ++i) b[i] = bigEndian ? p[size - 1 - i] : p[i];
  if (isFloat) {
    if (size == 4) {
      float f;
      std::memcpy(&f, b, 4);
      return f;
    }
    double d;
    std::memcpy(&d, b, 8);
    return d;
  }
  std::uint64_t u = 0;
  for (int i = size - 1; i >= 0; --i) u = (u << 8) | b[i];
  if (isSigned && size < 8 && (u >> (8 * size - 1)) != 0)
    return double(std::int64_t(u) - (std::int64_t(1) << (8 * size)));
  return double(u);
}

bool isIndexList(const PlyProperty& p) {
  return p.countSize > 0 && (p.name == "vertex_indices" || p.name == "vertex_index");
}
bool isVertexIndexList(const PlyElement& e, const PlyProperty& p) {
  return e.name == "face" && isIndexList(p);
}
bool isStripList(const PlyElement& e, const PlyProperty& p) {
  return e.name == "tristrips" && isIndexList(p);
}

FileFacts checkPly(const std::string& file, const std::string& text) {
  FileFacts facts;
  // The header: lines up to end_header.
  std::size_t pos = 0, lineNo = 0;
  std::vector<PlyElement> elements;
  std::string format;
  bool ended = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> tok = splitWhitespace(line);
    const std::string where = "header " + lineLabel(lineNo);
    if (lineNo == 1) {
      if (tok.size() != 1 || (tok[0] != "ply" && tok[0] != "PLY"))
        throw InputError(file, where, "a PLY file starts with the line 'ply'; this is not a PLY file");
      continue;
    }
    if (tok.empty() || tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "end_header") {
      ended = true;
      break;
    }
    if (tok[0] == "format") {
      if (tok.size() < 2 ||
          (tok[1] != "ascii" && tok[1] != "binary_little_endian" && tok[1] != "binary_big_endian"))
        throw InputError(file, where,
                         "unknown format; write 'format ascii 1.0', 'format binary_little_endian 1.0' or "
                         "'format binary_big_endian 1.0'");
      format = tok[1];
    } else if (tok[0] == "element") {
      long long count = -1;
      if (tok.size() != 3 || !parseInteger(tok[2], count) || count < 0 || count > 0xFFFFFFFFll)
        throw InputError(file, where, "write 'element NAME COUNT' with a count from 0 to 4294967295");
      elements.push_back({tok[1], std::uint64_t(count), {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) throw InputError(file, where, "a property must follow an 'element' line");
      PlyProperty p;
      bool ok = false;
      if (tok.size() == 5 && tok[1] == "list") {
        bool countFloat = false, ignored = false;
        ok = plyType(tok[2], p.countSize, countFloat, p.countSigned) && !countFloat &&
             plyType(tok[3], p.size, p.isFloat, ignored);
        p.isSigned = ignored;
        p.name = tok[4];
      } else if (tok.size() == 3) {
        ok = plyType(tok[1], p.size, p.isFloat, p.isSigned);
        p.name = tok[2];
      }
      if (!ok)
        throw InputError(file, where,
                         "write 'property TYPE NAME' or 'property list COUNT-TYPE ITEM-TYPE NAME' with "
                         "the PLY types (uchar, int, float, ...; a list count is an integer type)");
      elements.back().properties.push_back(p);
    } else {
      throw InputError(file, where, "'" + tok[0] + "' is not a PLY header keyword");
    }
  }
  if (!ended) throw InputError(file, "header", "has no 'end_header' line (truncated?)");
  if (format.empty()) throw InputError(file, "header", "has no 'format' line");
  std::uint64_t vertexCount = 0;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") vertexCount = e.count;
    for (const PlyProperty& p : e.properties) facts.hasStrips = facts.hasStrips || isStripList(e, p);
  }
  facts.plyVertices = vertexCount;

  const auto elementLabel = [](const PlyElement& e, std::uint64_t i) {
    return "element " + e.name + " " + std::to_string(i);
  };
  const auto truncated = [&](const PlyElement& e, std::uint64_t i, const std::string& extra) {
    throw InputError(file, elementLabel(e, i),
                     "the file ends here" + extra + ", but the header declares " + std::to_string(e.count) +
                         " " + e.name + " elements (truncated?); fix the count in 'element " + e.name +
                         "' or complete the file");
  };
  const auto checkIndex = [&](const PlyElement& e, std::uint64_t i, double v, std::size_t lineOfValue) {
    if (v < 0 || v >= double(vertexCount) || v != std::floor(v))
      throw InputError(file, elementLabel(e, i) + (lineOfValue ? " (" + lineLabel(lineOfValue) + ")" : ""),
                       "vertex index " + std::to_string((long long)v) + " >= " + std::to_string(vertexCount) +
                           " vertices; every index must be below the vertex count");
  };
  // A strip's item: -1 restarts the strip (as does the all-ones value of an unsigned item
  // type, the same bits); anything else is a vertex index.
  const auto stripItem = [&](const PlyElement& e, std::uint64_t i, const PlyProperty& p, double v,
                             std::size_t lineOfValue) {
    const bool restart = v == -1.0 || (!p.isSigned && !p.isFloat && v == std::ldexp(1.0, 8 * p.size) - 1.0);
    if (restart) {
      facts.strips.push_back(-1);
      return;
    }
    if (v < 0 || v >= double(vertexCount) || v != std::floor(v))
      throw InputError(file, elementLabel(e, i) + (lineOfValue ? " (" + lineLabel(lineOfValue) + ")" : ""),
                       "strip vertex index " + std::to_string((long long)v) + " is not one of the " +
                           std::to_string(vertexCount) +
                           " vertices; a strip lists vertex indices from 0, and -1 to restart it");
    facts.strips.push_back(std::int64_t(v));
  };

  if (format == "ascii") {
    // Tokens with their line numbers, walked element by element.
    std::size_t line = lineNo + 1;
    std::size_t i = pos;
    const auto next = [&](std::string& token, std::size_t& tokenLine) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
        if (text[i] == '\n') ++line;
        ++i;
      }
      if (i >= text.size()) return false;
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      token = text.substr(start, i - start);
      tokenLine = line;
      return true;
    };
    std::string token;
    std::size_t tokenLine = 0;
    for (const PlyElement& e : elements) {
      for (std::uint64_t k = 0; k < e.count; ++k)
        for (const PlyProperty& p : e.properties) {
          if (!next(token, tokenLine)) truncated(e, k, "");
          double v = 0;
          if (!parseDouble(token, v))
            throw InputError(file, elementLabel(e, k) + " (" + lineLabel(tokenLine) + ")",
                             "'" + token + "' is not a number (property " + p.name + ")");
          if (p.countSize == 0) continue;
          if (v < 0 || v != std::floor(v) || v > 1e6)
            throw InputError(
                file, elementLabel(e, k) + " (" + lineLabel(tokenLine) + ")",
                "list count '" + token + "' of " + p.name + " must be a whole number from 0 to 1e6");
          if (isVertexIndexList(e, p) && v >= 3) ++facts.polygons;
          for (std::uint64_t n = 0; n < std::uint64_t(v); ++n) {
            if (!next(token, tokenLine)) truncated(e, k, " inside its " + p.name + " list");
            double item = 0;
            if (!parseDouble(token, item))
              throw InputError(file, elementLabel(e, k) + " (" + lineLabel(tokenLine) + ")",
                               "'" + token + "' is not a number (list " + p.name + ")");
            if (isVertexIndexList(e, p)) checkIndex(e, k, item, tokenLine);
            if (isStripList(e, p)) stripItem(e, k, p, item, tokenLine);
          }
          if (isStripList(e, p)) facts.strips.push_back(-1);
        }
    }
    return facts;
  }

  const bool big = format == "binary_big_endian";
  const unsigned char* data = reinterpret_cast<const unsigned char*>(text.data());
  std::size_t at = std::min(pos, text.size());
  for (const PlyElement& e : elements) {
    const bool fixed = std::all_of(e.properties.begin(), e.properties.end(),
                                   [](const PlyProperty& p) { return p.countSize == 0; });
    if (fixed) {
      std::uint64_t size = 0;
      for (const PlyProperty& p : e.properties) size += std::uint64_t(p.size);
      const std::uint64_t left = text.size() - at;
      if (size > 0 && e.count * size > left) truncated(e, left / size, "");
      at += std::size_t(e.count * size);
      continue;
    }
    for (std::uint64_t k = 0; k < e.count; ++k)
      for (const PlyProperty& p : e.properties) {
        if (p.countSize == 0) {
          if (text.size() - at < std::size_t(p.size)) truncated(e, k, "");
          at += std::size_t(p.size);
          continue;
        }
        if (text.size() - at < std::size_t(p.countSize)) truncated(e, k, "");
        const double n = plyValue(data + at, p.countSize, false, p.countSigned, big);
        at += std::size_t(p.countSize);
        if (n < 0) throw InputError(file, elementLabel(e, k), "list " + p.name + " has a negative count");
        if (double(text.size() - at) < n * p.size) truncated(e, k, " inside its " + p.name + " list");
        if (isVertexIndexList(e, p) && n >= 3) ++facts.polygons;
        for (std::uint64_t m = 0; m < std::uint64_t(n); ++m) {
          if (isVertexIndexList(e, p))
            checkIndex(e, k, plyValue(data + at, p.size, p.isFloat, p.isSigned, big), 0);
          if (isStripList(e, p))
            stripItem(e, k, p, plyValue(data + at, p.size, p.isFloat, p.isSigned, big), 0);
          at += std::size_t(p.size);
        }
        if (isStripList(e, p)) facts.strips.push_back(-1);
      }
  }
  return facts;
}

// ---- STL: which of the two encodings, and a binary one's size against its count ----

// The ASCII grammar, token by token with lines: assimp's reader leaks its half-built mesh
// when it gives up on a truncated file, so it only sees complete ones.
FileFacts checkAsciiStl(const std::string& file, const std::string& text) {
  std::size_t i = 0, line = 1;
  std::string token;
  const auto next = [&]() {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
      if (text[i] == '\n') ++line;
      ++i;
    }
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    token = text.substr(start, i - start);
    return !token.empty();
  };
  // "solid NAME": the rest of the first line is the name.
  next();
  while (i < text.size() && text[i] != '\n') ++i;
  std::size_t facets = 0;
  const auto expect = [&](const char* word) {
    if (!next())
      throw InputError(file, lineLabel(line),
                       "the file ends inside facet " + std::to_string(facets) + ", before '" + word +
                           "' (truncated?); complete the facet or remove it");
    if (token != word)
      throw InputError(file, lineLabel(line),
                       "'" + token + "' where facet " + std::to_string(facets) + " needs '" + word +
                           "'; an ASCII STL facet is 'facet normal NX NY NZ', 'outer loop', three "
                           "'vertex X Y Z', 'endloop', 'endfacet'");
  };
  const auto number = [&]() {
    double v = 0;
    if (!next() || !parseDouble(token, v) || !std::isfinite(v))
      throw InputError(file, lineLabel(line),
                       "facet " + std::to_string(facets) + ": '" + token + "' is not a finite number");
  };
  while (next()) {
    if (token == "endsolid") break;
    if (token != "facet")
      throw InputError(file, lineLabel(line), "'" + token + "' where a 'facet' or 'endsolid' belongs");
    expect("normal");
    for (int k = 0; k < 3; ++k) number();
    expect("outer");
    expect("loop");
    for (int v = 0; v < 3; ++v) {
      expect("vertex");
      for (int k = 0; k < 3; ++k) number();
    }
    expect("endloop");
    expect("endfacet");
    ++facets;
  }
  FileFacts facts;
  facts.polygons = facets;
  return facts;
}

FileFacts checkStl(const std::string& file, const std::string& bytes) {
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50 * std::uint64_t(n) == bytes.size()) {  // binary
      FileFacts facts;
      facts.polygons = n;
      return facts;
    }
  }
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  const bool text = bytes.find('\0') == std::string::npos;
  if (bytes.compare(i, 5, "solid") == 0 && text) return checkAsciiStl(file, bytes);
  if (bytes.size() < 84)
    throw InputError(file, "",
                     "is " + std::to_string(bytes.size()) +
                         " bytes: too short for a binary STL (84-byte header), and " +
                         (text ? "it does not start with 'solid' (ASCII STL)"
                               : "it holds binary data, so it is not an ASCII STL"));
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  throw InputError(file, "binary STL header",
                   "declares " + std::to_string(n) + " triangles, which take 84 + 50 x " + std::to_string(n) +
                       " = " + std::to_string(84 + 50 * std::uint64_t(n)) + " bytes, but the file has " +
                       std::to_string(bytes.size()) +
                       (text ? " (truncated?); an ASCII STL starts with 'solid'"
                             : " (truncated?); it holds binary data, so it is not an ASCII STL"));
}

// ---- OFF: line by line, as assimp reads it ----
//
// assimp's OFF importer replaces an out-of-range vertex index by the last vertex without a
// word, so the indices are checked here, with their lines.

FileFacts checkOff(const std::string& file, const std::string& text) {
  FileFacts facts;
  std::size_t pos = 0, lineNo = 0;
  // The next line with content (comments after '#' removed), split; false at the end.
  const auto nextLine = [&](std::vector<std::string>& tok) {
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(pos, end - pos);
      pos = end + 1;
      ++lineNo;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      tok = splitWhitespace(line);
      if (!tok.empty()) return true;
    }
    return false;
  };
  std::vector<std::string> tok;
  if (!nextLine(tok) || tok[0].find("OFF") == std::string::npos)
    throw InputError(file, lineLabel(lineNo ? lineNo : 1), "an OFF file starts with the keyword 'OFF'");
  if (tok.size() == 1 && !nextLine(tok))
    throw InputError(file, lineLabel(lineNo), "the file ends before the vertex and face counts");
  const std::size_t countsAt = tok[0].find("OFF") != std::string::npos ? 1 : 0;
  long long nv = -1, nf = -1;
  if (tok.size() < countsAt + 2 || !parseInteger(tok[countsAt], nv) || !parseInteger(tok[countsAt + 1], nf) ||
      nv < 0 || nf < 0 || nv > 0xFFFFFFFFll || nf > 0xFFFFFFFFll)
    throw InputError(file, lineLabel(lineNo), "write the counts as 'NV NF NE' (whole numbers), after 'OFF'");
  const std::size_t countsLine = lineNo;
  const auto ended = [&](const char* what, long long i, long long n) {
    throw InputError(file, lineLabel(lineNo),
                     std::string("the file ends at ") + what + " " + std::to_string(i) + " of the " +
                         std::to_string(n) + " that line " + std::to_string(countsLine) +
                         " declares (truncated?); fix the counts or complete the file");
  };
  for (long long v = 0; v < nv; ++v) {
    if (!nextLine(tok)) ended("vertex", v, nv);
    if (tok.size() < 3)
      throw InputError(file, lineLabel(lineNo), "vertex " + std::to_string(v) + " needs 3 numbers, 'X Y Z'");
    for (std::size_t k = 0; k < 3; ++k) {
      double x = 0;
      if (!parseDouble(tok[k], x) || !std::isfinite(x))
        throw InputError(file, lineLabel(lineNo),
                         "vertex " + std::to_string(v) + ": '" + tok[k] + "' is not a finite number");
    }
  }
  for (long long f = 0; f < nf; ++f) {
    if (!nextLine(tok)) ended("face", f, nf);
    long long n = 0;
    if (!parseInteger(tok[0], n) || n < 0 || std::size_t(n) + 1 > tok.size())
      throw InputError(file, lineLabel(lineNo),
                       "face " + std::to_string(f) + " must be 'N I1 ... IN' with N vertex indices");
    for (long long k = 1; k <= n; ++k) {
      long long index = -1;
      if (!parseInteger(tok[std::size_t(k)], index) || index < 0 || index >= nv)
        throw InputError(file, lineLabel(lineNo),
                         "face " + std::to_string(f) + ": vertex index " + tok[std::size_t(k)] +
                             " >= " + std::to_string(nv) +
                             " vertices; indices count from 0 and must be below the vertex count");
    }
    if (n >= 3) ++facts.polygons;
  }
  return facts;
}

// ---- after assimp ----

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  // assimp's matrices are row-major (a1..a4 the first row); glm's are column-major.
  const ai_real* r = &m.a1;
  glm::dmat4 out;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) out[col][row] = double(r[row * 4 + col]);
  return out;
}

bool finite3(double x, double y, double z) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

std::string meshLabel(const aiMesh& m, unsigned index) {
  const std::string name = m.mName.C_Str();
  return name.empty() ? "mesh " + std::to_string(index) : "mesh '" + name + "'";
}

// The raw scene: the file's faces, each index in range, every value finite. `faces` false
// skips the faces, for a PLY whose strips replace what assimp made of them.
void checkRaw(const std::string& file, Format format, const aiScene& s, bool faces) {
  // PLY and OFF keep the file's vertex and face order, so their messages can name it.
  const bool fileOrder = (format == Format::Ply || format == Format::Off) && s.mNumMeshes == 1;
  for (unsigned mi = 0; mi < s.mNumMeshes; ++mi) {
    const aiMesh* m = s.mMeshes[mi];
    if (!m) throw InputError(file, "", "assimp returned an empty mesh slot; the file is malformed");
    const std::string label = meshLabel(*m, mi);
    const auto vertexWhere = [&](unsigned v) {
      return format == Format::Ply && fileOrder ? "element vertex " + std::to_string(v)
                                                : label + " vertex " + std::to_string(v);
    };
    const auto faceWhere = [&](unsigned f) {
      return format == Format::Ply && fileOrder ? "element face " + std::to_string(f)
                                                : label + " face " + std::to_string(f);
    };
    if (m->mNumVertices > 0 && !m->mVertices)
      throw InputError(file, label, "has vertices but no positions; the file is malformed");
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      if (!finite3(p.x, p.y, p.z))
        throw InputError(file, vertexWhere(v),
                         "the position is not finite (NaN or infinity); every number must be finite");
      if (m->mNormals && !finite3(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z))
        throw InputError(file, vertexWhere(v),
                         "the normal is not finite (NaN or infinity); every number must be finite");
      if (m->mColors[0]) {
        const aiColor4D& c = m->mColors[0][v];
        if (!finite3(c.r, c.g, c.b) || !std::isfinite(c.a))
          throw InputError(file, vertexWhere(v),
                           "the colour is not finite (NaN or infinity); every number must be finite");
      }
    }
    if (m->mNumFaces > 0 && !m->mFaces)
      throw InputError(file, label, "has faces but no face data; the file is malformed");
    for (unsigned f = 0; f < m->mNumFaces && faces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices > 0 && !face.mIndices)
        throw InputError(file, faceWhere(f), "has no indices; the file is malformed");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= m->mNumVertices)
          throw InputError(file, faceWhere(f),
                           (fileOrder ? std::string() : label + " face " + std::to_string(f) + " ") +
                               "vertex index " + std::to_string(face.mIndices[k]) +
                               " >= " + std::to_string(m->mNumVertices) +
                               " vertices; every index must be below the vertex count");
    }
  }
}

// Every face of three or more vertices assimp returned, over all its meshes.
std::uint64_t polygonsOf(const aiScene& s) {
  std::uint64_t n = 0;
  for (unsigned mi = 0; mi < s.mNumMeshes; ++mi)
    for (unsigned f = 0; f < s.mMeshes[mi]->mNumFaces; ++f) n += s.mMeshes[mi]->mFaces[f].mNumIndices >= 3;
  return n;
}

// The triangles of GL_TRIANGLE_STRIP (GL 2.1 §2.6.1) for the PLY strips, into mesh.indices:
// triangle t of a run takes its vertices t, t+1, t+2, and every odd one is stored
// (t+1, t, t+2) so that all keep the orientation of the run's first triangle. A -1 (a
// restart, or the end of a list) begins a new run, whose parity starts again at even.
// Triangles that repeat a vertex (the zero-area stitches strip writers put between runs) are
// dropped, their place still counted for the parity. Provoking vertices follow GL's table
// 2.12 for strips: vertex t+2 (corner 2) last, vertex t (corner 0 even, 1 odd) first.
void appendStripTriangles(const std::vector<std::int64_t>& strips, ImportedMesh& mesh) {
  std::int64_t before = -1, last = -1;  // the run's two previous vertices
  std::uint64_t inRun = 0;
  for (const std::int64_t v : strips) {
    if (v < 0) {
      inRun = 0;
      continue;
    }
    if (inRun >= 2 && before != last && last != v && before != v) {
      const bool odd = (inRun - 2) % 2 == 1;
      const auto a = std::uint32_t(before), b = std::uint32_t(last), c = std::uint32_t(v);
      mesh.indices.insert(mesh.indices.end(), {odd ? b : a, odd ? a : b, c});
      mesh.provokingCorners.push_back({2, std::uint8_t(odd ? 1 : 0)});
    }
    before = last;
    last = v;
    ++inRun;
  }
}

struct NodeAt {
  const aiNode* node;
  glm::dmat4 worldFromNode;
};

ImportedFile flatten(const std::string& file, Format format, const aiScene& s, const FileFacts& facts) {
  ImportedFile out;
  std::size_t points = 0, lines = 0;
  if (!s.mRootNode) throw InputError(file, "", "assimp returned no node tree; the file is malformed");
  std::vector<NodeAt> stack{{s.mRootNode, glm::dmat4(1.0)}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    const NodeAt at = stack.back();
    stack.pop_back();
    if (++visited > 1000000) throw InputError(file, "", "the node tree is too large or cyclic");
    const glm::dmat4 world = at.worldFromNode * toGlm(at.node->mTransformation);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(world[c][r]))
          throw InputError(file, std::string("node '") + at.node->mName.C_Str() + "'",
                           "its transform is not finite; every number must be finite");
    const glm::dmat3 normalFromModel = normalMatrix(world);
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    for (unsigned k = 0; k < at.node->mNumMeshes; ++k) {
      const unsigned mi = at.node->mMeshes[k];
      if (mi >= s.mNumMeshes)
        throw InputError(file, "", "a node names a mesh that does not exist; the file is malformed");
      const aiMesh& m = *s.mMeshes[mi];
      ImportedMesh mesh;
      mesh.name = meshLabel(m, mi);
      if (facts.hasStrips) {
        // The faces assimp made of the strips are wrong; the walk's own reading replaces them.
        appendStripTriangles(facts.strips, mesh);
        if (mirrored)
          for (std::size_t t = 0; t < mesh.provokingCorners.size(); ++t) {
            std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
            for (std::uint8_t& c : mesh.provokingCorners[t]) c = c == 0 ? 0 : std::uint8_t(3 - c);
          }
      }
      for (unsigned f = 0; f < m.mNumFaces && !facts.hasStrips; ++f) {
        const aiFace& face = m.mFaces[f];
        if (face.mNumIndices == 1) ++points;
        if (face.mNumIndices == 2) ++lines;
        // A polygon is its fan (v0, vi, vi+1), as GL draws GL_POLYGON and as the polygons of
        // docs/SCENE_FORMAT.md §2.1 are triangulated. Not aiProcess_Triangulate: Debian's
        // assimp is built with its assertions on, and that step aborts the process on faces
        // whose primitive-type flags disagree with them (seen on mutated files).
        const unsigned* v = face.mIndices;
        for (unsigned i = 1; i + 1 < face.mNumIndices; ++i)
          mesh.indices.insert(mesh.indices.end(),
                              {v[0], mirrored ? v[i + 1] : v[i], mirrored ? v[i] : v[i + 1]});
      }
      if (mesh.indices.empty()) continue;
      mesh.positions.reserve(m.mNumVertices);
      for (unsigned v = 0; v < m.mNumVertices; ++v) {
        const glm::dvec3 p =
            transformPoint(world, glm::dvec3(m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z));
        if (!finite3(p.x, p.y, p.z))
          throw InputError(file, mesh.name, "transforming its positions overflows to a non-finite number");
        mesh.positions.push_back(p);
      }
      // An STL's normals are its facets' (assimp copies each to the facet's three corners),
      // often zero; the winding's facet normal is what the file means.
      if (m.mNormals && format != Format::Stl) {
        mesh.normals.reserve(m.mNumVertices);
        for (unsigned v = 0; v < m.mNumVertices; ++v)
          mesh.normals.push_back(transformNormal(
              normalFromModel, glm::dvec3(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z)));
      }
      if (m.mColors[0]) {
        mesh.colors.reserve(m.mNumVertices);
        for (unsigned v = 0; v < m.mNumVertices; ++v) {
          const aiColor4D& c = m.mColors[0][v];
          mesh.colors.emplace_back(c.r, c.g, c.b, c.a);
        }
      }
      out.meshes.push_back(std::move(mesh));
    }
    for (unsigned c = at.node->mNumChildren; c-- > 0;)
      if (at.node->mChildren[c]) stack.push_back({at.node->mChildren[c], world});
  }
  if (points + lines > 0)
    out.warnings.push_back(file + ": " + std::to_string(points) + " point(s) and " + std::to_string(lines) +
                           " line(s) are dropped; shadelab draws triangles only");
  if (out.meshes.empty())
    throw InputError(
        file, "",
        std::string("the ") + nameOf(format) + " file has no triangles" +
            (points + lines > 0 ? " (only points and lines, which shadelab does not draw)" : "") +
            "; give a mesh with at least one face of 3 or more vertices");
  return out;
}

bool looksLikeGltf(const std::string& bytes) {
  if (bytes.compare(0, 4, "glTF") == 0) return true;
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return i < bytes.size() && bytes[i] == '{' && bytes.find("\"asset\"") != std::string::npos;
}

}  // namespace

bool isMeshFilePath(const std::string& path) {
  return formatOf(path).has_value();
}

const char* meshFileExtensions() {
  return ".obj, .ply, .stl, .off";
}

ImportedFile importMeshFileWithWarnings(const std::string& path) {
  const std::optional<Format> format = formatOf(path);
  if (!format)
    throw InputError(path, "",
                     std::string("is not a mesh file; the mesh formats are ") + meshFileExtensions());
  const std::string bytes = readWholeFile(path);
  if (bytes.empty())
    throw InputError(
        path, "", std::string("the file is empty; an ") + nameOf(*format) + " mesh needs at least one face");
  if (looksLikeGltf(bytes))
    throw InputError(path, "",
                     std::string("holds a glTF scene, not ") + nameOf(*format) +
                         "; rename it .gltf (JSON) or .glb (binary)");
  FileFacts facts;
  switch (*format) {
    case Format::Obj: facts = checkObj(path, bytes); break;
    case Format::Ply: facts = checkPly(path, bytes); break;
    case Format::Stl: facts = checkStl(path, bytes); break;
    case Format::Off: facts = checkOff(path, bytes); break;
  }
  if (facts.hasStrips && facts.polygons > 0)
    throw InputError(path, "header",
                     "has both face and tristrips elements; shadelab reads a PLY's triangles from one "
                     "of them: write the strips' triangles as faces, or the faces as strips");

  // From memory, so assimp parses exactly the bytes checked above, and opens no other file
  // (an OBJ's mtllib is not read: materials come from the scene state).
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  std::string failure;
  try {
    scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, hintOf(*format));
    if (!scene) failure = importer.GetErrorString();
  } catch (const std::exception& e) {
    failure = e.what();
  } catch (...) {
    failure = "unknown exception";
  }
  if (!scene) {
    while (!failure.empty() && std::isspace(static_cast<unsigned char>(failure.back()))) failure.pop_back();
    throw InputError(path, "",
                     std::string("the ") + nameOf(*format) + " importer (assimp) cannot read the file: " +
                         (failure.empty() ? "no reason given" : failure) + "; check that it is a valid " +
                         nameOf(*format) + " file");
  }
  checkRaw(path, *format, *scene, !facts.hasStrips);
  if (facts.hasStrips) {
    // The strips index the file's vertex list, which assimp must have kept whole and in order.
    if (scene->mNumMeshes != 1 || scene->mMeshes[0]->mNumVertices != facts.plyVertices)
      throw InputError(path, "element vertex",
                       "the PLY importer (assimp) returned " + std::to_string(scene->mNumMeshes) +
                           " mesh(es), not the one mesh of " + std::to_string(facts.plyVertices) +
                           " vertices the triangle strips index; write the strips' triangles as faces");
  } else if (const std::uint64_t got = polygonsOf(*scene); got < facts.polygons) {
    throw InputError(path, "",
                     std::string("the ") + nameOf(*format) + " importer (assimp) returned " +
                         std::to_string(got) + " of the " + std::to_string(facts.polygons) +
                         " faces of 3 or more vertices the file declares; shadelab refuses rather than draw "
                         "part of the mesh: rewrite the file with its faces in one element (PLY) or one "
                         "list, or convert it with another tool");
  }
  return flatten(path, *format, *scene, facts);
}

std::vector<ImportedMesh> importMeshFile(const std::string& path) {
  return importMeshFileWithWarnings(path).meshes;
}

}  // namespace shadelab
