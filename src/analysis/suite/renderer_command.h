// The renderer a suite runs: which program draws a case, and running it as a child process.
//
// A renderer is named on the command line as one of
//   gl                 shadelab-gl, a whole batch of cases per process
//                      (`shadelab-gl --caselist SUBLIST -o DIR`, DIR/NAME.png per case), and one
//                      case per process (`shadelab-gl SCENE -o OUT --size WxH --method M`) to pin
//                      a batch's crash on one case;
//   mesa               shadelab-mesa SCENE -o OUT --method M --size WxH (tests/oracle);
//   shadelab:METHOD [FLAGS...]
//                      `shadelab render` with the rasterizer's METHOD (flat | gouraud) for every
//                      case, drawn and judged with it, and FLAGS appended (`--interp screen`
//                      draws a known mistake on purpose);
//   a command template with the placeholders {scene} {out} {width} {height} {method}, split
//                      into words without a shell: spaces separate words, '...' and "..."
//                      quote (no escapes inside single quotes; \" and \\ inside double quotes).
//
// A child runs without a shell (posix_spawn) in a process group of its own, its stdout and
// stderr going to files; on its timeout the whole group is killed (SIGKILL), so a script's own
// children die with it.
//
// What this does not do: judge images (runner.h), or look for programs beyond the places
// named in RendererPaths. A template's program must exist when the run starts (a path, or a
// name on PATH).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/core/scene/caselist.h"

namespace shadelab::suite {

// Splits a command template into words; throws InputError (naming `option`) on an unclosed
// quote or an empty template.
std::vector<std::string> splitCommandTemplate(const std::string& text,
                                              const std::string& option = "--renderer");

// The words with {scene} {out} {width} {height} {method} replaced; throws InputError on an
// unknown {placeholder}.
std::vector<std::string> expandTemplate(const std::vector<std::string>& words, const SuiteCase& c,
                                        const std::string& out);

// Where the named renderers' programs are: the options' paths when given, else found beside
// `selfPath` (the running shadelab), in its ../tests/oracle (mesa), then on PATH.
struct RendererPaths {
  std::string selfPath;  // the shadelab executable (for shadelab:METHOD)
  std::string gl, mesa;  // --gl, --mesa; "" to look for them
};

struct Renderer {
  std::string spec;                   // as given, recorded in run.json
  std::vector<std::string> single;    // one case per process: a template
  std::vector<std::string> batch;     // gl: {caselist} {outdir}; empty when cases run one by one
  std::optional<std::string> method;  // shadelab:METHOD: the method every case is judged with
};

// Throws InputError naming --renderer (or --gl / --mesa) when the spec is malformed or the
// program cannot be found (the message says where it looked and which option gives the path).
Renderer parseRenderer(const std::string& spec, const RendererPaths& paths, int threadsPerCase);

enum class ChildEnd { Exited, Signalled, TimedOut, NotStarted };

struct ChildResult {
  ChildEnd end = ChildEnd::NotStarted;
  int code = 0;  // exit status (Exited), signal number (Signalled, TimedOut: SIGKILL), errno (NotStarted)
  double seconds = 0;
  std::string describe()
      const;  // "exited with status 3", "was killed by signal 11 (Segmentation fault)", ...
};

// Runs argv[0] (looked up on PATH when it has no '/') with stdout and stderr written to the
// two files; kills its process group after timeoutSeconds (<= 0: no limit).
ChildResult runChild(const std::vector<std::string>& argv, const std::string& stdoutPath,
                     const std::string& stderrPath, double timeoutSeconds);

// SIGKILLs the process groups of every child runChild is waiting for now. Async-signal-safe:
// the runner calls it from its SIGINT/SIGTERM/SIGHUP handler.
void killRunningChildren();

}  // namespace shadelab::suite
