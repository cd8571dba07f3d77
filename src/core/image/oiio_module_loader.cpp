#include "src/core/image/oiio_module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "src/core/util/error.h"

namespace shadelab {

namespace fs = std::filesystem;

namespace {

constexpr const char* kModuleFile = "libshadelab_oiio.so";
constexpr const char* kEnvironment = "SHADELAB_OIIO_MODULE";

struct Loaded {
  const ShadelabOiioModule* module = nullptr;
  std::string error;  // why it could not be loaded, when module is null
};

std::vector<std::string> candidates() {
  const char* env = std::getenv(kEnvironment);
  if (env && *env) return {env};
  std::vector<std::string> paths;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty()) paths.push_back((exe.parent_path() / kModuleFile).string());
#ifdef SHADELAB_OIIO_MODULE_BUILD_PATH
  if (paths.empty() || paths.front() != SHADELAB_OIIO_MODULE_BUILD_PATH)
    paths.push_back(SHADELAB_OIIO_MODULE_BUILD_PATH);
#endif
  return paths;
}

// Tries `path`; on failure appends why to `why`.
const ShadelabOiioModule* tryLoad(const std::string& path, std::string& why) {
  if (!why.empty()) why += "; ";
  why += "'" + path + "': ";
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    why += "no such file";
    return nullptr;
  }
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = ::dlerror();
    why += e ? e : "dlopen failed";
    return nullptr;
  }
  const auto entry = reinterpret_cast<ShadelabOiioModuleEntry>(::dlsym(handle, SHADELAB_OIIO_MODULE_ENTRY));
  if (!entry) {
    why += std::string("not a shadelab OpenImageIO module (no ") + SHADELAB_OIIO_MODULE_ENTRY + ")";
    return nullptr;
  }
  const ShadelabOiioModule* module = entry();
  if (!module || module->abi != SHADELAB_OIIO_MODULE_ABI) {
    why += "a module of another shadelab version (interface " + std::to_string(module ? module->abi : -1) +
           ", this shadelab needs " + std::to_string(SHADELAB_OIIO_MODULE_ABI) +
           "); rebuild it with this tree";
    return nullptr;
  }
  return module;
}

Loaded load() {
  Loaded loaded;
  std::string why;
  for (const std::string& path : candidates())
    if ((loaded.module = tryLoad(path, why))) return loaded;
  loaded.error =
      "cannot load shadelab's OpenImageIO module, which reads and writes the image formats other "
      "than PNG and OpenEXR (tried " +
      why + "). Build it (cmake --build <build folder> --target shadelab_oiio), keep " + kModuleFile +
      " beside the shadelab executable, or set " + kEnvironment + " to its path";
  return loaded;
}

}  // namespace

const ShadelabOiioModule& oiioModule(const std::string& imagePath) {
  static const Loaded loaded = load();  // once per process; C++ makes the first call thread-safe
  if (!loaded.module) throw InputError(imagePath, "", loaded.error);
  return *loaded.module;
}

}  // namespace shadelab
