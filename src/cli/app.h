// The shadelab command line as a function, so the executable (main.cpp) and the fuzz target
// of the option parser (tests/fuzz/fuzz_cli.cpp) drive the same code: the app with every
// subcommand registered, the parse, and the mapping of exceptions to messages and exit codes
// (commands.h lists them).
#pragma once

#include <string>
#include <vector>

namespace shadelab::cli {

enum class RunMode {
  Full,       // parse, validate, then load, render and write as the command says
  ParseOnly,  // parse and validate every option, then stop before the first file is read or written
};

// Runs `shadelab args[1..]` (args[0] is the program name) and returns the exit code; messages
// go to stdout and stderr as the executable prints them. In ParseOnly mode a valid command line
// returns 0 having loaded, rendered and written nothing.
int run(const std::vector<std::string>& args, RunMode mode = RunMode::Full);

}  // namespace shadelab::cli
