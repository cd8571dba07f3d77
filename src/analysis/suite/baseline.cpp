#include "src/analysis/suite/baseline.h"

#include <fstream>
#include <sstream>

#include "src/core/util/error.h"

namespace shadelab::suite {

namespace {

constexpr const char* kNames[] = {"Pass", "Fail",  "Crash",        "Timeout",       "Missing",
                                  "Skip", "Flake", "ExpectedFail", "UnexpectedPass"};

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::string readText(const std::string& path, const std::string& option) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, option, "cannot be read; check the path");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

const char* statusName(Status status) {
  return kNames[int(status)];
}

std::optional<Status> parseStatus(const std::string& name) {
  for (int i = 0; i < int(sizeof kNames / sizeof kNames[0]); ++i)
    if (name == kNames[i]) return Status(i);
  return std::nullopt;
}

bool isFailure(Status s) {
  return s == Status::Fail || s == Status::Crash || s == Status::Timeout || s == Status::Missing;
}

bool isRegression(Status s) {
  return isFailure(s) || s == Status::UnexpectedPass;
}

Baseline parseBaseline(const std::string& text, const std::string& path) {
  Baseline b;
  std::istringstream in(text);
  std::string line;
  bool first = true;  // the header may follow the comments that explain the baseline
  for (int n = 1; std::getline(in, line); ++n) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const bool header = first && line == "case,status";
    first = false;
    if (header) continue;
    const std::size_t comma = line.find(',');
    const std::string where = "line " + std::to_string(n);
    if (comma == std::string::npos)
      throw InputError(path, where, "'" + line + "' is not 'case,status' (e.g. light.spot.a,Fail)");
    const std::string name = trim(line.substr(0, comma)), status = trim(line.substr(comma + 1));
    const std::optional<Status> s = parseStatus(status);
    if (name.empty() || !s || !(isFailure(*s) || *s == Status::Flake))
      throw InputError(path, where,
                       "'" + line +
                           "': the status must be Fail, Crash, Timeout, Missing or Flake (a failures.csv "
                           "of an earlier run)");
    b.expected[name] = *s;
  }
  return b;
}

Baseline readBaseline(const std::string& path) {
  return path.empty() ? Baseline{} : parseBaseline(readText(path, "--baseline"), path);
}

PatternList PatternList::parse(const std::string& text, const std::string& path) {
  PatternList list;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    try {
      list.patterns_.emplace_back(line, std::regex::ECMAScript | std::regex::optimize);
    } catch (const std::regex_error& e) {
      throw InputError(path, "line " + std::to_string(n),
                       "'" + line + "' is not a regular expression (" + e.what() + ")");
    }
  }
  return list;
}

PatternList PatternList::read(const std::string& path) {
  return path.empty() ? PatternList{} : parse(readText(path, "--skips/--flakes"), path);
}

bool PatternList::matches(const std::string& name) const {
  for (const std::regex& r : patterns_)
    if (std::regex_match(name, r)) return true;
  return false;
}

bool Expectations::knownFlake(const std::string& name) const {
  const auto it = baseline.expected.find(name);
  return flakes.matches(name) || (it != baseline.expected.end() && it->second == Status::Flake);
}

bool Expectations::expectedToFail(const std::string& name) const {
  const auto it = baseline.expected.find(name);
  return it != baseline.expected.end() && it->second != Status::Flake;
}

Status finalStatus(const Expectations& e, const std::string& name, Status first, bool retryPassed) {
  if (first == Status::Skip) return Status::Skip;
  if (e.knownFlake(name)) return isFailure(first) ? Status::Flake : Status::Pass;
  if (e.expectedToFail(name)) return isFailure(first) ? Status::ExpectedFail : Status::UnexpectedPass;
  if (isFailure(first) && retryPassed) return Status::Flake;
  return first;
}

bool shouldRetry(const Expectations& e, const std::string& name, Status first) {
  return isFailure(first) && !e.knownFlake(name) && !e.expectedToFail(name);
}

int exitCodeOf(const std::vector<Status>& statuses) {
  int code = 0;
  for (Status s : statuses) {
    if (isRegression(s)) return 2;
    if (s == Status::Flake) code = 1;
  }
  return code;
}

}  // namespace shadelab::suite
