// A report folder appears whole or not at all, as util/atomic_file.h does for one file: the
// report is written into a fresh temporary folder beside the destination, and only a complete
// one is renamed onto it. A run that fails leaves the destination as it was (absent, or the
// previous report), and a run that succeeds leaves exactly its own files: a page of a scene no
// longer in the report does not survive.
//
// The destination is replaced whole, so it must be absent, an empty folder, or a folder that
// holds a shadelab report (its index.html says so); anything else is refused before anything
// is written, lest a report replace a folder of other files.
//
// What it does not do: lock against a second report run into the same destination at the same
// time (the last one to finish wins), or clean up the temporary folder of a killed process
// (".NAME.tmpPID-N" beside the destination; a later run leaves it alone).
#pragma once

#include <string>
#include <vector>

namespace shadelab::report {

// Throws InputError naming -o when `destination` cannot be replaced by a report.
void checkReportDestination(const std::string& destination);

class StagedFolder {
 public:
  // Checks the destination (checkReportDestination), creates its missing parent folders and
  // the temporary folder beside it. Throws InputError naming -o when they cannot be created.
  explicit StagedFolder(const std::string& destination);
  // Unless committed: removes the temporary folder and the parents this created.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where to write the report.
  const std::string& path() const { return stage_; }
  // Puts the temporary folder in the destination's place (swapped in one step where the file
  // system can) and removes the previous contents.
  void commit();

 private:
  std::string destination_, stage_;
  std::vector<std::string> createdParents_;  // deepest first
  bool committed_ = false;
};

namespace detail {
// The renames commit() makes, replaceable by tests to take the paths a Linux file system rarely
// takes: no RENAME_EXCHANGE (EINVAL on file systems without it), and a rename that fails after
// the previous report was moved aside. Each returns 0, or -1 with errno set, as the system
// calls do.
struct FolderRenames {
  int (*exchange)(const char* from, const char* to);  // renameat2(RENAME_EXCHANGE)
  int (*move)(const char* from, const char* to);      // rename(2)
};
// The process's renames (the system calls unless a test replaced them; not thread-safe).
FolderRenames& folderRenames();
}  // namespace detail

}  // namespace shadelab::report
