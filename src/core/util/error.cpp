#include "src/core/util/error.h"

namespace shadelab {

namespace {
std::string formatInputError(const std::string& file, const std::string& where, const std::string& what) {
  std::string s;
  if (!file.empty()) s += file;
  if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
  s += (s.empty() ? "" : ": ") + what;
  return s;
}
}  // namespace

InputError::InputError(std::string file, std::string where, std::string what)
    : std::runtime_error(formatInputError(file, where, what)),
      file_(std::move(file)),
      where_(std::move(where)),
      problem_(std::move(what)) {}

}  // namespace shadelab
