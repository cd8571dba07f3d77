// What a case's result means against what was expected, as Mesa's deqp-runner says it: the
// statuses, the baseline (a failures.csv of an earlier run), the skip and known-flake lists,
// and the run's exit code.
//
//  * failures.csv: `case,status` lines (# comments, and a header line `case,status` before the
//    first entry, allowed),
//    status one of Fail, Crash, Timeout, Missing, Flake. A case listed with Flake is a known
//    flake; any other status says the case is expected to fail (with any failing status).
//  * skips and flakes files: one ECMAScript regular expression per line, matched against the
//    whole case name; blank lines and lines starting with # are ignored.
//
// What this does not do: run anything or read results (runner.h, results.h).
#pragma once

#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace shadelab::suite {

enum class Status { Pass, Fail, Crash, Timeout, Missing, Skip, Flake, ExpectedFail, UnexpectedPass };

const char* statusName(Status status);  // "Pass", "Fail", ..., "UnexpectedPass"
// The inverse of statusName; nullopt for anything else.
std::optional<Status> parseStatus(const std::string& name);

// Fail, Crash, Timeout, Missing: what a renderer's attempt can end as, besides Pass.
bool isFailure(Status status);
// A result that fails the run (exit 2): a failure not expected, or an unexpected pass.
bool isRegression(Status status);

struct Baseline {
  std::map<std::string, Status> expected;  // case -> the status the baseline lists
};

// Throws InputError (file, line N, what is wrong) on a malformed line or status.
Baseline parseBaseline(const std::string& text, const std::string& path);
Baseline readBaseline(const std::string& path);  // "" -> empty

class PatternList {
 public:
  // Throws InputError (file, line N) on a regular expression that does not compile.
  static PatternList parse(const std::string& text, const std::string& path);
  static PatternList read(const std::string& path);  // "" -> empty
  bool matches(const std::string& name) const;
  bool empty() const { return patterns_.empty(); }

 private:
  std::vector<std::regex> patterns_;
};

struct Expectations {
  Baseline baseline;
  PatternList skips, flakes;
  bool skipped(const std::string& name) const { return skips.matches(name); }
  bool knownFlake(const std::string& name) const;
  bool expectedToFail(const std::string& name) const;
};

// The reported status of a case whose first attempt ended as `first`; `retryPassed` says a
// re-run (--retries) passed. Skip stays Skip.
//   known flake:       a failure -> Flake; Pass -> Pass
//   in the baseline:   a failure -> ExpectedFail; Pass -> UnexpectedPass
//   otherwise:         a failure that passed on a retry -> Flake; else the failure itself
Status finalStatus(const Expectations& e, const std::string& name, Status first, bool retryPassed);

// Whether a failing first attempt is worth re-running: not a known flake, not expected to fail.
bool shouldRetry(const Expectations& e, const std::string& name, Status first);

// 2 when any status is a regression, else 1 when any is a Flake, else 0.
int exitCodeOf(const std::vector<Status>& statuses);

}  // namespace shadelab::suite
