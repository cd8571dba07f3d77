// shadelab suite: conformance suites over many cases (docs/SUITE.md). Each kind registers
// itself on this parent command.
#include "src/cli/commands.h"

namespace shadelab::cli {

void addSuiteCommand(CLI::App& app, CommandResult& result) {
  CLI::App* suite = app.add_subcommand(
      "suite", "Conformance suites: run a caselist through a renderer and judge every image (docs/SUITE.md)");
  suite->require_subcommand(1);
  addSuiteRunCommands(suite, result);
}

}  // namespace shadelab::cli
