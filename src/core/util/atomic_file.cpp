#include "src/core/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "src/core/util/error.h"

namespace shadelab {

namespace fs = std::filesystem;

namespace {

// The OS's reason for the last failed call; to be called right after it, before anything
// else can change errno.
std::string reason(int error) {
  return std::strerror(error);
}

// Writes all of `size` bytes to fd; returns 0 or the errno of the failed write.
int writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= std::size_t(n);
  }
  return 0;
}

// Copies the finished temporary `from` into the existing non-regular destination `to`.
void copyInto(const fs::path& from, const std::string& to) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw InputError(to, "", "cannot read back the temporary file: " + reason(errno));
  const int out = ::open(to.c_str(), O_WRONLY | O_CLOEXEC);
  if (out < 0) {
    const int e = errno;
    ::close(in);
    throw InputError(to, "", "cannot open for writing: " + reason(e));
  }
  char buffer[1 << 16];
  int error = 0;
  for (;;) {
    const ssize_t n = ::read(in, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = errno;
      break;
    }
    if (n == 0) break;
    if ((error = writeAll(out, buffer, std::size_t(n))) != 0) break;
  }
  ::close(in);
  if (::close(out) != 0 && error == 0) error = errno;
  if (error) throw InputError(to, "", "writing failed: " + reason(error));
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  if (path.empty()) throw InputError(path, "", "the output path is empty; give a file name");
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (target.filename().empty() || (exists && S_ISDIR(st.st_mode)))
    throw InputError(path, "", "is a folder; give a file name inside it");
  const bool regular = !exists || S_ISREG(st.st_mode);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  if (!regular) dir = fs::temp_directory_path();
  struct stat dirSt {};
  if (::stat(dir.c_str(), &dirSt) != 0) {
    const int e = errno;
    throw InputError(path, "",
                     "the output folder '" + dir.string() + "' cannot be used (" + reason(e) +
                         (e == ENOENT ? "); create it first" : ")"));
  }
  if (!S_ISDIR(dirSt.st_mode))
    throw InputError(path, "", "the output folder '" + dir.string() + "' is not a folder");
  const std::string tmpName = "." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter++) + target.extension().string();
  const fs::path tmp = dir / tmpName;
  // The temporary is created here, not by the writer, so a folder that cannot be written is
  // reported with the OS's reason (writers such as OpenImageIO do not pass errno on).
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw InputError(path, "", "cannot create a file in '" + dir.string() + "': " + reason(errno));
  ::close(fd);
  std::error_code ec;
  try {
    write(tmp.string());
    if (!regular) copyInto(tmp, path);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (!regular) {
    fs::remove(tmp, ec);
    return;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    fs::remove(tmp, ec);
    throw InputError(path, "", "cannot move the finished file into place: " + reason(e));
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, [&](const std::string& tmp) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw InputError(path, "", "cannot open the temporary file: " + reason(errno));
    int error = writeAll(fd, contents.data(), contents.size());
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error) throw InputError(path, "", "writing failed: " + reason(error));
  });
}

}  // namespace shadelab
