// The report folder's commit (src/analysis/report/report_folder.h) on the paths a Linux file
// system rarely takes, through its replaceable renames: no RENAME_EXCHANGE (the old report
// moved aside, then removed), a rename that fails once the old report is aside (the old one
// comes back), an exchange that fails for another reason (reported, nothing moved), a
// destination that changed while the report ran (checked again at commit), and a destination
// that is a symlink (its target is replaced; the link stays).
#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "src/analysis/report/report_folder.h"
#include "src/core/util/error.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::report {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::tempDir;
using test::TempDirState;

void put(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

// A folder the report writer would have written: its index.html names itself.
void writeReport(const fs::path& dir, const std::string& marker) {
  fs::create_directories(dir);
  put(dir / "index.html", "<html><head><title>shadelab report</title></head><body>" + marker + "</body>");
  put(dir / (marker + ".txt"), marker);
}

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// Replaces the process's renames for one test and puts the system's back after it.
struct RenamesFor {
  detail::FolderRenames saved = detail::folderRenames();
  explicit RenamesFor(detail::FolderRenames r) { detail::folderRenames() = r; }
  ~RenamesFor() { detail::folderRenames() = saved; }
};

int noExchange(const char*, const char*) {
  errno = EINVAL;  // what renameat2 says on a file system without RENAME_EXCHANGE
  return -1;
}
int deniedExchange(const char*, const char*) {
  errno = EACCES;
  return -1;
}
int moves = 0;
int countedMove(const char* from, const char* to) {
  ++moves;
  return std::rename(from, to);
}
int secondMoveFails(const char* from, const char* to) {
  if (++moves == 2) {
    errno = EIO;
    return -1;
  }
  return std::rename(from, to);
}

TEST(ReportFolderCommit, WithoutTheExchangeTheOldReportGoesAsideThenAway) {
  const fs::path top = tempDir("folder-no-exchange", TempDirState::Emptied);
  writeReport(top / "out", "old");
  moves = 0;
  RenamesFor renames({noExchange, countedMove});
  {
    StagedFolder folder((top / "out").string());
    writeReport(folder.path(), "new");
    folder.commit();
  }
  EXPECT_EQ(moves, 2) << "old aside, new in";
  EXPECT_EQ(names(top / "out"), (std::set<std::string>{"index.html", "new.txt"}));
  EXPECT_EQ(names(top), std::set<std::string>{"out"}) << "the old report or the stage was left";
}

TEST(ReportFolderCommit, WhenTheNewReportCannotGoInTheOldOneComesBack) {
  const fs::path top = tempDir("folder-rollback", TempDirState::Emptied);
  writeReport(top / "out", "old");
  moves = 0;
  RenamesFor renames({noExchange, secondMoveFails});
  {
    StagedFolder folder((top / "out").string());
    writeReport(folder.path(), "new");
    try {
      folder.commit();
      ADD_FAILURE() << "the commit succeeded although its rename failed";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "-o");
      EXPECT_NE(std::string(e.what()).find("cannot move the report into place: Input/output error"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(moves, 3) << "old aside, new refused, old back";
  EXPECT_EQ(names(top / "out"), (std::set<std::string>{"index.html", "old.txt"}));
  EXPECT_EQ(readFile(top / "out" / "old.txt"), "old");
  EXPECT_EQ(names(top), std::set<std::string>{"out"}) << "the stage or the old report's copy was left";
}

TEST(ReportFolderCommit, AnExchangeThatFailsForAnotherReasonMovesNothing) {
  const fs::path top = tempDir("folder-denied", TempDirState::Emptied);
  writeReport(top / "out", "old");
  moves = 0;
  RenamesFor renames({deniedExchange, countedMove});
  {
    StagedFolder folder((top / "out").string());
    writeReport(folder.path(), "new");
    EXPECT_THROW(folder.commit(), InputError);
  }
  EXPECT_EQ(moves, 0) << "a refused exchange is not a missing one: no fallback";
  EXPECT_EQ(names(top / "out"), (std::set<std::string>{"index.html", "old.txt"}));
  EXPECT_EQ(names(top), std::set<std::string>{"out"});
}

TEST(ReportFolderCommit, TheDestinationIsCheckedAgainAtCommit) {
  const fs::path top = tempDir("folder-recheck", TempDirState::Emptied);
  // Empty when the run starts; a user's file appears in it while the report runs.
  fs::create_directories(top / "out");
  {
    StagedFolder folder((top / "out").string());
    writeReport(folder.path(), "new");
    put(top / "out" / "thesis.tex", "mine");
    try {
      folder.commit();
      ADD_FAILURE() << "a folder of other files was replaced";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("holds files that are not a shadelab report"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(names(top / "out"), std::set<std::string>{"thesis.tex"});
  EXPECT_EQ(names(top), std::set<std::string>{"out"});
  // Absent when the run starts; a file takes its name meanwhile.
  {
    StagedFolder folder((top / "later").string());
    writeReport(folder.path(), "new");
    put(top / "later", "a file");
    EXPECT_THROW(folder.commit(), InputError);
  }
  EXPECT_EQ(readFile(top / "later"), "a file");
  EXPECT_EQ(names(top), (std::set<std::string>{"later", "out"}));
}

TEST(ReportFolderCommit, ASymlinkedDestinationReplacesItsTargetAndStaysALink) {
  const fs::path top = tempDir("folder-symlink", TempDirState::Emptied);
  writeReport(top / "real", "old");
  fs::create_directories(top / "links");
  fs::create_directory_symlink(top / "real", top / "links" / "out");
  for (const char* marker : {"first", "second"}) {  // the exchange, then the fallback
    moves = 0;
    RenamesFor renames(std::string(marker) == "first" ? detail::folderRenames()
                                                      : detail::FolderRenames{noExchange, countedMove});
    {
      StagedFolder folder((top / "links" / "out").string());
      writeReport(folder.path(), marker);
      folder.commit();
    }
    ASSERT_TRUE(fs::is_symlink(top / "links" / "out")) << marker << ": the link was replaced by a folder";
    EXPECT_EQ(fs::read_symlink(top / "links" / "out"), top / "real");
    EXPECT_EQ(names(top / "real"), (std::set<std::string>{"index.html", std::string(marker) + ".txt"}));
    EXPECT_EQ(names(top), (std::set<std::string>{"links", "real"})) << marker;
    EXPECT_EQ(names(top / "links"), std::set<std::string>{"out"}) << marker;
  }
}

}  // namespace
}  // namespace shadelab::report
