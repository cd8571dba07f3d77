#include "src/core/scene/gltf_accessor.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::gltf {

const char* componentTypeName(int t) {
  switch (t) {
    case 5120: return "byte";
    case 5121: return "unsigned byte";
    case 5122: return "short";
    case 5123: return "unsigned short";
    case 5125: return "unsigned int";
    case 5126: return "float";
  }
  return "unknown";
}

int componentSize(int t) {
  switch (t) {
    case 5120:
    case 5121: return 1;
    case 5122:
    case 5123: return 2;
    case 5125:
    case 5126: return 4;
  }
  return 0;
}

std::string AccessorInfo::describe() const {
  return typeName + " of " + (normalized ? "normalized " : "") + componentTypeName(componentType);
}

namespace {

// Every size below is at most 2^53 (buffer lengths) or 2^32 (counts) times 252 (stride), so
// 64-bit sums and products cannot overflow.
constexpr std::uint64_t kMaxBufferBytes = std::uint64_t(1) << 53;
constexpr std::uint64_t kMaxCount = std::uint64_t(1) << 32;
constexpr std::uint64_t kMaxZeroCount = std::uint64_t(1) << 24;

BufferViewInfo parseView(const JsonNode& v, const std::vector<BufferInfo>& buffers) {
  v.expectObject();
  BufferViewInfo info;
  info.buffer = v["buffer"].index(buffers.size(), "buffers");
  info.byteOffset = v["byteOffset"].present() ? v["byteOffset"].unsignedInteger(kMaxBufferBytes) : 0;
  info.byteLength = v["byteLength"].unsignedInteger(kMaxBufferBytes);
  if (info.byteLength == 0) v["byteLength"].fail("must be at least 1");
  if (v["byteStride"].present()) {
    info.byteStride = v["byteStride"].unsignedInteger(1024);
    if (info.byteStride < 4 || info.byteStride > 252 || info.byteStride % 4 != 0)
      v["byteStride"].fail("is " + std::to_string(info.byteStride) +
                           "; it must be a multiple of 4 from 4 to 252");
  }
  const std::uint64_t bufferLength = buffers[info.buffer].byteLength;
  if (info.byteOffset + info.byteLength > bufferLength)
    v.fail("byteOffset " + std::to_string(info.byteOffset) + " + byteLength " +
           std::to_string(info.byteLength) + " runs past the end of buffers[" + std::to_string(info.buffer) +
           "] (" + std::to_string(bufferLength) + " bytes); shorten the view or fix the buffer");
  return info;
}

AccessorInfo parseAccessor(const JsonNode& a, const std::vector<BufferViewInfo>& views) {
  a.expectObject();
  AccessorInfo info;
  info.path = a.path();
  if (a["bufferView"].present()) info.bufferView = int(a["bufferView"].index(views.size(), "bufferViews"));
  info.byteOffset = a["byteOffset"].present() ? a["byteOffset"].unsignedInteger(kMaxBufferBytes) : 0;
  {
    const JsonNode ct = a["componentType"];
    const std::uint64_t t = ct.unsignedInteger(100000);
    if (componentSize(int(t)) == 0)
      ct.fail("is " + std::to_string(t) +
              "; it must be 5120 (byte), 5121 (unsigned byte), 5122 (short), 5123 (unsigned "
              "short), 5125 (unsigned int) or 5126 (float)");
    info.componentType = int(t);
  }
  info.normalized = a["normalized"].booleanOr(false);
  if (info.normalized && (info.componentType == 5126 || info.componentType == 5125))
    a["normalized"].fail("must be false for " + std::string(componentTypeName(info.componentType)) +
                         " components");
  info.count = a["count"].unsignedInteger(kMaxCount);
  if (info.count == 0) a["count"].fail("must be at least 1");
  {
    static const char* kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    static const int kComponents[] = {1, 2, 3, 4, 4, 9, 16};
    const int t = a["type"].enumeration({"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"});
    info.components = kComponents[t];
    info.typeName = kTypes[t];
  }
  const std::uint64_t elementSize = std::uint64_t(componentSize(info.componentType)) * info.components;
  if (info.bufferView >= 0) {
    const BufferViewInfo& view = views[std::size_t(info.bufferView)];
    const std::uint64_t stride = view.byteStride ? view.byteStride : elementSize;
    if (stride < elementSize)
      a.fail("its elements (" + info.describe() + ", " + std::to_string(elementSize) +
             " bytes) are larger than bufferViews[" + std::to_string(info.bufferView) + "].byteStride " +
             std::to_string(stride) + "; fix the stride");
    const std::uint64_t end = info.byteOffset + stride * (info.count - 1) + elementSize;
    if (end > view.byteLength)
      a.fail("byteOffset " + std::to_string(info.byteOffset) + " + " + std::to_string(info.count) +
             " elements of " + std::to_string(elementSize) + " bytes (stride " + std::to_string(stride) +
             ") need " + std::to_string(end) + " bytes, but bufferViews[" + std::to_string(info.bufferView) +
             "] has " + std::to_string(view.byteLength) + "; fix count, byteOffset or the view");
  } else {
    if (info.byteOffset != 0)
      a["byteOffset"].fail("must be absent (or 0) when the accessor has no bufferView");
    // Its zeros cost memory the file does not pay for; bound them.
    if (info.count > kMaxZeroCount)
      a["count"].fail("is " + std::to_string(info.count) +
                      "; an accessor without a bufferView "
                      "may have at most " +
                      std::to_string(kMaxZeroCount) + " elements");
  }
  const JsonNode sparse = a["sparse"];
  if (sparse.present()) {
    sparse.expectObject();
    info.sparse = true;
    info.sparseCount = sparse["count"].unsignedInteger(kMaxCount);
    if (info.sparseCount == 0) sparse["count"].fail("must be at least 1");
    if (info.sparseCount > info.count)
      sparse["count"].fail("is " + std::to_string(info.sparseCount) + ", more than the accessor's count " +
                           std::to_string(info.count));
    const JsonNode idx = sparse["indices"];
    idx.expectObject();
    info.sparseIndexView = int(idx["bufferView"].index(views.size(), "bufferViews"));
    info.sparseIndexOffset =
        idx["byteOffset"].present() ? idx["byteOffset"].unsignedInteger(kMaxBufferBytes) : 0;
    info.sparseIndexType = int(idx["componentType"].unsignedInteger(100000));
    if (info.sparseIndexType != 5121 && info.sparseIndexType != 5123 && info.sparseIndexType != 5125)
      idx["componentType"].fail("is " + std::to_string(info.sparseIndexType) +
                                "; sparse indices must be 5121 (unsigned byte), 5123 (unsigned "
                                "short) or 5125 (unsigned int)");
    const std::uint64_t idxEnd =
        info.sparseIndexOffset + info.sparseCount * std::uint64_t(componentSize(info.sparseIndexType));
    if (idxEnd > views[std::size_t(info.sparseIndexView)].byteLength)
      idx.fail(std::to_string(info.sparseCount) + " sparse indices from byteOffset " +
               std::to_string(info.sparseIndexOffset) + " run past the end of bufferViews[" +
               std::to_string(info.sparseIndexView) + "]");
    const JsonNode val = sparse["values"];
    val.expectObject();
    info.sparseValueView = int(val["bufferView"].index(views.size(), "bufferViews"));
    info.sparseValueOffset =
        val["byteOffset"].present() ? val["byteOffset"].unsignedInteger(kMaxBufferBytes) : 0;
    const std::uint64_t valEnd = info.sparseValueOffset + info.sparseCount * elementSize;
    if (valEnd > views[std::size_t(info.sparseValueView)].byteLength)
      val.fail(std::to_string(info.sparseCount) + " sparse values of " + std::to_string(elementSize) +
               " bytes from byteOffset " + std::to_string(info.sparseValueOffset) +
               " run past the end of bufferViews[" + std::to_string(info.sparseValueView) + "]");
  }
  return info;
}

// One component as glTF defines it: integers as their value, normalized integers mapped to
// [0, 1] or [-1, 1] (the signed ones clamped at -1).
template <typename T>
double componentValue(const unsigned char* p, bool normalized) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if (!normalized) return double(v);
  if constexpr (std::is_same_v<T, std::int8_t>) return std::max(double(v) / 127.0, -1.0);
  if constexpr (std::is_same_v<T, std::uint8_t>) return double(v) / 255.0;
  if constexpr (std::is_same_v<T, std::int16_t>) return std::max(double(v) / 32767.0, -1.0);
  if constexpr (std::is_same_v<T, std::uint16_t>) return double(v) / 65535.0;
  return double(v);
}

