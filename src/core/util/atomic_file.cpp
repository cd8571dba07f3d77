#include "src/core/util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "src/core/util/error.h"

namespace shadelab {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  if (target.filename().empty()) throw InputError(path, "", "the output path names a folder, not a file");
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(path, "", "the output folder '" + dir.string() + "' does not exist; create it first");
  const std::string tmpName = "." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter++) + target.extension().string();
  const fs::path tmp = dir / tmpName;
  try {
    write(tmp.string());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path, "", "cannot write the output file (" + ec.message() + ")");
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path, "", std::string("cannot create the file: ") + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw InputError(path, "", "writing the file failed (disk full?)");
  });
}

}  // namespace shadelab
