#include "src/cli/app.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <system_error>

#include <CLI/CLI.hpp>

#include "src/cli/commands.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

// Thrown by stopAfterValidation() in RunMode::ParseOnly; run() turns it into exit 0.
struct ParsedOnly {};

RunMode currentMode = RunMode::Full;

// The chain of subcommands the parse selected, e.g. {"scene", "sphere"}.
std::vector<const CLI::App*> selectedChain(const CLI::App& app) {
  std::vector<const CLI::App*> chain;
  const CLI::App* at = &app;
  for (;;) {
    // Option groups are nameless subcommands to CLI11; they are not part of the command's name.
    const std::vector<const CLI::App*> next =
        at->get_subcommands([](const CLI::App* s) { return s->parsed() && !s->get_name().empty(); });
    if (next.empty()) break;
    at = next.front();
    chain.push_back(at);
  }
  return chain;
}

std::string commandName(const std::vector<const CLI::App*>& chain) {
  std::string s;
  for (const CLI::App* c : chain) s += (s.empty() ? "" : " ") + c->get_name();
  return s;
}

// The names of a command's subcommands, "a, b, c".
std::string subcommandList(const CLI::App& command) {
  std::string s;
  for (const CLI::App* sub :
       command.get_subcommands([](const CLI::App* c) { return !c->get_name().empty(); }))
    s += (s.empty() ? "" : ", ") + sub->get_name();
  return s;
}

// CLI11 reports a missing or misspelt subcommand as "A subcommand is required" or "The
// following arguments were not expected": neither says what was wrong or what would be right.
// When the deepest selected command wants a subcommand and got none, the message names the word
// that was given in its place (the first one after the command that is not an option) and lists
// the choices. Returns "" when the error is of another kind.
std::string missingSubcommandMessage(const CLI::App& app, const std::vector<std::string>& args,
                                     bool onlyUnknown = false) {
  const std::vector<const CLI::App*> chain = selectedChain(app);
  const CLI::App& deepest = chain.empty() ? app : *chain.back();
  const auto named = [](const CLI::App* s) { return !s->get_name().empty(); };
  if (deepest.get_subcommands(named).empty()) return "";
  // The word after the deepest command's own name (or after the program name at the top).
  std::size_t at = 1;
  for (const CLI::App* c : chain) {
    while (at < args.size() && args[at] != c->get_name()) ++at;
    ++at;
  }
  std::string given;
  for (; at < args.size(); ++at)
    if (!args[at].empty() && args[at][0] != '-') {
      given = args[at];
      break;
    }
  const bool top = chain.empty();
  const std::string what = top ? "command" : "kind of '" + commandName(chain) + "'";
  const std::string help = "shadelab " + (top ? std::string() : commandName(chain) + " ") + "--help";
  if (given.empty())
    return onlyUnknown ? ""
                       : "give a " + what + ": one of " + subcommandList(deepest) + " (see " + help + ")";
  return "'" + given + "' is not a " + what + "; choose one of " + subcommandList(deepest) + " (see " + help +
         ")";
}

// CLI11's wording for an option without its value ("--size: 1 required TEXT missing") and
// for an unknown argument, said in the terms a user can act on. Returns "" for other errors.
std::string plainerMessage(const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && what.find(" required ") != std::string::npos &&
      what.find(" missing") != std::string::npos) {
    const std::string option = what.substr(0, what.find(':'));
    return option + " needs a value after it (for example " + option + " VALUE)";
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::size_t colon = what.find(": ");
    const std::string extras = colon == std::string::npos ? what : what.substr(colon + 2);
    return (extras.rfind('-', 0) == 0 ? "unknown option " : "unexpected argument ") + extras;
  }
  return "";
}

void printError(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "shadelab%s%s: error: %s\n", command.empty() ? "" : " ", command.c_str(),
               message.c_str());
}

}  // namespace

void stopAfterValidation() {
  if (currentMode == RunMode::ParseOnly) throw ParsedOnly{};
}

