// Fuzz target: the mesh path of loadScene (docs/MESH_INPUT.md: OBJ, PLY, STL, OFF through
// assimp, after shadelab's own structural checks) on arbitrary bytes. The first byte picks the
// format (its value mod 4: .obj, .ply, .stl, .off) and the rest is the file, so one corpus
// covers the four readers and a mutation can move an input from one to another. Every input
// either loads or throws InputError; a crash, a sanitizer report, an abort (assimp has its
// assertions compiled in), another exception or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return -1;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl", ".off"};
  const std::string path = shadelab::fuzz::writeInput(
      shadelab::fuzz::scratchDir("mesh") / (std::string("mesh") + kExtensions[data[0] % 4]), data + 1,
      size - 1);
  try {
    shadelab::LoadOptions options;
    options.viewport = {64, 48};
    (void)shadelab::loadScene(path, options);
  } catch (const shadelab::InputError&) {
  }
  return 0;
}
