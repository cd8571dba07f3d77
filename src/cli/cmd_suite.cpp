// shadelab suite: the conformance suite's commands (docs/SUITE.md). This file holds only the
// parent command; each child registers itself from its own file.
#include <memory>

#include "src/cli/commands.h"

namespace shadelab::cli {

void addSuiteCommand(CLI::App& app, CommandResult& result) {
  CLI::App* suite = app.add_subcommand(
      "suite",
      "A conformance suite of GL 2.1 fixed-function cases: generate the corpus, run a caselist through a "
      "renderer, merge shards (docs/SUITE.md)");
  suite->require_subcommand(1);
  suite->footer("Run `shadelab suite COMMAND --help` for a command's options.");
  addSuiteGenerateCommand(suite, result);
  addSuiteRunCommands(suite, result);
}

}  // namespace shadelab::cli
