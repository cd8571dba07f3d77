// The generator's framing promise, as the tests check it: with the default camera every vertex
// of the first mesh projects inside a default-sized image, in front of the near plane, and the
// object spans a good part of it (not a speck in the middle).
#pragma once

#include <algorithm>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "src/core/scene/scene.h"

namespace shadelab::test {

inline void expectFramed(const Scene& s) {
  const Viewport vp;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const glm::dvec3& p : s.meshes[0].positionsEye) {
    ASSERT_LT(p.z, -s.camera.znear);
    const glm::dvec3 w = windowFromEye(s.camera, vp, p);
    lo = glm::min(lo, glm::dvec2(w));
    hi = glm::max(hi, glm::dvec2(w));
  }
  EXPECT_GE(lo.x, 0.0);
  EXPECT_GE(lo.y, 0.0);
  EXPECT_LE(hi.x, vp.width);
  EXPECT_LE(hi.y, vp.height);
  EXPECT_GT(std::max(hi.x - lo.x, hi.y - lo.y), 0.5 * vp.width);
}

}  // namespace shadelab::test
