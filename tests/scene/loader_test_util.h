// Shared helpers of the loader tests: loading a built scene, finding warnings, comparing vectors.
#pragma once

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "tests/scene/gltf_builder.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"

namespace shadelab::test {

constexpr double kEps = 1e-9;

inline void expectNear(const glm::dvec3& a, const glm::dvec3& b, double eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps) << "x";
  EXPECT_NEAR(a.y, b.y, eps) << "y";
  EXPECT_NEAR(a.z, b.z, eps) << "z";
}
inline void expectNear(const glm::dvec4& a, const glm::dvec4& b, double eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps) << "x";
  EXPECT_NEAR(a.y, b.y, eps) << "y";
  EXPECT_NEAR(a.z, b.z, eps) << "z";
  EXPECT_NEAR(a.w, b.w, eps) << "w";
}

// A perspective camera node at the world origin looking down -Z, so eye space = world space.
inline int addIdentityCamera(GltfBuilder& b, const std::string& name = "cam") {
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  return b.addNode({{"name", name}, {"camera", c}});
}

inline Scene load(const GltfBuilder& b, const std::string& name, const LoadOptions& o = {}) {
  return loadScene(b.write(name), o);
}

inline bool hasWarning(const Scene& s, const std::string& part) {
  return std::any_of(s.warnings.begin(), s.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}
inline int countWarnings(const Scene& s, const std::string& part) {
  return int(std::count_if(s.warnings.begin(), s.warnings.end(),
                           [&](const std::string& w) { return w.find(part) != std::string::npos; }));
}

// The InputError a load throws (fails the test if it loads).
inline InputError loadError(const GltfBuilder& b, const std::string& name, const LoadOptions& o = {}) {
  try {
    (void)load(b, name, o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << name << " loaded without an error";
  return InputError("", "", "");
}

}  // namespace shadelab::test
