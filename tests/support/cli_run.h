// Running programs from a test: runCommand runs a shell command (sh -c) and hands back its exit
// code, stdout and stderr; runShadelab runs the shadelab binary under test (SHADELAB_BINARY,
// defined for every GoogleTest binary by tests/CMakeLists.txt) with the given arguments.
// Arguments are shell text: quote paths with shellQuote.
//
// What this does not do: time out, feed stdin, or run anything without a shell. The output is
// captured through files in tempDir("cli-run"), so a command may itself redirect its streams.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {

struct CommandResult {
  int exitCode = -1;  // the exit status; -1 when the command did not exit normally
  std::string out;    // stdout (and stderr, when merged)
  std::string err;    // stderr, unless merged into out
};

enum class Stderr { Separate, Merged };

// 'text' for the shell, with any single quote in it escaped.
inline std::string shellQuote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline CommandResult runCommand(const std::string& command, Stderr stderrMode = Stderr::Separate) {
  const std::filesystem::path dir = tempDir("cli-run");
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string redirect = stderrMode == Stderr::Merged ? " 2>&1" : " 2> " + shellQuote(err.string());
  const int status = std::system(("( " + command + "\n) > " + shellQuote(out.string()) + redirect).c_str());
  CommandResult r;
  r.exitCode = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  if (stderrMode == Stderr::Separate) r.err = readFile(err);
  std::error_code ec;
  std::filesystem::remove(out, ec);
  std::filesystem::remove(err, ec);
  return r;
}

// `shadelab ARGS`, the binary this build made.
inline CommandResult runShadelab(const std::string& args, Stderr stderrMode = Stderr::Separate) {
  return runCommand(shellQuote(SHADELAB_BINARY) + " " + args, stderrMode);
}

}  // namespace shadelab::test
