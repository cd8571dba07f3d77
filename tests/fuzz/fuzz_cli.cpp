// Fuzz target: the command line's option parsing and validation, every subcommand. The input
// is argv after the program name, one token per NUL-separated field (or, when the input has no
// NUL, per line), run through cli::run in RunMode::ParseOnly (src/cli/app.h): options are
// parsed and validated as the executable does, and the command stops before it reads, renders
// or writes anything. Any exit code is fine; a crash, a sanitizer report or an exception that
// escapes run() is a bug.
//
// stdout (help text) is closed by `make fuzz` (-close_fd_mask=1); the error messages on stderr
// go to the run's log.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "src/cli/app.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const char separator = text.find('\0') != std::string::npos ? '\0' : '\n';
  std::vector<std::string> args{"shadelab"};
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find(separator, pos), text.size());
    args.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  // A trailing separator ends the last token; it does not add an empty one.
  if (args.size() > 1 && args.back().empty()) args.pop_back();
  if (args.size() > 64) return -1;  // longer command lines add nothing but time
  (void)shadelab::cli::run(args, shadelab::cli::RunMode::ParseOnly);
  return 0;
}