int run(const std::vector<std::string>& argsIn, RunMode mode) {
  currentMode = mode;
  CLI::App app{
      "shadelab: how wrong are flat, Gouraud and Phong shading, where, and why.\n"
      "Renders glTF scenes (docs/SCENE_FORMAT.md) and OBJ/PLY/STL/OFF meshes (docs/MESH_INPUT.md)\n"
      "with an exact ray tracer and a GL-style scanline rasterizer, and measures the difference.",
      "shadelab"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shadelab 0.1.0");
  app.footer(
      "Exit codes: 0 success; 1 a comparison passed with warnings; 2 failure or bad input;\n"
      "diff also uses 3 (size or channel mismatch) and 4 (file error), as idiff.");
  CommandResult result;
  addSceneCommand(app, result);
  addInspectCommand(app, result);
  addRenderCommand(app, result);
  addDiffCommand(app, result);
  addArtefactsCommand(app, result);
  addReportCommand(app, result);
  addTradeoffCommand(app, result);
  addVerifyCommand(app, result);
  addSuiteCommand(app, result);

  // idiff's single-dash spellings, which CLI11 cannot declare, become diff's own names.
  std::vector<std::string> args = argsIn.empty() ? std::vector<std::string>{"shadelab"} : argsIn;
  args = idiffSpellings(args);
  std::string command = args.size() > 1 ? args[1] : "";
  // CLI11 (2.1, Debian 12) loops forever on an empty argument that is followed by an option (found by
  // tests/fuzz, crashes/cli/empty-argument-hang), so none reaches it; an empty value can still
  // be given as --name=.
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i].empty()) {
      printError(command, "argument " + std::to_string(i) +
                              " is empty (''); remove it, or give an empty option value as --name=");
      return int(ExitCode::Failure);
    }
  try {
    try {
      std::vector<char*> rewritten;
      for (std::string& arg : args) rewritten.push_back(arg.data());
      app.parse(int(rewritten.size()), rewritten.data());
    } catch (const CLI::CallForHelp& e) {
      // `shadelab bogus --help` is CLI11's request for the top help, with the word left over:
      // answered with that help and exit 0, a script probing for a command would believe it
      // exists. A word that names no command is the error it is without --help.
      const std::string unknown = missingSubcommandMessage(app, args, true);
      if (!unknown.empty()) {
        printError(commandName(selectedChain(app)), unknown);
        return int(ExitCode::Failure);
      }
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      const std::vector<const CLI::App*> chain = selectedChain(app);
      const std::string name = commandName(chain);
      const std::string help = "; see shadelab " + (name.empty() ? "" : name + " ") + "--help";
      std::string message = missingSubcommandMessage(app, args);
      if (message.empty()) message = plainerMessage(e);
      if (message.empty()) message = e.what();
      if (message.find("--help") == std::string::npos) message += help;
      printError(name, message);
      return int(ExitCode::Failure);
    }
  } catch (const ParsedOnly&) {
    return int(ExitCode::Ok);
  } catch (const InputError& e) {
    printError(command, e.what());
    return result.exitCode > int(ExitCode::Failure) ? result.exitCode : int(ExitCode::Failure);
  } catch (const std::bad_alloc&) {
    printError(command, "out of memory; try a smaller --size or --spp, or fewer --threads");
    return int(ExitCode::Failure);
  } catch (const std::system_error& e) {
    // A thread that cannot start (EAGAIN) is, under a memory limit, memory for its stack.
    if (e.code() == std::errc::resource_unavailable_try_again || e.code() == std::errc::not_enough_memory)
      printError(command, std::string("out of memory (") + e.what() +
                              "); try a smaller --size or --spp, or --threads 1");
    else
      printError(command, e.what());
    return int(ExitCode::Failure);
  } catch (const std::exception& e) {
    printError(command, e.what());
    return int(ExitCode::Failure);
  }
  return result.exitCode;
}

}  // namespace shadelab::cli
