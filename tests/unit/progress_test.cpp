// The progress bar's pacing (src/core/util/progress.h), driven by work units and a fake clock:
// Always draws each move of the percentage, in order, on any stream; Auto draws only on a
// terminal, only after the first second, at most every 100 ms; Never draws nothing; the
// environment variable chooses among them and refuses anything else.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab {
namespace {

using namespace std::chrono_literals;

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s.push_back(char(c));
  return s;
}

// The percentages drawn, in order.
std::vector<int> percents(const std::string& text) {
  std::vector<int> out;
  const std::regex bar("\\] +([0-9]+)% ");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), bar); it != std::sregex_iterator(); ++it)
    out.push_back(std::stoi((*it)[1]));
  return out;
}

TEST(ProgressBar, AlwaysDrawsEveryMoveOfThePercentageAsALogLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("work", 10, ProgressPacing::Always, f);
    for (int i = 0; i < 10; ++i) bar.advance();
  }
  const std::string text = contents(f);
  EXPECT_EQ(percents(text), (std::vector<int>{10, 20, 30, 40, 50, 60, 70, 80, 90, 100})) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos) << "a log gets lines, not carriage returns";
  EXPECT_EQ(text.find("\033["), std::string::npos) << "nor terminal escapes";
  // 40 cells, a tenth of them filled.
  EXPECT_NE(text.find("work [" + std::string(4, '#') + std::string(36, '.') + "]  10%"), std::string::npos)
      << text;
  std::fclose(f);
}

TEST(ProgressBar, AlwaysDrawsAtMostOncePerPercentAndNeverGoesBack) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("work", 40000, ProgressPacing::Always, f);
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t)
      workers.emplace_back([&] {
        for (int i = 0; i < 10000; ++i) bar.advance();
      });
    for (std::thread& w : workers) w.join();
    EXPECT_EQ(bar.value(), 40000);
  }
  const std::vector<int> p = percents(contents(f));
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.back(), 100);
  EXPECT_LE(p.size(), 101u);
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_LT(p[i - 1], p[i]) << "at draw " << i;
  std::fclose(f);
}

TEST(ProgressBar, AutoAndNeverDrawNothingOffATerminal) {
  for (ProgressPacing pacing : {ProgressPacing::Auto, ProgressPacing::Never}) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    auto now = std::chrono::steady_clock::time_point{};
    {
      ProgressBar bar("work", 10, pacing, f, [&] { return now; });
      for (int i = 0; i < 10; ++i) {
        now += 5s;
        bar.advance();
      }
    }
    EXPECT_EQ(contents(f), "");
    std::fclose(f);
  }
}

// A pseudo-terminal: the bar writes to its slave side, the test reads the master side.
struct Pty {
  int master = -1;
  std::FILE* slave = nullptr;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    const int s = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
    if (s >= 0) slave = ::fdopen(s, "w");
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  }
  ~Pty() {
    if (slave) std::fclose(slave);
    if (master >= 0) ::close(master);
  }
  std::string read() {
    std::string s;
    char buffer[4096];
    for (ssize_t n; (n = ::read(master, buffer, sizeof buffer)) > 0;) s.append(buffer, std::size_t(n));
    return s;
  }
};

TEST(ProgressBar, AutoOnATerminalWaitsASecondThenRedrawsInPlaceAtMostTenTimesASecond) {
  Pty pty;
  ASSERT_NE(pty.slave, nullptr) << "no pseudo-terminal";
  auto now = std::chrono::steady_clock::time_point{};
  ProgressBar bar("work", 100, ProgressPacing::Auto, pty.slave, [&] { return now; });
  now += 900ms;
  bar.advance(10);
  EXPECT_EQ(pty.read(), "") << "drawn before the first second";
  now += 200ms;  // 1.1 s
  bar.advance(10);
  const std::string first = pty.read();
  EXPECT_EQ(percents(first), std::vector<int>{20}) << first;
  EXPECT_EQ(first.rfind('\r', 0), 0u) << "a terminal's redraw starts with a carriage return";
  EXPECT_NE(first.find("ETA 4s"), std::string::npos) << first;  // 1.1 s for 20 units, 80 to go
  now += 50ms;
  bar.advance(10);
  EXPECT_EQ(pty.read(), "") << "redrawn within 100 ms";
  now += 60ms;
  bar.advance(10);
  EXPECT_EQ(percents(pty.read()), std::vector<int>{40});
  bar.done();
  const std::string last = pty.read();
  EXPECT_EQ(percents(last), std::vector<int>{100}) << last;
  EXPECT_NE(last.find('\n'), std::string::npos) << "the finished bar ends its line";
}

TEST(ProgressBar, TheEnvironmentChoosesThePacingAndRefusesAnythingElse) {
  ::unsetenv("SHADELAB_PROGRESS");
  EXPECT_EQ(ProgressBar::environmentPacing(), ProgressPacing::Auto);
  ::setenv("SHADELAB_PROGRESS", "always", 1);
  EXPECT_EQ(ProgressBar::environmentPacing(), ProgressPacing::Always);
  ::setenv("SHADELAB_PROGRESS", "never", 1);
  EXPECT_EQ(ProgressBar::environmentPacing(), ProgressPacing::Never);
  ::setenv("SHADELAB_PROGRESS", "sometimes", 1);
  try {
    ProgressBar::environmentPacing();
    ADD_FAILURE() << "'sometimes' accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "SHADELAB_PROGRESS");
    EXPECT_NE(std::string(e.what()).find("use auto, always or never"), std::string::npos) << e.what();
  }
  ::unsetenv("SHADELAB_PROGRESS");
}

}  // namespace
}  // namespace shadelab
