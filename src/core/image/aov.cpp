#include "src/core/image/aov.h"

#include <sstream>

#include "src/core/util/error.h"

namespace shadelab {

std::vector<std::string> AovRequest::channelNames() const {
  std::vector<std::string> names;
  if (depth) names.push_back("Z");
  if (normal) names.insert(names.end(), {"N.X", "N.Y", "N.Z"});
  if (primid) names.push_back("primid");
  if (coverage) names.push_back("coverage");
  if (windowDepth) names.push_back("windowdepth");
  return names;
}

AovRequest parseAovList(const std::string& list, const std::string& option) {
  AovRequest r;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    if (item == "depth")
      r.depth = true;
    else if (item == "normal")
      r.normal = true;
    else if (item == "primid")
      r.primid = true;
    else if (item == "coverage")
      r.coverage = true;
    else if (item == "windowdepth")
      r.windowDepth = true;
    else
      throw InputError(
          "", option, "unknown AOV '" + item + "'; choose from depth, normal, primid, coverage, windowdepth");
  }
  return r;
}

}  // namespace shadelab
