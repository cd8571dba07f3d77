// shadelab artefacts KIND -o DIR: renders one classic artefact of interpolated shading against
// the ground truth and measures it. The kinds, their options and their exit rules are the
// registry's (src/analysis/artefacts/registry.h); this file builds the subcommand from it,
// parses the option texts, writes DIR/KIND.json (the scenes and images behind the numbers are
// written by the run) and prints a short table. The render parameters (--size, --threads:
// render::validate's limits, as `shadelab render`) and the kind's options are validated before
// the output folder is created or anything is rendered. A kind that ran but could not measure
// (its exit rule: tvertex, a seam too short in the image to sample) exits 2 after writing
// KIND.json, which says so.
#include <algorithm>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "src/analysis/artefacts/registry.h"
#include "src/analysis/generate/options.h"
#include "src/cli/commands.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

// One command-line option of the registry's kinds, declared once even when several kinds
// take it (--segments), holding what the command line gave.
struct KindFlag {
  const artefacts::KindOption* option = nullptr;
  std::vector<std::string> kinds;  // the kinds it applies to
  CLI::Option* cli = nullptr;
  int integer = 0;
  double number = 0;
  std::string text;  // the list types, parsed after the render parameters are checked
};

struct ArtefactsArgs {
  std::string kind, output, size = "256x256";
  int threads = 0;
  bool noImages = false;
  std::deque<KindFlag> flags;  // stable addresses: CLI11 writes into them
};

std::string kindList() {
  std::string s;
  for (const artefacts::ArtefactKind& k : artefacts::artefactKinds()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

// The flag of that spelling, or nullptr (const or not, as `flags`).
template <class Flags>
auto* flagOf(Flags& flags, const std::string& name) {
  decltype(&flags.front()) found = nullptr;
  for (auto& f : flags)
    if (f.option->flag == name) found = &f;
  return found;
}

// The values the command line gave for the kind's options, in the kind's order, each parsed as
// its type says; a list option given empty keeps the kind's default.
artefacts::OptionValues givenValues(const ArtefactsArgs& a, const artefacts::ArtefactKind& kind) {
  using artefacts::OptionType;
  artefacts::OptionValues given;
  for (const artefacts::KindOption& o : kind.options) {
    const KindFlag* f = flagOf(a.flags, o.flag);
    if (f->cli->count() == 0) continue;
    if (o.type == OptionType::Integer) {
      given[o.flag] = f->integer;
      continue;
    }
    if (o.type == OptionType::Number) {
      given[o.flag] = f->number;
      continue;
    }
    if (f->text.empty()) continue;
    switch (o.type) {
      case OptionType::NumberList: given[o.flag] = generate::parseNumberList(f->text, o.flag); break;
      case OptionType::WholeNumberList:
        given[o.flag] = parseWholeNumberList(f->text, o.flag, o.minimum);
        break;
      case OptionType::NumberTuple:
        given[o.flag] = generate::parseNumberList(f->text, o.flag, o.count, o.example);
        break;
      case OptionType::Vec3: given[o.flag] = generate::parseVec3(f->text, o.flag, o.example); break;
      case OptionType::Integer:
      case OptionType::Number: break;  // taken above
    }
  }
  return given;
}

// Returns the exit code: Failure when the kind could not measure what it is for (its exit
// rule, registry.h), after KIND.json and the table say so.
ExitCode run(const ArtefactsArgs& a) {
  const artefacts::ArtefactKind* kind = artefacts::findArtefactKind(a.kind);
  if (!kind) throw InputError("", "KIND", "unknown kind '" + a.kind + "'; choose one of: " + kindList());
  for (const KindFlag& f : a.flags) {
    if (f.cli->count() == 0 || std::find(f.kinds.begin(), f.kinds.end(), a.kind) != f.kinds.end()) continue;
    std::string list;
    for (const std::string& k : f.kinds) list += (list.empty() ? "" : " and ") + k;
    throw InputError("", f.cli->get_name(), "applies to " + list + " only, not to " + a.kind + "; drop it");
  }
  // The render parameters first, with the limits of `shadelab render` (render::validate).
  artefacts::RunContext context;
  context.viewport = parseSize(a.size);
  context.threads = a.threads;
  context.writeImages = !a.noImages;
  context.outDir = a.output;
  artefacts::validate(context);

  // The kind's options are validated whole with the context before the output folder exists:
  // bad input leaves nothing behind.
  const artefacts::PreparedRun prepared = kind->prepare(givenValues(a, *kind), context);
  stopAfterValidation();
  std::error_code ec;
  std::filesystem::create_directories(a.output, ec);
  if (!std::filesystem::is_directory(a.output))
    throw InputError(a.output, "-o", "cannot create the output folder: " + ec.message());
  artefacts::KindOutcome outcome;
  {
    auto limit = limitThreads(a.threads);
    outcome = prepared();
  }
  outcome.json["size"] = {context.viewport.width, context.viewport.height};
  const std::string path = (std::filesystem::path(a.output) / (a.kind + ".json")).string();
  writeTextFileAtomically(path, outcome.json.dump(2) + "\n");
  std::printf("%s", outcome.table.c_str());
  std::printf("wrote %s\n", path.c_str());
  if (outcome.notMeasured.empty()) return ExitCode::Ok;
  std::fprintf(stderr, "shadelab artefacts: error: %s: %s\n", a.kind.c_str(), outcome.notMeasured.c_str());
  return ExitCode::Failure;
}

// One option group per kind, in the registry's order; an option a later kind shares is
// declared once, its help naming each kind's.
void addKindOptions(CLI::App* cmd, ArtefactsArgs& a) {
  using artefacts::OptionType;
  for (const artefacts::ArtefactKind& kind : artefacts::artefactKinds()) {
    CLI::Option_group* group = nullptr;
    for (const artefacts::KindOption& o : kind.options) {
      if (KindFlag* shared = flagOf(a.flags, o.flag)) {
        if (shared->kinds.size() == 1)
          shared->cli->description(shared->kinds.front() + ": " + shared->option->help);
        shared->cli->description(shared->cli->get_description() + "; " + kind.name + ": " + o.help);
        shared->kinds.push_back(kind.name);
        continue;
      }
      if (!group) group = cmd->add_option_group(kind.name);
      KindFlag& f = a.flags.emplace_back();
      f.option = &o;
      f.kinds = {kind.name};
      if (o.type == OptionType::Integer) {
        f.integer = int(o.defaultValue);
        f.cli = group->add_option(o.flag, f.integer, o.help)->capture_default_str();
      } else if (o.type == OptionType::Number) {
        f.number = o.defaultValue;
        f.cli = group->add_option(o.flag, f.number, o.help)->capture_default_str();
      } else {
        f.cli = group->add_option(o.flag, f.text, o.help);
      }
    }
  }
}

}  // namespace

void addArtefactsCommand(CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<ArtefactsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "artefacts", "Measure a classic artefact of interpolated shading against the ground truth");
  cmd->add_option("kind", a->kind, "What to measure: " + kindList())->required();
  cmd->add_option("-o,--output", a->output, "Output folder (created): KIND.json, scenes, images")->required();
  cmd->add_option("--size", a->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_flag("--no-images", a->noImages, "Write only KIND.json and the scenes");
  addKindOptions(cmd, *a);
  cmd->callback([a, &result] { result.exitCode = int(run(*a)); });
}

}  // namespace shadelab::cli
