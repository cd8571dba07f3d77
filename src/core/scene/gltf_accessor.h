// glTF buffers, buffer views and accessors: parsed and bounds-checked from the JSON first
// (before any byte is read), then decoded into doubles from the buffers' bytes.
//
// Bounds are proven once, at parse time, against each buffer's declared byteLength; the loader
// then checks each buffer's bytes are at least that long, so decoding never reads out of
// range. Interleaved views (byteStride) and sparse accessors are handled here; what an
// accessor may be used for (POSITION must be VEC3 float, ...) is the caller's rule.
//
// What this does not do: KHR_mesh_quantization, Draco, meshopt; matrix accessor alignment
// padding (shadelab never reads MAT accessors).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/core/scene/gltf_json.h"

namespace shadelab::gltf {

struct BufferInfo {
  std::uint64_t byteLength = 0;
};

struct BufferViewInfo {
  std::size_t buffer = 0;
  std::uint64_t byteOffset = 0, byteLength = 0, byteStride = 0;  // stride 0: tightly packed
};

struct AccessorInfo {
  std::string path;     // "accessors[4]"
  int bufferView = -1;  // -1: all zeros (then usually sparse)
  std::uint64_t byteOffset = 0;
  int componentType = 0;  // GL enum: 5120 byte .. 5126 float
  bool normalized = false;
  std::uint64_t count = 0;
  int components = 0;    // 1 SCALAR, 2 VEC2, 3 VEC3, 4 VEC4, 4/9/16 MAT2/3/4
  std::string typeName;  // "VEC3"
  bool sparse = false;
  std::uint64_t sparseCount = 0;
  int sparseIndexView = -1, sparseIndexType = 0;
  std::uint64_t sparseIndexOffset = 0;
  int sparseValueView = -1;
  std::uint64_t sparseValueOffset = 0;

  bool isFloat() const { return componentType == 5126; }
  bool isUnsignedInteger() const {
    return componentType == 5121 || componentType == 5123 || componentType == 5125;
  }
  // "VEC3 of float", "SCALAR of normalized unsigned byte"
  std::string describe() const;
};

const char* componentTypeName(int componentType);
int componentSize(int componentType);

struct BufferLayout {
  std::vector<BufferInfo> buffers;
  std::vector<BufferViewInfo> views;
  std::vector<AccessorInfo> accessors;
};

// Parses and bounds-checks root.buffers, root.bufferViews and root.accessors.
BufferLayout parseBufferLayout(const JsonNode& root);

// The first byte of each buffer, already checked to hold byteLength bytes.
using BufferBytes = std::vector<const unsigned char*>;

// Decodes accessor `index` to count * components doubles (normalized integers mapped to
// [0, 1] or [-1, 1] as glTF says), sparse substitution applied. Throws InputError at `usePath`
// (the JSON path that referenced it) for sparse indices out of order or range.
std::vector<double> decodeAccessor(const BufferLayout& layout, const BufferBytes& bytes, std::size_t index,
                                   const std::string& file, const std::string& usePath);
// The same into `out`, which has room for count * components doubles (e.g. count glm::dvec3).
void decodeAccessorInto(const BufferLayout& layout, const BufferBytes& bytes, std::size_t index, double* out,
                        const std::string& file, const std::string& usePath);
// A SCALAR accessor of unsigned integers (not normalized) as its values: indices, counts.
std::vector<std::uint32_t> decodeUnsigned(const BufferLayout& layout, const BufferBytes& bytes,
                                          std::size_t index, const std::string& file,
                                          const std::string& usePath);
// The same into `out`, in groups: value i goes to out[(i / group) * groupStride + i % group]
// (group 3, stride 4: the vertex triples of an array of 4-number records).
void decodeUnsignedInto(const BufferLayout& layout, const BufferBytes& bytes, std::size_t index,
                        std::uint32_t* out, std::size_t group, std::size_t groupStride,
                        const std::string& file, const std::string& usePath);

}  // namespace shadelab::gltf
