// Fuzz target: the glTF/GLB scene loader (loadScene) on arbitrary bytes. An input beginning
// with GLB's magic "glTF" is written as scene.glb, any other as scene.gltf. The contract is
// docs/SCENE_FORMAT.md: every input either loads or throws InputError; anything else (a crash,
// a sanitizer report, another exception) is a bug.
//
// Buffer files: the scratch folder holds one, "buffer.bin" (4 KiB), which a scene may name as
// a relative uri. An input naming any other file (a path with a separator, "..", a drive or
// scheme, or percent-encoding, which tinygltf decodes) is skipped, so a run never reads the
// machine's files and every crash reproduces anywhere.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

bool isSafeUri(const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return true;
  if (uri.empty() || uri == "." || uri == "..") return false;
  return uri.find_first_of("/\\:%") == std::string::npos;
}

// Whether every buffer and image uri of the JSON stays inside the scratch folder. JSON that
// does not parse is passed on: the loader's own parse must refuse it.
bool urisStayInside(const std::uint8_t* data, std::size_t size, bool glb) {
  std::size_t begin = 0, length = size;
  if (glb) {
    if (size < 20) return true;
    std::uint32_t chunk = 0;
    std::memcpy(&chunk, data + 12, 4);
    begin = 20;
    length = std::min<std::size_t>(chunk, size - 20);
  }
  const nlohmann::json doc = nlohmann::json::parse(data + begin, data + begin + length, nullptr, false);
  if (!doc.is_object()) return true;
  for (const char* list : {"buffers", "images"}) {
    const auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) continue;
    for (const auto& entry : *it) {
      if (!entry.is_object()) continue;
      const auto uri = entry.find("uri");
      if (uri != entry.end() && uri->is_string() && !isSafeUri(uri->get<std::string>())) return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = shadelab::fuzz::scratchDir("gltf");
  static const bool bufferWritten = [&] {
    std::string bytes(4096, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 37 + 11);
    shadelab::fuzz::writeInput(dir / "buffer.bin", reinterpret_cast<const std::uint8_t*>(bytes.data()),
                               bytes.size());
    return true;
  }();
  (void)bufferWritten;
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  if (!urisStayInside(data, size, glb)) return -1;  // -1: not added to the corpus
  const std::string path = shadelab::fuzz::writeInput(dir / (glb ? "scene.glb" : "scene.gltf"), data, size);
  try {
    shadelab::LoadOptions options;
    options.viewport = {64, 48};
    (void)shadelab::loadScene(path, options);
  } catch (const shadelab::InputError&) {
  }
  return 0;
}