double readComponent(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case 5120: return componentValue<std::int8_t>(p, normalized);
    case 5121: return componentValue<std::uint8_t>(p, normalized);
    case 5122: return componentValue<std::int16_t>(p, normalized);
    case 5123: return componentValue<std::uint16_t>(p, normalized);
    case 5125: return componentValue<std::uint32_t>(p, false);
    case 5126: return componentValue<float>(p, false);
  }
  SHADELAB_CHECK(false && "component type validated at parse time");
  return 0.0;
}

// count elements of nc components of type T, `stride` bytes apart, into out[i * nc + c]. One
// loop per component type, so the conversion is not a switch per value.
template <typename T>
void convertElements(const unsigned char* base, std::size_t stride, std::size_t count, std::size_t nc,
                     bool normalized, double* out) {
  for (std::size_t i = 0; i < count; ++i, base += stride, out += nc)
    for (std::size_t c = 0; c < nc; ++c) out[c] = componentValue<T>(base + c * sizeof(T), normalized);
}

void convertElements(int type, const unsigned char* base, std::size_t stride, std::size_t count,
                     std::size_t nc, bool normalized, double* out) {
  switch (type) {
    case 5120: return convertElements<std::int8_t>(base, stride, count, nc, normalized, out);
    case 5121: return convertElements<std::uint8_t>(base, stride, count, nc, normalized, out);
    case 5122: return convertElements<std::int16_t>(base, stride, count, nc, normalized, out);
    case 5123: return convertElements<std::uint16_t>(base, stride, count, nc, normalized, out);
    case 5125: return convertElements<std::uint32_t>(base, stride, count, nc, false, out);
    case 5126: return convertElements<float>(base, stride, count, nc, false, out);
  }
  SHADELAB_CHECK(false && "component type validated at parse time");
}

