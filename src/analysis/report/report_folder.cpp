#include "src/analysis/report/report_folder.h"

#include <fcntl.h>  // AT_FDCWD
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>  // renameat2, RENAME_EXCHANGE (glibc)
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "src/core/util/error.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

// An absolute path naming the folder itself ("out/" is "out"); a symlink stands for its target.
fs::path destinationPath(const std::string& destination) {
  if (destination.empty()) throw InputError("", "-o", "give the report's output folder");
  fs::path p = fs::absolute(destination).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::error_code ec;
  if (fs::is_symlink(p, ec)) {
    const fs::path target = fs::weakly_canonical(p, ec);
    if (!ec) p = target;
  }
  if (p == p.root_path()) throw InputError(destination, "-o", "the report needs a folder of its own, not /");
  return p;
}

// The report writer's own index.html (report_html.cpp indexHtml) names itself in its title.
bool holdsReport(const fs::path& dir) {
  std::ifstream in(dir / "index.html", std::ios::binary);
  if (!in) return false;
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find("<title>shadelab report</title>") != std::string::npos;
}

std::string uniqueName(const fs::path& dest, const char* kind) {
  static std::atomic<unsigned> counter{0};
  return "." + dest.filename().string() + "." + kind + std::to_string(::getpid()) + "-" +
         std::to_string(counter++);
}

}  // namespace

void checkReportDestination(const std::string& destination) {
  const fs::path dest = destinationPath(destination);
  std::error_code ec;
  const fs::file_status st = fs::status(dest, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw InputError(destination, "-o", "is a file, not a folder; name a folder for the report");
  if (fs::is_empty(dest, ec) || holdsReport(dest)) return;
  throw InputError(
      destination, "-o",
      "holds files that are not a shadelab report; a report replaces its folder whole, so name a new "
      "or empty folder (or remove this one)");
}

StagedFolder::StagedFolder(const std::string& destination) {
  checkReportDestination(destination);
  const fs::path dest = destinationPath(destination);
  destination_ = dest.string();
  // The missing parents, top first, created and remembered so that a failed run removes them.
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dest.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.root_path()) break;
  }
  for (const fs::path& p : missing) {
    if (!fs::create_directory(p, ec) && ec) {
      for (auto it = createdParents_.begin(); it != createdParents_.end(); ++it) fs::remove(*it, ec);
      throw InputError(destination, "-o", "cannot create the folder " + p.string() + ": " + ec.message());
    }
    createdParents_.insert(createdParents_.begin(), p.string());
  }
  for (int attempt = 0; stage_.empty(); ++attempt) {
    const fs::path stage = dest.parent_path() / uniqueName(dest, "tmp");
    if (fs::create_directory(stage, ec)) {
      stage_ = stage.string();
    } else if (ec || attempt > 100) {
      const std::string why = ec ? ec.message() : "it exists";
      for (const std::string& p : createdParents_) fs::remove(p, ec);
      throw InputError(destination, "-o",
                       "cannot create the temporary folder " + stage.string() + ": " + why);
    }
  }
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(stage_, ec);
  for (const std::string& p : createdParents_) fs::remove(p, ec);  // deepest first; only if empty
}

namespace detail {
namespace {
int systemExchange(const char* from, const char* to) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_EXCHANGE);
#else
  (void)from, (void)to;
  errno = ENOSYS;
  return -1;
#endif
}
int systemMove(const char* from, const char* to) {
  return std::rename(from, to);
}
}  // namespace

FolderRenames& folderRenames() {
  static FolderRenames renames{systemExchange, systemMove};
  return renames;
}
}  // namespace detail

void StagedFolder::commit() {
  const fs::path dest(destination_), stage(stage_);
  const detail::FolderRenames& renames = detail::folderRenames();
  const auto failure = [] { return std::string(std::strerror(errno)); };
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dest, ec))) {
    if (renames.move(stage.c_str(), dest.c_str()) != 0)
      throw InputError(destination_, "-o", "cannot move the report into place: " + failure());
    committed_ = true;
    return;
  }
  // Something is there: it may have changed while the report ran.
  checkReportDestination(destination_);
  // One step: the destination never goes missing, and the stage then holds the old report.
  if (renames.exchange(stage.c_str(), dest.c_str()) == 0) {
    committed_ = true;
    fs::remove_all(stage, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw InputError(destination_, "-o", "cannot move the report into place: " + failure());
  // A file system without the exchange: the old report aside, the new one in, the old one gone;
  // if the new one cannot go in, the old one goes back.
  const fs::path old = dest.parent_path() / uniqueName(dest, "old");
  if (renames.move(dest.c_str(), old.c_str()) != 0)
    throw InputError(destination_, "-o", "cannot move the previous report aside: " + failure());
  if (renames.move(stage.c_str(), dest.c_str()) != 0) {
    std::string why = failure();
    if (renames.move(old.c_str(), dest.c_str()) != 0)
      why += "; the previous report could not be moved back and is at " + old.string();
    throw InputError(destination_, "-o", "cannot move the report into place: " + why);
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace shadelab::report
