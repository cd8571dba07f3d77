// Two tiers of errors.
//
//  * InputError is for users: something in a file or on the command line breaks the contract.
//    It names the file, the JSON path (or option) and how to fix it. Commands catch it at the
//    top, print it, and exit with ExitCode::Failure; nothing has been written by then because
//    every output goes through writeFileAtomically().
//  * SHADELAB_CHECK (check.h) is for developers: a broken invariant is a bug, never the user's
//    fault, and aborts with both values printed.
#pragma once

#include <stdexcept>
#include <string>

namespace shadelab {

// Exit codes shared by every subcommand. `diff` adds idiff's 3 (size or channel mismatch) and
// 4 (file error), see compare/idiff.h.
enum class ExitCode : int {
  Ok = 0,       // success
  Warning = 1,  // a comparison passed with warnings
  Failure = 2,  // failure, or bad input (an InputError)
};

class InputError : public std::runtime_error {
 public:
  // file: the file at fault ("" for command-line errors); where: a JSON path such as
  // "nodes[3].extensions.SHADELAB_fixed_function.surface.radius" or an option name;
  // what: what is wrong and, where it helps, how to fix it.
  InputError(std::string file, std::string where, std::string what);

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, where_, problem_;
};

}  // namespace shadelab