const unsigned char* viewStart(const BufferLayout& layout, const BufferBytes& bytes, int view) {
  const BufferViewInfo& v = layout.views[std::size_t(view)];
  return bytes[v.buffer] + v.byteOffset;
}

}  // namespace

BufferLayout parseBufferLayout(const JsonNode& root) {
  BufferLayout layout;
  const JsonNode buffers = root["buffers"];
  for (std::size_t i = 0, n = buffers.arraySizeIfPresent(); i < n; ++i) {
    const JsonNode b = buffers[i];
    b.expectObject();
    BufferInfo info;
    info.byteLength = b["byteLength"].unsignedInteger(kMaxBufferBytes);
    if (info.byteLength == 0) b["byteLength"].fail("must be at least 1");
    if (b["uri"].present()) b["uri"].string();
    layout.buffers.push_back(info);
  }
  const JsonNode views = root["bufferViews"];
  for (std::size_t i = 0, n = views.arraySizeIfPresent(); i < n; ++i)
    layout.views.push_back(parseView(views[i], layout.buffers));
  const JsonNode accessors = root["accessors"];
  for (std::size_t i = 0, n = accessors.arraySizeIfPresent(); i < n; ++i)
    layout.accessors.push_back(parseAccessor(accessors[i], layout.views));
  return layout;
}

