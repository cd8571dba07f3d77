// results.junit.xml of a suite run: one <testsuite name="shadelab-suite">, one <testcase> per
// case (classname: the case name up to its last dot, name: the rest), in caselist order, in the
// JUnit XML that GitLab's and Jenkins' test reports read. A regression (a failure not in the
// baseline, an unexpected pass) carries <failure type="STATUS" message="the verdict line"> with
// the diagnosis as its text; a skipped case <skipped/>; an expected failure and a flake pass,
// saying so in <system-out>. The time attribute is the case's seconds.
//
// What this does not do: decide statuses (baseline.h) or write the file (results.h).
#pragma once

#include <string>
#include <vector>

#include "src/analysis/suite/results.h"

namespace shadelab::suite {

std::string junitXml(const std::vector<CaseRecord>& records);

// Text escaped for XML content and attributes (&, <, >, ", '), control characters dropped.
std::string xmlEscape(const std::string& text);

}  // namespace shadelab::suite
