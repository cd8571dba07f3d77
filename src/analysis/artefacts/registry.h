// The artefact kinds `shadelab artefacts KIND` knows, as one registry: each kind's name, its
// options (as the command line spells them, their types and defaults), how it runs and when a
// run that finished counts as a failure (its exit rule). The CLI builds the subcommand from
// this list: the KIND choices, one option group per kind, the refusal of another kind's option.
//
// What it does not do: parse option texts (the CLI turns "1,4" into the typed OptionValue
// the option's type names, with the parse errors users see), create the output folder, write
// KIND.json or print. Each kind's own types are in its header (perspective.h, ...), the shared
// context in run_context.h.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

// What an option's text holds, and so how the CLI parses it.
enum class OptionType {
  Integer,          // one whole number: int
  Number,           // one number: double
  NumberList,       // "a,b,...", one or more finite numbers: std::vector<double>
  WholeNumberList,  // "a,b,...", whole numbers >= KindOption::minimum: std::vector<int>
  NumberTuple,      // exactly KindOption::count numbers (example: KindOption::example): std::vector<double>
  Vec3,             // "x,y,z" (example: KindOption::example): glm::dvec3
};
using OptionValue = std::variant<int, double, std::vector<int>, std::vector<double>, glm::dvec3>;
// The options a command line gave, by flag; an option not in it keeps the kind's default.
using OptionValues = std::map<std::string, OptionValue>;

struct KindOption {
  std::string flag;  // "--lengths"
  std::string help;  // list types say their default here
  OptionType type = OptionType::Number;
  double defaultValue = 0;  // Integer and Number: the kind's default (shown by --help)
  int minimum = 1;          // WholeNumberList
  std::size_t count = 0;    // NumberTuple
  std::string example;      // NumberTuple and Vec3: what a parse error suggests
};

// What a finished run gives the command.
struct KindOutcome {
  nlohmann::json json;  // DIR/KIND.json (the command adds "size")
  std::string table;    // the short table printed
  // The kind's exit rule: empty when the run measured what it is for; else why not (the
  // command exits with a failure after writing KIND.json and the table, which say so).
  std::string notMeasured;
};

// A kind's run with its options set and validated, not started.
using PreparedRun = std::function<KindOutcome()>;

struct ArtefactKind {
  std::string name;
  std::vector<KindOption> options;  // in the order they are applied
  // Sets the given options on the kind's defaults and validates them with the context
  // (the kind's validate(options, context)): throws InputError before anything is written or
  // rendered. The value of each given option has its type's alternative.
  std::function<PreparedRun(const OptionValues& given, const RunContext& context)> prepare;
};

// The kinds, in the order `shadelab artefacts` lists them.
const std::vector<ArtefactKind>& artefactKinds();
// The kind of that name, or nullptr.
const ArtefactKind* findArtefactKind(const std::string& name);

}  // namespace shadelab::artefacts
