// Arbitrary output variables (AOVs) both renderers can write beside the colour image, for the
// masks the comparison tool builds (silhouette, interior, edges). See RenderOutput (image.h)
// for the channel names and meanings.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct AovRequest {
  bool depth = false, normal = false, primid = false, coverage = false;
  // GL's depth buffer: window z in [0, 1] (glDepthRange 0..1), 1 (the cleared depth) where
  // nothing is hit. Channel "windowdepth".
  bool windowDepth = false;
  bool any() const { return depth || normal || primid || coverage || windowDepth; }
  // The channel names, in the fixed order depth, normal, primid, coverage, windowdepth.
  std::vector<std::string> channelNames() const;
};

// Parses "depth,normal,primid,coverage,windowdepth" (any subset, any order). Throws InputError
// naming `option` on an unknown name.
AovRequest parseAovList(const std::string& list, const std::string& option = "--aov");

}  // namespace shadelab
