// The double-precision intersectors on their own, then rendered through Embree.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "tests/tracer/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tracer/exact_surfaces.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

TEST(Polynomial, IsolatesEveryRootOfAQuarticWithCloseRoots) {
  // (x - 0.3)(x + 0.2)(x - 0.7)(x - 0.7001), expanded.
  const double r[4] = {-0.2, 0.3, 0.7, 0.7001};
  double c[5] = {1, 0, 0, 0, 0};  // product built by multiplying (x - ri)
  for (double ri : r) {
    double next[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      next[i + 1] += c[i];
      next[i] -= ri * c[i];
    }
    std::copy(next, next + 5, c);
  }
  double roots[4];
  ASSERT_EQ(polynomialRootsInInterval(c, 4, -1.0, 1.0, roots), 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], r[i], 1e-9);
  EXPECT_EQ(polynomialRootsInInterval(c, 4, 0.31, 0.69, roots), 0);
}

TEST(Torus, AxisThroughTheHoleAndRandomRays) {
  const glm::dvec3 center(0.0), axis(0, 0, 1);
  const double R = 1.0, r = 0.25;
  SurfaceRoot roots[kMaxSurfaceRoots];
  // Along the x axis from x = -5: in at -1.25, out at -0.75, in at 0.75, out at 1.25.
  const RayD ray{{-5, 0, 0}, {2, 0, 0}};  // t = (x + 5) / 2
  ASSERT_EQ(intersectTorus(center, axis, R, r, ray, 0.0, 100.0, roots), 4);
  const double expected[4] = {3.75 / 2, 4.25 / 2, 5.75 / 2, 6.25 / 2};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i].t, expected[i], 1e-14);
  EXPECT_LT(glm::dot(roots[0].normal, ray.direction), 0.0);  // entering: outward normal against the ray
  // Down the axis: through the hole, no hit.
  EXPECT_EQ(intersectTorus(center, axis, R, r, RayD{{0, 0, 5}, {0, 0, -1}}, 0.0, 100.0, roots), 0);

  // Random rays, far away too: every root lies on the torus, and marching finds no earlier one.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    const double distance = k < 200 ? 4.0 : 3000.0;
    const glm::dvec3 o = distance * glm::normalize(glm::dvec3(uni(rng), uni(rng), uni(rng)));
    const glm::dvec3 target(1.1 * uni(rng), 1.1 * uni(rng), 0.3 * uni(rng));
    const RayD q{o, target - o};
    const int n = intersectTorus(center, axis, R, r, q, 0.0, 10.0, roots);
    auto implicit = [&](double t) {
      const glm::dvec3 p = q.at(t);
      const double g = glm::dot(p, p) + R * R - r * r;
      return g * g - 4 * R * R * (p.x * p.x + p.y * p.y);
    };
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 p = q.at(roots[i].t);
      // Distance from the tube's centre circle equals the minor radius.
      const double rho = std::sqrt(p.x * p.x + p.y * p.y);
      EXPECT_NEAR(std::hypot(rho - R, p.z), r, 1e-12 * distance) << k;
    }
    // Dense sign march over [0, first root): the implicit must keep the outside sign.
    const double tEnd = n > 0 ? roots[0].t : 1.0;
    const int steps = 4000;
    bool earlier = false;
    for (int s = 1; s < steps; ++s)
      if (implicit(tEnd * (s - 0.5) / steps) < 0.0) earlier = true;
    if (n > 0) {
      ++hits;
      EXPECT_FALSE(earlier) << "ray " << k << " enters before its first root";
    } else {
      // No roots: the segment never enters the solid torus.
      EXPECT_FALSE(earlier) << "ray " << k << " missed but enters";
    }
  }
  EXPECT_GT(hits, 100);
}

TEST(Cylinder, LateralSurfaceAndOpenEnds) {
  SurfaceRoot roots[kMaxSurfaceRoots];
  const glm::dvec3 c(0, 0, 0), axis(0, 1, 0);
  // Across the axis at height 0.2: in at x = -0.5, out at 0.5 (t = x + 3).
  ASSERT_EQ(intersectCylinder(c, axis, 0.5, 2.0, RayD{{-3, 0.2, 0}, {1, 0, 0}}, 0.0, 10.0, roots), 2);
  EXPECT_DOUBLE_EQ(roots[0].t, 2.5);
  EXPECT_DOUBLE_EQ(roots[1].t, 3.5);
  EXPECT_NEAR(roots[0].normal.x, -1.0, 1e-15);
  // Above the top (height 1.5 > h/2 = 1): missed.
  EXPECT_EQ(intersectCylinder(c, axis, 0.5, 2.0, RayD{{-3, 1.5, 0}, {1, 0, 0}}, 0.0, 10.0, roots), 0);
  // Entering through the open top end: only the inside (a back face) is hit.
  ASSERT_EQ(intersectCylinder(c, axis, 0.5, 2.0, RayD{{0, 3, 0}, {0.2, -1, 0}}, 0.0, 10.0, roots), 1);
  EXPECT_GT(glm::dot(roots[0].normal, glm::dvec3(0.2, -1, 0)), 0.0);
}

