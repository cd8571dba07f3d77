// The bytes of a glTF file, for the loader (gltf_loader_state.h): step 2 of gltf_loader.h.
//
// What it does: reads the file (a .gltf's text, or a GLB container's JSON chunk and BIN chunk
// with every length checked against the file), decodes base64 data URIs itself after cutting
// them out of the JSON text before it is parsed (a general JSON parser reads a 30 MB string
// one character at a time), parses the JSON with its depth bounded, and reads the buffers:
// the BIN chunk and the data URIs as decoded here, handed to tinygltf in memory, which reads
// external .bin files and judges the rest of the file; whenever the two decodings could
// differ, or tinygltf refuses, tinygltf loads the original file, for its own verdict and
// message. Every failure is an InputError with the file and the place.
//
// What it does not do: judge what the JSON says (gltf_validate.cpp), decode accessors
// (gltf_decode.cpp), decode images, or keep tinygltf's model past loadBuffers.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "src/core/scene/gltf_accessor.h"
#include "src/core/scene/gltf_json.h"

namespace shadelab::gltf {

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

// The data URIs cut out of the JSON text before it is parsed: the text keeps each URI's header
// ("data:...;base64,") followed by kPlaceholderMark and k, the index of its bytes here.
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

// The file, its JSON parsed (the text itself is dropped): `json` with the data URIs that
// were cut out of it replaced by placeholders (their bytes in `extracted`), or the original
// text when that would change what the parser or the loader reports. With `withBin`, a
// GLB's BIN chunk in container.bin.
struct ParsedDocument {
  Document container;
  Json json;
  ExtractedUris extracted;
};
ParsedDocument readDocument(const std::string& file, bool withBin);

// The bytes of every buffer of `layout`, by index, each at least byteLength long. `json` is
// the document of readDocument, whose decoded buffers' uris this replaces by in-memory names;
// `extracted` and document.bin are handed over.
std::vector<std::vector<unsigned char>> loadBuffers(const std::string& file, Document& document, Json& json,
                                                    ExtractedUris& extracted, const BufferLayout& layout);

}  // namespace shadelab::gltf