void decodeAccessorInto(const BufferLayout& layout, const BufferBytes& bytes, std::size_t index, double* out,
                        const std::string& file, const std::string& usePath) {
  SHADELAB_CHECK_LT(index, layout.accessors.size());
  const AccessorInfo& a = layout.accessors[index];
  const std::size_t nc = std::size_t(a.components);
  const std::size_t cs = std::size_t(componentSize(a.componentType));
  if (a.bufferView >= 0) {
    const BufferViewInfo& view = layout.views[std::size_t(a.bufferView)];
    const std::size_t stride = view.byteStride ? std::size_t(view.byteStride) : cs * nc;
    const unsigned char* base = viewStart(layout, bytes, a.bufferView) + a.byteOffset;
    convertElements(a.componentType, base, stride, std::size_t(a.count), nc, a.normalized, out);
  } else {
    std::fill(out, out + std::size_t(a.count) * nc, 0.0);
  }
  if (a.sparse) {
    const unsigned char* idx = viewStart(layout, bytes, a.sparseIndexView) + a.sparseIndexOffset;
    const unsigned char* val = viewStart(layout, bytes, a.sparseValueView) + a.sparseValueOffset;
    const std::size_t is = std::size_t(componentSize(a.sparseIndexType));
    double previous = -1.0;
    for (std::size_t k = 0; k < a.sparseCount; ++k) {
      const double target = readComponent(idx + k * is, a.sparseIndexType, false);
      if (target <= previous || target >= double(a.count))
        throw InputError(file, usePath,
                         a.path + ".sparse.indices: index " + std::to_string(k) + " is " +
                             std::to_string(std::uint64_t(target)) +
                             "; sparse indices must increase strictly and stay below count " +
                             std::to_string(a.count));
      previous = target;
      for (std::size_t c = 0; c < nc; ++c)
        out[std::size_t(target) * nc + c] =
            readComponent(val + (k * nc + c) * cs, a.componentType, a.normalized);
    }
  }
}

std::vector<double> decodeAccessor(const BufferLayout& layout, const BufferBytes& bytes, std::size_t index,
                                   const std::string& file, const std::string& usePath) {
  SHADELAB_CHECK_LT(index, layout.accessors.size());
  const AccessorInfo& a = layout.accessors[index];
  std::vector<double> out(std::size_t(a.count) * std::size_t(a.components));
  decodeAccessorInto(layout, bytes, index, out.data(), file, usePath);
  return out;
}

void decodeUnsignedInto(const BufferLayout& layout, const BufferBytes& bytes, std::size_t index,
                        std::uint32_t* out, std::size_t group, std::size_t groupStride,
                        const std::string& file, const std::string& usePath) {
  SHADELAB_CHECK_LT(index, layout.accessors.size());
  const AccessorInfo& a = layout.accessors[index];
  SHADELAB_CHECK(a.components == 1 && a.isUnsignedInteger() && !a.normalized && group >= 1);
  const std::size_t count = std::size_t(a.count);
  const auto at = [&](std::size_t i) -> std::uint32_t& { return out[i / group * groupStride + i % group]; };
  if (a.sparse || a.bufferView < 0) {  // rare: through the general path
    const std::vector<double> d = decodeAccessor(layout, bytes, index, file, usePath);
    for (std::size_t i = 0; i < count; ++i) at(i) = std::uint32_t(d[i]);
    return;
  }
  const BufferViewInfo& view = layout.views[std::size_t(a.bufferView)];
  const std::size_t cs = std::size_t(componentSize(a.componentType));
  const std::size_t stride = view.byteStride ? std::size_t(view.byteStride) : cs;
  const unsigned char* p = viewStart(layout, bytes, a.bufferView) + a.byteOffset;
  const auto convert = [&](auto zero) {
    using T = decltype(zero);
    for (std::size_t i = 0; i < count; ++i, p += stride) {
      T v;
      std::memcpy(&v, p, sizeof v);
      at(i) = std::uint32_t(v);
    }
  };
  if (a.componentType == 5121)
    convert(std::uint8_t(0));
  else if (a.componentType == 5123)
    convert(std::uint16_t(0));
  else
    convert(std::uint32_t(0));
}

std::vector<std::uint32_t> decodeUnsigned(const BufferLayout& layout, const BufferBytes& bytes,
                                          std::size_t index, const std::string& file,
                                          const std::string& usePath) {
  SHADELAB_CHECK_LT(index, layout.accessors.size());
  std::vector<std::uint32_t> out(std::size_t(layout.accessors[index].count));
  decodeUnsignedInto(layout, bytes, index, out.data(), 1, 1, file, usePath);
  return out;
}

}  // namespace shadelab::gltf
