// shadelab tradeoff: not built yet; a later issue fills it in.
#include "cli/commands.h"
#include "util/error.h"

namespace shadelab::cli {

void addTradeoffCommand(CLI::App& app, CommandResult& result) {
  CLI::App* cmd = app.add_subcommand("tradeoff", "(not built yet) see the project's issues");
  cmd->allow_extras();
  cmd->callback([&result] {
    std::fprintf(stderr, "shadelab tradeoff: not built yet; see the project's open issues\n");
    result.exitCode = 2;
  });
}

}  // namespace shadelab::cli