TEST(Bilinear, RecoversTheParametersOfANonPlanarPatch) {
  const glm::dvec3 p00(0, 0, 0), p10(1, 0, 0.3), p11(1.2, 1, -0.4), p01(-0.1, 1, 0.2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(0.02, 0.98);
  SurfaceRoot roots[kMaxSurfaceRoots];
  for (int k = 0; k < 200; ++k) {
    const double u = uni(rng), v = uni(rng);
    const glm::dvec3 target = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
    const glm::dvec3 origin = target + glm::dvec3(0.3 * uni(rng), 0.2, 3.0) + glm::dvec3(1000.0 * (k % 2));
    const RayD ray{origin, (target - origin) * 0.5};  // t = 2 at the target
    const int n = intersectBilinear(p00, p10, p11, p01, ray, 0.0, 10.0, roots);
    ASSERT_GE(n, 1);
    int found = -1;
    for (int i = 0; i < n; ++i)
      if (std::abs(roots[i].t - 2.0) < 1e-9) found = i;
    ASSERT_GE(found, 0) << k;
    EXPECT_NEAR(roots[found].u, u, 1e-9);
    EXPECT_NEAR(roots[found].v, v, 1e-9);
  }
}

// A torus in a rotated node: the exact render agrees with a fine tessellation of it, and the
// hole shows the background.
Mesh torusMesh(double R, double r, const glm::dmat4& eyeFromModel, int nu, int nv) {
  Mesh m;
  m.name = "torus";
  m.eyeFromModel = eyeFromModel;
  m.normalEyeFromModel = glm::transpose(glm::inverse(glm::dmat3(eyeFromModel)));
  m.material = 0;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double a = 2 * kPi * i / nu, b = 2 * kPi * j / nv;
      const glm::dvec3 ring(std::cos(a), std::sin(a), 0.0);
      const glm::dvec3 n = std::cos(b) * ring + glm::dvec3(0, 0, std::sin(b));
      m.positionsEye.push_back(glm::dvec3(eyeFromModel * glm::dvec4(R * ring + r * n, 1.0)));
      m.normalsEye.push_back(glm::normalize(m.normalEyeFromModel * n));
    }
  auto idx = [&](int i, int j) { return std::uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = idx(i, j), b = idx(i + 1, j), c = idx(i + 1, j + 1), d = idx(i, j + 1);
      m.triangles.push_back({{a, b, c}, 2});
      m.triangles.push_back({{a, c, d}, 2});
    }
  computeFacetNormals(m);
  Surface s;
  s.type = Surface::Type::Torus;
  s.axis = {0, 0, 1};
  s.majorRadius = R;
  s.minorRadius = r;
  m.surface = s;
  return m;
}

TEST(Torus, ExactRenderMatchesAFineTessellation) {
  Scene s;
  s.camera.yfovRadians = 40.0 * kPi / 180.0;
  s.state.background = glm::dvec3(0.3, 0.0, 0.3);
  s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.6, 0.7, 0.5}, {0.4, 0.4, 0.4}, 16.0));
  const glm::dmat4 eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5)) *
                                  glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 0, 0));
  s.meshes.push_back(torusMesh(1.0, 0.35, eyeFromModel, 256, 128));
  Light l;
  l.positionEye = glm::dvec4(1, 1, 1, 0);
  s.lights.push_back(l);
  const auto [exact, mesh] = traceExactAndMesh(s, {48, 48});
  double sum = 0.0;
  int agree = 0, hole = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double d = glm::length(exact[i] - mesh[i]);
    sum += d;
    if (d < 1e-2) ++agree;
    if (exact[i] == s.state.background) ++hole;
  }
  std::printf("torus: mean |exact - mesh| %.3g, %d of %zu pixels within 1e-2\n", sum / exact.size(), agree,
              exact.size());
  EXPECT_LT(sum / exact.size(), 5e-3);
  EXPECT_GT(agree, int(exact.size()) * 9 / 10);
  // The centre pixel looks through the hole.
  EXPECT_EQ(exact[24 * 48 + 24], s.state.background);
  EXPECT_GT(hole, 100);
}

TEST(Bilinear, PlanarQuadsRenderAsTheirTriangles) {
  // A planar parallelogram's bilinear patch is its plane: exact and mesh agree to rounding.
  Scene s;
  s.camera.yfovRadians = 40.0 * kPi / 180.0;
  s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.6, 0.7, 0.5}, {0.4, 0.4, 0.4}, 16.0));
  Mesh quad = quadMesh({.corner = {-1, -1, -4}, .u = {2, 0, -0.5}, .v = {0, 2, 0.3}}, 0);
  quad.polygonVertices = {0, 1, 2, 3};
  quad.polygons = {{0, 4, 0}};
  Surface surf;
  surf.type = Surface::Type::Bilinear;
  quad.surface = surf;
  s.meshes.push_back(quad);
  Light l;
  l.positionEye = glm::dvec4(0.5, 1, 0, 1);
  s.lights.push_back(l);
  const auto [exact, mesh] = traceExactAndMesh(s, {32, 32});
  double worst = 0.0;
  int covered = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    // Skip the quad's outline, where either may claim the pixel.
    worst = std::max(worst, glm::length(exact[i] - mesh[i]));
    if (exact[i] != glm::dvec3(0.0)) ++covered;
  }
  std::printf("bilinear planar: worst %.3g over %d covered pixels\n", worst, covered);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(covered, 200);
}

}  // namespace
}  // namespace shadelab::tracer
