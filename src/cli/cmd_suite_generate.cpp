// shadelab suite generate -o DIR: writes the conformance corpus (src/analysis/suite/corpus.h)
// into DIR: caselist.txt and cases/NAME.gltf. --list prints the case names (with size and
// method) instead of writing anything.
#include <cstdio>
#include <memory>

#include "src/analysis/suite/corpus.h"
#include "src/cli/commands.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct SuiteGenerateArgs {
  std::string output;
  suite::CorpusOptions corpus;
  bool list = false;
};

void run(const SuiteGenerateArgs& a) {
  suite::validateCorpusOptions(a.corpus);
  if (a.list) {
    stopAfterValidation();
    for (const suite::CorpusCase& c : suite::generateCorpus(a.corpus))
      std::printf("%s  %dx%d  %s\n", c.name.c_str(), c.width, c.height, c.method.c_str());
    return;
  }
  if (a.output.empty())
    throw InputError("", "-o", "give the folder to write the corpus into, e.g. -o corpus (or --list)");
  suite::checkCorpusFolder(a.output);
  stopAfterValidation();
  const std::vector<suite::CorpusCase> cases = suite::writeCorpus(a.output, a.corpus);
  std::printf("shadelab suite generate: wrote %zu cases (corpus version %s) to %s/caselist.txt\n",
              cases.size(), a.corpus.version.c_str(), a.output.c_str());
}

}  // namespace

void addSuiteGenerateCommand(CLI::App* suite, CommandResult& result) {
  auto a = std::make_shared<SuiteGenerateArgs>();
  CLI::App* cmd = suite->add_subcommand(
      "generate",
      "Write the conformance corpus: a caselist and one self-contained .gltf per case, a pairwise "
      "covering of the fixed-function state plus groups and extremes (docs/SUITE.md, \"The corpus\")");
  cmd->add_option("-o,--output", a->output,
                  "Folder to write into: new, empty, or an earlier corpus (its cases are replaced)");
  cmd->add_option("--corpus-version", a->corpus.version,
                  "The version written into caselist.txt and every scene's asset.extras; the same "
                  "version writes the same bytes")
      ->capture_default_str();
  cmd->add_flag("--list", a->list, "Print each case's name, size and method instead of writing files");
  cmd->callback([a, &result] {
    run(*a);
    result.exitCode = int(ExitCode::Ok);
  });
}

}  // namespace shadelab::cli
